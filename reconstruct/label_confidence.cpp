#include "reconstruct/label_confidence.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reconstruct/label_fit.h"

namespace hamilton {

std::vector<LabelStretch> ApplyRepairsToStretches(std::vector<LabelStretch> stretches,
                                                  const std::vector<SwapRepair>& repairs) {
  for (const SwapRepair& r : repairs) {
    std::vector<LabelStretch> next;
    for (const LabelStretch& s : stretches) {
      const bool involved = s.label == r.label_a || s.label == r.label_b;
      if (!involved || s.last_frame < r.first_frame || s.first_frame > r.last_frame) {
        next.push_back(s);
        continue;
      }
      if (s.first_frame < r.first_frame)
        next.push_back({s.label, s.first_frame, r.first_frame - 1, s.swap_repaired});
      next.push_back({s.label == r.label_a ? r.label_b : r.label_a,
                      std::max(s.first_frame, r.first_frame), std::min(s.last_frame, r.last_frame),
                      true});
      if (s.last_frame > r.last_frame)
        next.push_back({s.label, r.last_frame + 1, s.last_frame, s.swap_repaired});
    }
    stretches = std::move(next);
  }
  return stretches;
}

namespace {

// Every `stride`-th frame of the stretch from its first is summed in a bound's pass: the sum over
// those frames is at most the sum over all of them (nonnegative terms: also in floating point).
constexpr int kBoundStride = 8;

// The sum of the squared mismatches of the stretch's valid samples as label k over the frames
// s.first_frame + i * stride, in frame order (stride 1: every frame, the RMS's sum).
double SquaredMismatchSum(const LabelFit& fit, const MarkerTrajectories& t, const LabelStretch& s,
                          int k, int stride) {
  double sum = 0.0;
  for (int f = s.first_frame; f <= s.last_frame; f += stride) {
    if (!t.Valid(f, s.label)) continue;
    const std::optional<double> e = fit.Mismatch(t, f, k, t.At(f, s.label), s.label);
    if (e) sum += *e * *e;
  }
  return sum;
}

// The frames of the stretch where its sample has a mismatch as label k.
int MeasuredFrames(const LabelFit& fit, const MarkerTrajectories& t, const LabelStretch& s, int k) {
  int count = 0;
  for (int f = s.first_frame; f <= s.last_frame; ++f)
    if (t.Valid(f, s.label) && fit.Measured(t, f, k, s.label)) ++count;
  return count;
}

// min over k != s.label of the RMS mismatch as label k (infinity: no k measured). Each k's RMS
// has a lower bound from every kBoundStride-th frame; the k are summed over every frame in the
// order of their bounds until a bound exceeds the best RMS found, so the minimum is exact (the
// same sums as over every k) at a fraction of the cost.
double BestAlternative(const LabelFit& fit, const MarkerTrajectories& t, const LabelStretch& s) {
  std::vector<std::pair<double, int>> bounds;  // (bound, k)
  std::vector<int> counts(fit.num_labels(), 0);
  for (int k = 0; k < fit.num_labels(); ++k) {
    if (k == s.label) continue;
    counts[k] = MeasuredFrames(fit, t, s, k);
    if (counts[k] == 0) continue;
    bounds.emplace_back(std::sqrt(SquaredMismatchSum(fit, t, s, k, kBoundStride) / counts[k]), k);
  }
  std::sort(bounds.begin(), bounds.end());
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [bound, k] : bounds) {
    if (bound > best) break;
    best = std::min(best, std::sqrt(SquaredMismatchSum(fit, t, s, k, 1) / counts[k]));
  }
  return best;
}

// The confidence of one stretch (label_confidence.h); false when nothing measures it.
bool StretchConfidence(const LabelFit& fit, const MarkerTrajectories& t, const LabelStretch& s,
                       double* confidence) {
  const int count = MeasuredFrames(fit, t, s, s.label);
  if (count == 0) return false;
  const double best_alternative = BestAlternative(fit, t, s);
  if (!std::isfinite(best_alternative)) return false;
  const double own = std::sqrt(SquaredMismatchSum(fit, t, s, s.label, 1) / count);
  *confidence = best_alternative > 0.0 ? std::clamp(1.0 - own / best_alternative, 0.0, 1.0) : 0.0;
  return true;
}

}  // namespace

std::vector<LabelRecord> LabelConfidences(const Skeleton& skeleton,
                                          const MarkerTrajectories& trajectories,
                                          const std::vector<LabelStretch>& stretches) {
  const LabelFit fit(skeleton);
  std::vector<std::pair<int, LabelRecord>> records;
  for (LabelStretch s : stretches) {
    while (s.first_frame <= s.last_frame && !trajectories.Valid(s.first_frame, s.label))
      ++s.first_frame;
    while (s.last_frame >= s.first_frame && !trajectories.Valid(s.last_frame, s.label))
      --s.last_frame;
    if (s.first_frame > s.last_frame) continue;
    LabelRecord record;
    record.marker = skeleton.markers[s.label].name;
    record.first_frame = s.first_frame;
    record.last_frame = s.last_frame;
    if (s.swap_repaired) record.flags.push_back(kSwapRepairedFlag);
    if (!StretchConfidence(fit, trajectories, s, &record.confidence)) {
      record.confidence = 0.0;
      record.flags.push_back(kUnverifiedFlag);
    }
    records.emplace_back(s.label, std::move(record));
  }
  std::sort(records.begin(), records.end(), [](const auto& x, const auto& y) {
    return x.first != y.first ? x.first < y.first : x.second.first_frame < y.second.first_frame;
  });
  std::vector<LabelRecord> out;
  for (auto& [label, record] : records) out.push_back(std::move(record));
  return out;
}

std::vector<LabelRecord> RepairSwapsAndRateLabels(const Skeleton& skeleton,
                                                  const SwapRepairOptions& options,
                                                  const std::vector<LabelStretch>& stretches,
                                                  MarkerTrajectories* trajectories,
                                                  std::vector<SwapRepair>* repairs) {
  const std::vector<SwapRepair> found = RepairSwaps(skeleton, options, trajectories);
  if (repairs) *repairs = found;
  return LabelConfidences(skeleton, *trajectories, ApplyRepairsToStretches(stretches, found));
}

}  // namespace hamilton
