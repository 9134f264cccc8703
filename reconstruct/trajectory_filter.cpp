#include "reconstruct/trajectory_filter.h"

#include "core/error.h"
#include "reconstruct/butterworth.h"

namespace hamilton {

std::string TrajectoryFilterOptions::Check() const {
  if (order < 1 || order > 10) return "filter.order must be 1..10";
  if (!(cutoff_hz >= 0.0)) return "filter.cutoff_hz must not be negative (0: residual analysis)";
  ResidualAnalysisOptions analysis = residual_analysis;
  analysis.order = order;
  if (std::string problem = analysis.Check(); !problem.empty()) return problem;
  return gcv.Check();
}

namespace {

struct Run {
  int marker, first, count;  // first sample index, count samples
};

std::vector<Run> ValidRuns(const MarkerTrajectories& x, const std::vector<bool>& selected) {
  std::vector<Run> runs;
  for (int m = 0; m < x.num_markers(); ++m) {
    if (!selected.empty() && !selected[m]) continue;
    for (int f = 0; f < x.num_frames;) {
      if (!x.Valid(f, m)) {
        ++f;
        continue;
      }
      const int first = f;
      while (f < x.num_frames && x.Valid(f, m)) ++f;
      runs.push_back({m, first, f - first});
    }
  }
  return runs;
}

std::vector<double> Coordinate(const MarkerTrajectories& x, const Run& run, int axis) {
  std::vector<double> v(run.count);
  for (int i = 0; i < run.count; ++i) v[i] = x.At(run.first + i, run.marker)[axis];
  return v;
}

}  // namespace

TrajectoryFilterSummary FilterTrajectories(MarkerTrajectories* trajectories,
                                           const TrajectoryFilterOptions& options,
                                           const std::vector<bool>& selected) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  MarkerTrajectories& x = *trajectories;
  CheckArgument(x.rate_hz > 0.0, "filter: the take's rate must be positive");
  CheckArgument(selected.empty() || static_cast<int>(selected.size()) == x.num_markers(),
                "filter: one selection flag per marker");
  const bool butterworth = options.kind == TrajectoryFilterKind::kButterworth;
  TrajectoryFilterSummary s;
  const std::vector<Run> runs = ValidRuns(x, selected);
  IirFilter filter;
  if (butterworth) {
    s.cutoff_hz = options.cutoff_hz;
    if (s.cutoff_hz == 0.0) {
      std::vector<std::vector<double>> signals;
      for (const Run& run : runs)
        for (int axis = 0; axis < 3; ++axis) signals.push_back(Coordinate(x, run, axis));
      ResidualAnalysisOptions analysis = options.residual_analysis;
      analysis.order = options.order;
      const ResidualAnalysisSummary chosen = WinterResidualAnalysis(signals, x.rate_hz, analysis);
      s.cutoff_hz = chosen.cutoff_hz;
      s.noise_rms_m = chosen.noise_rms;
      s.cutoff_chosen = true;
      if (s.cutoff_hz == 0.0) {  // no run long enough (or no grid below the rate): none filtered
        for (const Run& run : runs)
          s.short_runs.push_back({x.labels[run.marker], x.first_frame + run.first,
                                  x.first_frame + run.first + run.count - 1});
        return s;
      }
    }
    filter = DesignButterworthLowPass(options.order, s.cutoff_hz, x.rate_hz);
  }
  const int shortest = butterworth ? FiltFiltDefaultPadding(filter) + 1 : 4;
  double cutoff_sum = 0.0;
  for (const Run& run : runs) {
    if (run.count < shortest) {
      s.short_runs.push_back({x.labels[run.marker], x.first_frame + run.first,
                              x.first_frame + run.first + run.count - 1});
      continue;
    }
    for (int axis = 0; axis < 3; ++axis) {
      const std::vector<double> v = Coordinate(x, run, axis);
      GcvSplineSummary gcv;
      const std::vector<double> y =
          butterworth ? FiltFilt(filter, v) : GcvSmoothingSpline(v, x.rate_hz, options.gcv, &gcv);
      cutoff_sum += gcv.cutoff_hz;
      for (int i = 0; i < run.count; ++i)
        x.positions[x.Index(run.first + i, run.marker)][axis] = y[i];
    }
    ++s.runs_filtered;
    s.samples_filtered += run.count;
  }
  if (!butterworth && s.runs_filtered > 0)
    s.mean_gcv_cutoff_hz = cutoff_sum / (3.0 * s.runs_filtered);
  return s;
}

}  // namespace hamilton
