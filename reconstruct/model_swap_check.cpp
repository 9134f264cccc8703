#include "reconstruct/model_swap_check.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace hamilton {

std::string ModelSwapOptions::Check() const {
  if (!(suspect_rms_m > 0.0)) return "suspect_rms_m must be positive";
  if (!(improvement > 0.0 && improvement < 1.0)) return "improvement must be in (0, 1)";
  if (max_start_offset_frames < 0) return "max_start_offset_frames must not be negative";
  if (min_frames < 1) return "min_frames must be at least 1";
  if (max_hypotheses < 0) return "max_hypotheses must not be negative";
  return "";
}

namespace {

// A maximal run of samples of one column that began after a gap, and its misfit.
struct Run {
  int column = 0;
  int first = 0, last = 0;  // inclusive
  double rms_m = 0.0;
};

double RunRms(const MarkerTrajectories& markers, const MarkerTrajectories& predictions, int m,
              int first, int last) {
  double sum = 0.0;
  int count = 0;
  for (int f = first; f <= last; ++f) {
    if (!markers.Valid(f, m) || !predictions.Valid(f, m)) continue;
    sum += (markers.At(f, m) - predictions.At(f, m)).squaredNorm();
    ++count;
  }
  return count > 0 ? std::sqrt(sum / count) : 0.0;
}

// The suspect runs: begun after a gap, misfitting their predictions.
std::vector<Run> SuspectRuns(const MarkerTrajectories& markers,
                             const MarkerTrajectories& predictions,
                             const ModelSwapOptions& options) {
  std::vector<Run> runs;
  for (int m = 0; m < markers.num_markers(); ++m)
    for (int f = 1; f < markers.num_frames; ++f) {
      if (!markers.Valid(f, m) || markers.Valid(f - 1, m)) continue;
      int last = f;
      while (last + 1 < markers.num_frames && markers.Valid(last + 1, m)) ++last;
      const double rms = RunRms(markers, predictions, m, f, last);
      if (rms > options.suspect_rms_m) runs.push_back({m, f, last, rms});
      f = last;
    }
  return runs;
}

}  // namespace

double PairRms(const MarkerTrajectories& markers, const MarkerTrajectories& predictions,
               const SwapRepair& e) {
  double sum = 0.0;
  int count = 0;
  for (int f = e.first_frame; f <= e.last_frame; ++f)
    for (int m : {e.label_a, e.label_b}) {
      if (!markers.Valid(f, m) || !predictions.Valid(f, m)) continue;
      sum += (markers.At(f, m) - predictions.At(f, m)).squaredNorm();
      ++count;
    }
  return count > 0 ? std::sqrt(sum / count) : std::numeric_limits<double>::infinity();
}

std::vector<SwapHypothesis> FindSwapHypotheses(const MarkerTrajectories& markers,
                                               const MarkerTrajectories& predictions,
                                               const ModelSwapOptions& options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "ModelSwapOptions: " + problem);
  CheckArgument(
      predictions.labels == markers.labels && predictions.num_frames == markers.num_frames,
      "FindSwapHypotheses: the predictions need the markers' labels and frames");
  const std::vector<Run> runs = SuspectRuns(markers, predictions, options);
  std::vector<SwapHypothesis> all;
  for (size_t i = 0; i < runs.size(); ++i)
    for (size_t j = i + 1; j < runs.size(); ++j) {
      const Run& a = runs[i];
      const Run& b = runs[j];
      const int first = std::max(a.first, b.first), last = std::min(a.last, b.last);
      if (a.column == b.column || std::abs(a.first - b.first) > options.max_start_offset_frames ||
          last - first + 1 < options.min_frames)
        continue;
      SwapHypothesis h{{a.column, b.column, first, last}, 0.0};
      h.rms_m = PairRms(markers, predictions, h.exchange);
      all.push_back(h);
    }
  std::sort(all.begin(), all.end(),
            [](const SwapHypothesis& x, const SwapHypothesis& y) { return x.rms_m > y.rms_m; });
  std::vector<SwapHypothesis> out;
  std::vector<int> used;
  for (const SwapHypothesis& h : all) {
    if (static_cast<int>(out.size()) >= options.max_hypotheses) break;
    const auto in_use = [&used](int c) {
      return std::find(used.begin(), used.end(), c) != used.end();
    };
    if (in_use(h.exchange.label_a) || in_use(h.exchange.label_b)) continue;
    used.push_back(h.exchange.label_a);
    used.push_back(h.exchange.label_b);
    out.push_back(h);
  }
  return out;
}

void ApplyExchangesToRecords(const std::vector<SwapRepair>& exchanges,
                             const std::vector<std::string>& labels,
                             std::vector<LabelRecord>* records) {
  for (const SwapRepair& e : exchanges) {
    const std::string& a = labels[e.label_a];
    const std::string& b = labels[e.label_b];
    std::vector<LabelRecord> next;
    for (const LabelRecord& r : *records) {
      if ((r.marker != a && r.marker != b) || r.last_frame < e.first_frame ||
          r.first_frame > e.last_frame) {
        next.push_back(r);
        continue;
      }
      LabelRecord before = r, inside = r, after = r;
      before.last_frame = e.first_frame - 1;
      after.first_frame = e.last_frame + 1;
      inside.first_frame = std::max(r.first_frame, e.first_frame);
      inside.last_frame = std::min(r.last_frame, e.last_frame);
      inside.marker = r.marker == a ? b : a;
      inside.flags.push_back(kSwapRepairedFlag);
      inside.flags.push_back(kModelLabelledFlag);
      if (r.first_frame < e.first_frame) next.push_back(before);
      next.push_back(inside);
      if (r.last_frame > e.last_frame) next.push_back(after);
    }
    *records = std::move(next);
  }
}

}  // namespace hamilton
