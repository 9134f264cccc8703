#include "reconstruct/swap_repair.h"

#include <utility>

#include "core/error.h"
#include "reconstruct/label_fit.h"

namespace hamilton {

std::string SwapRepairOptions::Check() const {
  if (!(swap_factor >= 1.0)) return "swaps.swap_factor must be at least 1";
  if (!(swap_margin_m >= 0.0)) return "swaps.swap_margin_m must not be negative";
  if (min_frames < 1) return "swaps.min_frames must be at least 1";
  return "";
}

void ExchangeColumns(int a, int b, int first, int last, MarkerTrajectories* trajectories) {
  for (int f = first; f <= last; ++f) {
    const size_t i = trajectories->Index(f, a), j = trajectories->Index(f, b);
    std::swap(trajectories->positions[i], trajectories->positions[j]);
    std::swap(trajectories->residuals[i], trajectories->residuals[j]);
    std::swap(trajectories->camera_masks[i], trajectories->camera_masks[j]);
  }
}

namespace {

// +1 swapped, -1 not swapped, 0 no verdict (see swap_repair.h).
int Vote(const LabelFit& fit, const MarkerTrajectories& t, int f, int a, int b,
         const SwapRepairOptions& options) {
  double current = 0.0, exchanged = 0.0;
  bool any = false;
  for (const auto& [own, other] : {std::pair{a, b}, std::pair{b, a}}) {
    if (!t.Valid(f, own)) continue;
    const std::optional<double> stay = fit.Mismatch(t, f, own, t.At(f, own), a, b);
    const std::optional<double> move = fit.Mismatch(t, f, other, t.At(f, own), a, b);
    if (!stay || !move) continue;
    current += *stay;
    exchanged += *move;
    any = true;
  }
  if (!any) return 0;
  if (exchanged >= current) return -1;
  const bool clear =
      exchanged * options.swap_factor <= current && current - exchanged >= options.swap_margin_m;
  return clear ? 1 : 0;
}

// Finds and exchanges the swapped runs of the pair (a, b).
void RepairPair(const LabelFit& fit, int a, int b, const SwapRepairOptions& options,
                MarkerTrajectories* t, std::vector<SwapRepair>* repairs) {
  int run_first = -1, run_last = -1, votes = 0;
  const auto close_run = [&]() {
    if (votes >= options.min_frames) {
      ExchangeColumns(a, b, run_first, run_last, t);
      repairs->push_back({a, b, run_first, run_last});
    }
    run_first = run_last = -1;
    votes = 0;
  };
  for (int f = 0; f < t->num_frames; ++f) {
    const int vote = Vote(fit, *t, f, a, b, options);
    if (vote < 0) close_run();
    if (vote > 0) {
      if (run_first < 0) run_first = f;
      run_last = f;
      ++votes;
    }
  }
  close_run();
}

// True when label l misfits its segment somewhere.
bool Misfits(const LabelFit& fit, const MarkerTrajectories& t, int l, double margin) {
  for (int f = 0; f < t.num_frames; ++f) {
    if (!t.Valid(f, l)) continue;
    const std::optional<double> e = fit.Mismatch(t, f, l, t.At(f, l), l);
    if (e && *e > margin) return true;
  }
  return false;
}

}  // namespace

std::vector<SwapRepair> RepairSwaps(const Skeleton& skeleton, const SwapRepairOptions& options,
                                    MarkerTrajectories* trajectories) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  const int labels = static_cast<int>(skeleton.markers.size());
  CheckArgument(trajectories->num_markers() >= labels,
                "RepairSwaps: the trajectories lack columns of the marker set");
  std::vector<SwapRepair> repairs;
  if (!options.enabled) return repairs;
  const LabelFit fit(skeleton);
  for (int a = 0; a < labels; ++a) {
    if (!Misfits(fit, *trajectories, a, options.swap_margin_m)) continue;
    for (int b = 0; b < labels; ++b)
      if (b != a) RepairPair(fit, a, b, options, trajectories, &repairs);
  }
  return repairs;
}

}  // namespace hamilton
