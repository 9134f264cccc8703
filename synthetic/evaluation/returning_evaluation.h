#pragma once
// How the markers hidden by whole-segment occlusions (truth/segment_occlusions.csv,
// synthetic/segment_occlusion.h) come back: over a window after each blackout, are their samples
// in the output again, and under the right label? This code reads truth/; no estimator calls it.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/trajectories.h"

namespace hamilton {

// One row of truth/segment_occlusions.csv.
struct HiddenMarker {
  std::string segment;
  std::string marker;  // truth/markers.trc's label
  int first_frame = 0;
  int last_frame = 0;  // inclusive
};

// Throws InputError naming the file and line for a malformed file.
std::vector<HiddenMarker> ReadSegmentOcclusionsCsv(const std::filesystem::path& path);

struct ReturningEvaluation {
  int hidden_markers = 0;
  int window_frames = 0;  // frames after each blackout that count
  // Truth samples of the hidden markers in the windows seen by >= 2 cameras (all valid ones
  // without visibility), and those the output has under the right label within the label gate.
  long truth_samples = 0;
  long covered_samples = 0;
  double coverage = 0.0;
  // Output samples in the windows under a hidden marker's label, and those within the gate of
  // that true marker.
  long labelled_samples = 0;
  long right_samples = 0;
  double label_accuracy = 0.0;
  // Samples within the gate of a hidden marker in its window held by an output trajectory of
  // another label: the returning marker taken by a wrong label.
  long taken_by_other_label = 0;
  // Hidden markers whose every counted truth sample of the window is covered.
  int fully_returned = 0;
};

// `truth_views` as EvaluateReconstruction's (empty: every valid truth sample counts); output and
// truth share frame numbers; labels matched by name.
ReturningEvaluation EvaluateReturning(const MarkerTrajectories& output,
                                      const MarkerTrajectories& truth,
                                      const std::vector<int>& truth_views,
                                      const std::vector<HiddenMarker>& hidden, int window_frames,
                                      double label_gate_m);

// ", \"returning\": {...}" for the reconstruction object of `hamilton evaluate --json`
// (", \"returning\": null" for none), and the table's rows.
std::string ReturningJson(const ReturningEvaluation* e);
void ReturningRows(const ReturningEvaluation& e,
                   const std::function<void(const std::string&, const std::string&)>& row);

}  // namespace hamilton
