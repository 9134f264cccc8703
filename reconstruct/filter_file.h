#pragma once
// `hamilton filter IN OUT`: low-pass filtering (reconstruct/trajectory_filter.h) of the markers of
// any labelled C3D or TRC. OUT keeps everything else of a C3D (core/io/marker_file.h), the
// residuals and camera masks included; gaps stay gaps.

#include <filesystem>
#include <string>
#include <vector>

#include "reconstruct/trajectory_filter.h"

namespace hamilton {

struct FilterFileSummary {
  TrajectoryFilterSummary filter;
  int markers = 0, frames = 0;
  double rate_hz = 0.0;
  std::vector<std::string> other_points;  // C3D points kept as they were (not markers)
};

// Filters IN's markers and writes OUT. InputError naming the file for unreadable input, a take
// without a positive rate or a cutoff at or above half its rate; options problems as InputError
// on "options".
FilterFileSummary FilterMarkerFile(const std::filesystem::path& input,
                                   const std::filesystem::path& output,
                                   const TrajectoryFilterOptions& options);

}  // namespace hamilton
