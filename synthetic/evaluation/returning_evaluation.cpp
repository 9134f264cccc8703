#include "synthetic/evaluation/returning_evaluation.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/csv.h"

namespace hamilton {

namespace {

int FindLabel(const MarkerTrajectories& t, const std::string& label) {
  const auto it = std::find(t.labels.begin(), t.labels.end(), label);
  return it == t.labels.end() ? -1 : static_cast<int>(it - t.labels.begin());
}

std::string Fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

// The window of one hidden marker: its frames in the output's and truth's common range.
struct Window {
  int first = 0;
  int end = 0;  // exclusive
};

Window WindowAfter(const HiddenMarker& h, int window_frames, int frames) {
  return {std::min(h.last_frame + 1, frames), std::min(h.last_frame + 1 + window_frames, frames)};
}

// Counts one hidden marker's window into *e; returns true when every counted sample is covered.
bool CountWindow(const MarkerTrajectories& output, const MarkerTrajectories& truth,
                 const std::vector<int>& views, int t, int o, const Window& w, double gate,
                 ReturningEvaluation* e) {
  bool all = true;
  for (int f = w.first; f < w.end; ++f) {
    const bool counted = truth.Valid(f, t) && (views.empty() || views[truth.Index(f, t)] >= 2);
    const bool right = o >= 0 && output.Valid(f, o) && truth.Valid(f, t) &&
                       (output.At(f, o) - truth.At(f, t)).norm() <= gate;
    if (o >= 0 && output.Valid(f, o)) ++e->labelled_samples;
    e->right_samples += right ? 1 : 0;
    if (counted) {
      ++e->truth_samples;
      e->covered_samples += right ? 1 : 0;
      all = all && right;
    }
    if (!truth.Valid(f, t)) continue;
    for (int other = 0; other < output.num_markers(); ++other)
      if (other != o && output.Valid(f, other) &&
          (output.At(f, other) - truth.At(f, t)).norm() <= gate)
        ++e->taken_by_other_label;
  }
  return all;
}

}  // namespace

std::vector<HiddenMarker> ReadSegmentOcclusionsCsv(const std::filesystem::path& path) {
  const std::string text = ReadFileToString(path);
  csv::CsvReader reader(path.string(), text);
  reader.ReadHeader({"segment", "marker", "first_frame", "last_frame"});
  std::vector<HiddenMarker> hidden;
  const long long max = std::numeric_limits<int>::max();
  while (reader.Next()) {
    reader.ExpectFields(4);
    HiddenMarker h;
    h.segment = std::string(reader.field(0));
    h.marker = std::string(reader.field(1));
    if (h.marker.empty()) reader.Fail("the marker name is empty");
    h.first_frame = static_cast<int>(reader.Int(2, "first_frame", 0, max));
    h.last_frame = static_cast<int>(reader.Int(3, "last_frame", h.first_frame, max));
    hidden.push_back(h);
  }
  return hidden;
}

ReturningEvaluation EvaluateReturning(const MarkerTrajectories& output,
                                      const MarkerTrajectories& truth,
                                      const std::vector<int>& truth_views,
                                      const std::vector<HiddenMarker>& hidden, int window_frames,
                                      double label_gate_m) {
  CheckArgument(window_frames >= 1 && label_gate_m > 0.0,
                "EvaluateReturning: needs a window of a frame or more and a positive gate");
  ReturningEvaluation e;
  e.window_frames = window_frames;
  const int frames = std::min(output.num_frames, truth.num_frames);
  for (const HiddenMarker& h : hidden) {
    const int t = FindLabel(truth, h.marker);
    CheckArgument(t >= 0, "EvaluateReturning: no true marker '" + h.marker + "'");
    ++e.hidden_markers;
    const bool all = CountWindow(output, truth, truth_views, t, FindLabel(output, h.marker),
                                 WindowAfter(h, window_frames, frames), label_gate_m, &e);
    e.fully_returned += all ? 1 : 0;
  }
  e.coverage = e.truth_samples > 0 ? static_cast<double>(e.covered_samples) / e.truth_samples : 0.0;
  e.label_accuracy =
      e.labelled_samples > 0 ? static_cast<double>(e.right_samples) / e.labelled_samples : 0.0;
  return e;
}

std::string ReturningJson(const ReturningEvaluation* e) {
  if (!e) return ", \"returning\": null";
  return ", \"returning\": {\"hidden_markers\": " + std::to_string(e->hidden_markers) +
         ", \"window_frames\": " + std::to_string(e->window_frames) +
         ", \"coverage\": " + Fixed(e->coverage, 6) +
         ", \"label_accuracy\": " + Fixed(e->label_accuracy, 6) +
         ", \"truth_samples\": " + std::to_string(e->truth_samples) +
         ", \"labelled_samples\": " + std::to_string(e->labelled_samples) +
         ", \"taken_by_other_label\": " + std::to_string(e->taken_by_other_label) +
         ", \"fully_returned\": " + std::to_string(e->fully_returned) + "}";
}

void ReturningRows(const ReturningEvaluation& e,
                   const std::function<void(const std::string&, const std::string&)>& row) {
  row("returning markers (segment occlusions)",
      std::to_string(e.fully_returned) + " of " + std::to_string(e.hidden_markers) +
          " fully back in " + std::to_string(e.window_frames) + " frames");
  row("returning coverage / label accuracy",
      Fixed(100.0 * e.coverage, 2) + " % / " + Fixed(100.0 * e.label_accuracy, 3) + " %");
  row("returning samples under another label", std::to_string(e.taken_by_other_label));
}

}  // namespace hamilton
