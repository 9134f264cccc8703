#include <cmath>
#include <limits>
#include <map>

#include "core/error.h"
#include "synthetic/evaluation/evaluation.h"

namespace hamilton {

namespace {

// For each output trajectory, the truth marker it stands for (-1: none).
std::vector<int> MatchTrajectories(const MarkerTrajectories& output,
                                   const MarkerTrajectories& truth, double gate_m, bool* by_name) {
  std::map<std::string, int> truth_index;
  for (int m = 0; m < truth.num_markers(); ++m) truth_index[truth.labels[m]] = m;
  std::vector<int> match(output.num_markers(), -1);
  bool all_named = output.num_markers() > 0;
  for (int m = 0; m < output.num_markers(); ++m) {
    auto it = truth_index.find(output.labels[m]);
    if (it == truth_index.end()) {
      all_named = false;
      break;
    }
    match[m] = it->second;
  }
  *by_name = all_named;
  if (all_named) return match;
  // Unlabelled tracks: majority vote of the nearest true marker within the gate.
  const int frames = std::min(output.num_frames, truth.num_frames);
  for (int m = 0; m < output.num_markers(); ++m) {
    std::map<int, int> votes;
    for (int f = 0; f < frames; ++f) {
      if (!output.Valid(f, m)) continue;
      int best = -1;
      double best_distance = gate_m;
      for (int t = 0; t < truth.num_markers(); ++t) {
        if (!truth.Valid(f, t)) continue;
        const double d = (output.At(f, m) - truth.At(f, t)).norm();
        if (d < best_distance) best_distance = d, best = t;
      }
      if (best >= 0) ++votes[best];
    }
    int most = 0;
    for (const auto& [t, count] : votes)
      if (count > most) most = count, match[m] = t;
  }
  return match;
}

// The true marker nearest to an output sample within the gate, or -1.
int NearestTruth(const MarkerTrajectories& truth, int frame, const Eigen::Vector3d& p,
                 double gate_m) {
  int best = -1;
  double best_distance = gate_m;
  for (int t = 0; t < truth.num_markers(); ++t) {
    if (!truth.Valid(frame, t)) continue;
    const double d = (p - truth.At(frame, t)).norm();
    if (d < best_distance) best_distance = d, best = t;
  }
  return best;
}

}  // namespace

ReconstructionEvaluation EvaluateReconstruction(const MarkerTrajectories& output,
                                                const MarkerTrajectories& truth,
                                                const std::vector<int>& truth_views,
                                                const EvaluationOptions& options) {
  CheckArgument(options.Check().empty(), options.Check());
  CheckArgument(truth_views.empty() || truth_views.size() == static_cast<size_t>(truth.num_frames) *
                                                                 truth.labels.size(),
                "truth_views has the wrong size");
  ReconstructionEvaluation result;
  const double gate = options.label_gate_m;
  const std::vector<int> match = MatchTrajectories(output, truth, gate, &result.matched_by_name);
  const int frames = std::min(output.num_frames, truth.num_frames);

  // Files without residuals (TRC) mark every sample filled (0): then every valid sample counts as
  // measured.
  bool any_measured = false;
  for (float r : output.residuals) any_measured = any_measured || r > 0.0f;

  double squared_error = 0.0;
  long measured_right = 0, right = 0, ghosts = 0;
  // covered[f * truth markers + t]: some output sample with t's label sits on t in frame f.
  std::vector<char> covered(static_cast<size_t>(truth.num_frames) * truth.labels.size(), 0);
  std::vector<double> frame_squared(frames, 0.0);
  std::vector<int> frame_count(frames, 0);
  for (int m = 0; m < output.num_markers(); ++m) {
    int previous_identity = -1;
    for (int f = 0; f < output.num_frames; ++f) {
      if (!output.Valid(f, m)) continue;
      ++result.output_samples;
      if (f >= frames) continue;
      const Eigen::Vector3d& p = output.At(f, m);
      const int t = match[m];
      if (t >= 0 && truth.Valid(f, t) && (p - truth.At(f, t)).norm() <= gate) {
        ++right;
        covered[truth.Index(f, t)] = 1;
        if (!any_measured || output.residuals[output.Index(f, m)] > 0.0f) {
          squared_error += (p - truth.At(f, t)).squaredNorm();
          ++measured_right;
          frame_squared[f] += (p - truth.At(f, t)).squaredNorm();
          ++frame_count[f];
        }
      }
      const int identity = NearestTruth(truth, f, p, gate);
      if (identity < 0) ++ghosts;
      if (identity >= 0) {
        if (previous_identity >= 0 && identity != previous_identity) ++result.swaps;
        previous_identity = identity;
      }
    }
  }
  long counted = 0, covered_count = 0;
  for (int f = 0; f < truth.num_frames; ++f)
    for (int t = 0; t < truth.num_markers(); ++t) {
      if (!truth.Valid(f, t)) continue;
      if (!truth_views.empty() && truth_views[truth.Index(f, t)] < 2) continue;
      ++counted;
      covered_count += covered[truth.Index(f, t)];
    }
  result.truth_samples = counted;
  result.coverage = counted > 0 ? static_cast<double>(covered_count) / counted : 0.0;
  result.label_accuracy =
      result.output_samples > 0 ? static_cast<double>(right) / result.output_samples : 0.0;
  result.ghost_share =
      result.output_samples > 0 ? static_cast<double>(ghosts) / result.output_samples : 0.0;
  result.marker_rmse_mm =
      measured_right > 0 ? 1000.0 * std::sqrt(squared_error / measured_right) : 0.0;
  for (int f = 0; f < frames; ++f)
    result.marker_rmse_per_frame_mm.push_back(
        frame_count[f] > 0 ? 1000.0 * std::sqrt(frame_squared[f] / frame_count[f])
                           : std::numeric_limits<double>::quiet_NaN());
  return result;
}

}  // namespace hamilton
