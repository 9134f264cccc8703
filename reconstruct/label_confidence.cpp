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

// The confidence of one stretch (label_confidence.h); false when nothing measures it.
bool StretchConfidence(const LabelFit& fit, const MarkerTrajectories& t, const LabelStretch& s,
                       double* confidence) {
  const int labels = fit.num_labels();
  std::vector<double> sum(labels, 0.0);
  std::vector<int> count(labels, 0);
  for (int f = s.first_frame; f <= s.last_frame; ++f) {
    if (!t.Valid(f, s.label)) continue;
    const Eigen::Vector3d& p = t.At(f, s.label);
    for (int k = 0; k < labels; ++k) {
      const std::optional<double> e = fit.Mismatch(t, f, k, p, s.label);
      if (!e) continue;
      sum[k] += *e * *e;
      ++count[k];
    }
  }
  if (count[s.label] == 0) return false;
  double best_alternative = std::numeric_limits<double>::infinity();
  for (int k = 0; k < labels; ++k)
    if (k != s.label && count[k] > 0)
      best_alternative = std::min(best_alternative, std::sqrt(sum[k] / count[k]));
  if (!std::isfinite(best_alternative)) return false;
  const double own = std::sqrt(sum[s.label] / count[s.label]);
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
                                                  int* swaps_repaired) {
  const std::vector<SwapRepair> repairs = RepairSwaps(skeleton, options, trajectories);
  if (swaps_repaired) *swaps_repaired = static_cast<int>(repairs.size());
  return LabelConfidences(skeleton, *trajectories, ApplyRepairsToStretches(stretches, repairs));
}

}  // namespace hamilton
