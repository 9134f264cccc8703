#pragma once
// What the report shows of a take's markers (results/markers.c3d or .trc), computed a chunk of
// frames at a time so that memory does not grow with the take (docs/report.md, "Long takes"):
// the marker x time picture (with the fill methods of results/fills.csv), the table per marker
// and the residual and rays charts. Fed a whole take, or the same take in chunks of any size, it
// gives what the whole-take status grid with its fill methods, marker table, residual and rays
// charts gave of
// the whole take (tests/report/marker_digest_test.cpp keeps those whole-take computations as its
// reference).

#include <optional>
#include <string>
#include <vector>

#include "core/io/fills_csv.h"
#include "core/trajectories.h"
#include "report/chart_builder.h"
#include "report/report_data.h"

namespace hamilton::report {

class MarkerDigest {
 public:
  // `frames`: the take's frame count (the chunks must add up to it); `fills`: the runs of
  // results/fills.csv, or none.
  MarkerDigest(const std::vector<std::string>& labels, double rate_hz, int frames, int chart_points,
               int status_bins, const std::optional<std::vector<FillRecord>>& fills);

  // The next frames of the take (the same labels), in order.
  void Add(const MarkerTrajectories& chunk);

  int frames_seen() const { return frames_seen_; }
  StatusGrid Grid() const;
  Table MarkersTable() const;
  Chart ResidualChart() const { return residuals_.Finish(); }
  Chart RaysChart() const { return rays_.Finish(); }

 private:
  struct Run {
    int first, last, method;
  };
  struct MarkerCounts {
    int filled = 0, measured = 0, missing = 0, runs = 0, longest = 0, current = 0;
    double residual_sum = 0.0;  // metres, in frame order
  };
  // Runs in the order of fills.csv -> disjoint runs sorted by frame, the later run winning where
  // runs overlap.
  static std::vector<Run> Disjoint(const std::vector<Run>& runs);
  // The method of the fill at `frame` of `marker`, -1 where no run of fills.csv covers it; frames
  // of a marker must come in increasing order (a cursor walks its runs).
  int MethodOf(int marker, int frame);

  std::vector<std::string> labels_;
  int frames_;
  int frames_seen_ = 0;
  StatusGrid grid_;
  std::vector<int> bin_missing_, bin_filled_;  // [marker * bins + bin]
  std::vector<int> bin_method_;                // [(marker * bins + bin) * methods + method]
  // Per marker, disjoint and sorted by frame: where runs of fills.csv overlap, the later run's
  // method (as the file's order says).
  std::vector<std::vector<Run>> runs_;
  std::vector<size_t> cursor_;  // per marker: the first run of runs_ not wholly before the frame
  std::vector<MarkerCounts> counts_;
  ChartBuilder residuals_, rays_;
};

}  // namespace hamilton::report
