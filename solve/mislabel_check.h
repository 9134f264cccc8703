#pragma once
// Mislabelled markers in a lab's labelled trial: a marker whose label jumps to another segment's
// marker (two labels exchanged, a ghost picked up) breaks the rigid distances between it and the
// other markers of its segment, which the calibrated skeleton gives. The check finds, frame by
// frame, the marker pairs of a segment whose distance is off by more than a gate (far above soft
// tissue), and blames the marker that takes part in most broken pairs (for a segment of two
// markers: the one that jumped when the run began). Runs of blamed frames become warnings; the
// solver still runs (IK's robust loss and the direct mode's per-frame frames see the bad frames).

#include <string>
#include <vector>

#include "core/skeleton.h"
#include "core/trajectories.h"

namespace hamilton {

struct MislabelCheckOptions {
  // A pair of markers of one segment is broken when its distance differs from the skeleton's by
  // more than this. Soft tissue moves Plug-in Gait's markers against each other by less than
  // 20 mm on the btk-pig walk (no pair beyond 20 mm: tests/solve/mislabel_check_test.cpp prints
  // it); a marker mislabelled onto another segment is typically 100 mm or more off.
  double gate_m = 0.04;
  int min_frames = 1;  // shorter runs are not reported
  std::string Check() const;
};

struct SuspectLabel {
  std::string marker;                   // the trial's label
  int first_frame = 0, last_frame = 0;  // sample indices, inclusive
  double max_error_m = 0.0;             // the largest distance error of its broken pairs
};

// Trajectory labels match the skeleton's marker names (subject prefixes ignored); markers the
// skeleton does not know are not checked.
std::vector<SuspectLabel> FindMislabelledMarkers(const Skeleton& skeleton,
                                                 const MarkerTrajectories& markers,
                                                 const MislabelCheckOptions& options = {});

// The same over a take read a chunk of frames at a time (docs/streaming.md): it keeps the frame
// before the chunk (its markers and blame, which the next frame's blame looks at) and the runs
// still open, so memory does not grow with the take. Result() gives FindMislabelledMarkers's
// suspects.
class MislabelFinder {
 public:
  // Two trajectory columns of one segment and the distance the skeleton puts between them.
  struct RigidPair {
    int a = 0, b = 0;
    double distance = 0.0;
  };

  // `labels`: the take's columns (every chunk has them). The skeleton must outlive the finder.
  MislabelFinder(const Skeleton& skeleton, const std::vector<std::string>& labels,
                 const MislabelCheckOptions& options = {});
  void Add(const MarkerTrajectories& chunk);
  std::vector<SuspectLabel> Result() const;

 private:
  void Runs(const std::vector<double>& blamed, int first_row, int rows);
  void CloseRun(size_t marker);

  MislabelCheckOptions options_;
  std::vector<std::vector<RigidPair>> pairs_;  // per segment
  MarkerTrajectories last_;                    // the last frame added (none before the first)
  std::vector<double> blamed_;                 // its blame per marker
  std::vector<SuspectLabel> open_;  // per marker: its run still open (first_frame < 0: none)
  std::vector<SuspectLabel> suspects_;
  int frames_ = 0;
};

// "LKNE looks mislabelled in frames 120-135 (its distances to LTHI off by up to 84 mm)" lines.
std::string FormatSuspectLabels(const std::vector<SuspectLabel>& suspects, int first_frame,
                                const std::string& file);

}  // namespace hamilton
