#pragma once
// `hamilton fill IN OUT`: gap filling (reconstruct/gap_fill.h) on any labelled C3D or TRC, a
// lab's Vicon or Qualisys export as well as Hamilton's results. OUT gets the file with its gaps
// filled (a C3D keeps everything else, core/io/marker_file.h; filled samples carry residual 0),
// and OUT's fills.csv beside it (FillsCsvPath) lists every filled run and its method.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "reconstruct/gap_fill.h"

namespace hamilton {

struct FillFileOptions {
  // Methods tried in order for every gap, each up to its longest gap.
  std::vector<FillMethod> methods = {FillMethod::kSpline};
  // Longest gap per method, seconds: one value for every method or one per method.
  std::vector<double> max_gap_s = {0.1};
  // Rigid: skeleton.toml whose marker-to-segment table gives the groups (empty: none) ...
  // (the model method solves the same skeleton, through `model` below)
  std::filesystem::path skeleton;
  // ... and/or explicit groups (--segment NAME:M1,M2,M3): labels of one rigid segment each.
  std::vector<std::vector<std::string>> segments;
  // Pattern: the donor marker of every gap; empty: chosen per gap.
  std::string donor;
  // Model: given the file's marker trajectories, each marker's model position in every frame
  // (FillGaps's `model`). app/ supplies it from the solver (solve/model_fill.h), which reconstruct
  // must not include; the model method needs it.
  std::function<MarkerTrajectories(const MarkerTrajectories&)> model;
  // context_frames, selection_frames, rigid_auto_spread_m (steps, segments and donor come from
  // the fields above).
  GapFillOptions gap_fill;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct FillFileSummary {
  GapFillSummary gap_fill;
  int markers = 0, frames = 0;
  double rate_hz = 0.0;
  std::vector<int> max_gap_frames;        // per method
  std::vector<std::string> other_points;  // C3D points kept as they were (not markers)
  std::filesystem::path output, fills_csv;
};

// OUT with its extension replaced by ".fills.csv": walk_filled.c3d -> walk_filled.fills.csv.
std::filesystem::path FillsCsvPath(const std::filesystem::path& output);

// "NAME:M1,M2,M3" -> {M1, M2, M3}; InputError naming `option` when malformed or with fewer than
// three markers.
std::vector<std::string> ParseSegmentOption(const std::string& text, const std::string& option);

// Fills IN's gaps and writes OUT and FillsCsvPath(OUT). InputError (naming the file and the
// marker or option) for unreadable input, a donor or segment marker the file does not have, a
// maximum gap shorter than one frame, or the model method without `model`.
FillFileSummary FillMarkerFile(const std::filesystem::path& input,
                               const std::filesystem::path& output, const FillFileOptions& options);

}  // namespace hamilton
