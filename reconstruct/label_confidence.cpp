#include "reconstruct/label_confidence.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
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
// Two bounds: a coarse one over every kCoarseStride-th frame for every label, then a finer one
// over every kBoundStride-th frame for the labels the coarse one leaves.
constexpr int kCoarseStride = 64;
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

// Which frames of the take hold what, one bit a frame: for MeasuredFrames' counts of every
// stretch and label by popcounts instead of a LabelFit::Measured call per frame.
class FrameBits {
 public:
  FrameBits(const LabelFit& fit, const MarkerTrajectories& t)
      : words_((t.num_frames + 63) / 64), labels_(fit.num_labels()) {
    valid_.assign(static_cast<size_t>(labels_) * words_, 0);
    for (int l = 0; l < labels_; ++l)
      for (int f = 0; f < t.num_frames; ++f)
        if (t.Valid(f, l)) valid_[l * words_ + f / 64] |= uint64_t{1} << (f % 64);
    // mates_[k][m]: frames with more than m of k's mates valid (m = 0, 1).
    for (int m = 0; m < 2; ++m) mates_[m].assign(static_cast<size_t>(labels_) * words_, 0);
    for (int k = 0; k < labels_; ++k)
      for (int f = 0; f < t.num_frames; ++f) {
        int valid_mates = 0;
        for (const auto& [mate, distance] : fit.Mates(k)) valid_mates += t.Valid(f, mate);
        for (int m = 0; m < 2; ++m)
          if (valid_mates > m) mates_[m][k * words_ + f / 64] |= uint64_t{1} << (f % 64);
      }
  }
  // The frames of [first, last] where label l is valid and more than `mates` of k's mates are.
  int Count(int l, int k, int mates, int first, int last) const {
    const uint64_t* a = &valid_[static_cast<size_t>(l) * words_];
    const uint64_t* b = &mates_[mates][static_cast<size_t>(k) * words_];
    int count = 0;
    for (int w = first / 64; w <= last / 64; ++w) {
      uint64_t bits = a[w] & b[w];
      if (w == first / 64) bits &= ~uint64_t{0} << (first % 64);
      if (w == last / 64 && last % 64 != 63) bits &= (uint64_t{1} << (last % 64 + 1)) - 1;
      count += std::popcount(bits);
    }
    return count;
  }

 private:
  int words_ = 0, labels_ = 0;
  std::vector<uint64_t> valid_;
  std::vector<uint64_t> mates_[2];
};

// The frames of the stretch where its sample has a mismatch as label k: LabelFit::Measured with
// the stretch's own label skipped, i.e. a mate of k other than s.label valid (s.label is valid in
// the frames counted, so one mate fewer counts when it is one of k's).
int MeasuredFrames(const LabelFit& fit, const FrameBits& bits, const LabelStretch& s, int k) {
  const std::vector<std::pair<int, double>>& mates = fit.Mates(k);
  const bool own_is_mate =
      std::any_of(mates.begin(), mates.end(), [&](const auto& m) { return m.first == s.label; });
  return bits.Count(s.label, k, own_is_mate ? 1 : 0, s.first_frame, s.last_frame);
}

// min over k != s.label of the RMS mismatch as label k (infinity: no k measured). Each k's RMS
// has lower bounds from every kCoarseStride-th and every kBoundStride-th frame; the k are taken in
// the order of their coarse bounds until one exceeds the best RMS found, and summed over every
// frame unless their finer bound exceeds it, so the minimum is exact (the same sums as over every
// k) at a fraction of the cost.
double BestAlternative(const LabelFit& fit, const FrameBits& bits, const MarkerTrajectories& t,
                       const LabelStretch& s) {
  std::vector<std::pair<double, int>> bounds;  // (coarse bound, k)
  std::vector<int> counts(fit.num_labels(), 0);
  for (int k = 0; k < fit.num_labels(); ++k) {
    if (k == s.label) continue;
    counts[k] = MeasuredFrames(fit, bits, s, k);
    if (counts[k] == 0) continue;
    bounds.emplace_back(std::sqrt(SquaredMismatchSum(fit, t, s, k, kCoarseStride) / counts[k]), k);
  }
  std::sort(bounds.begin(), bounds.end());
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [coarse, k] : bounds) {
    if (coarse > best) break;
    if (std::sqrt(SquaredMismatchSum(fit, t, s, k, kBoundStride) / counts[k]) > best) continue;
    best = std::min(best, std::sqrt(SquaredMismatchSum(fit, t, s, k, 1) / counts[k]));
  }
  return best;
}

// The confidence of one stretch (label_confidence.h); false when nothing measures it.
bool StretchConfidence(const LabelFit& fit, const FrameBits& bits, const MarkerTrajectories& t,
                       const LabelStretch& s, double* confidence) {
  const int count = MeasuredFrames(fit, bits, s, s.label);
  if (count == 0) return false;
  const double best_alternative = BestAlternative(fit, bits, t, s);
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
  const FrameBits bits(fit, trajectories);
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
    if (!StretchConfidence(fit, bits, trajectories, s, &record.confidence)) {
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
