// `hamilton filter IN OUT --butterworth HZ [--order N] | --gcv`: low-pass filtering of the markers
// of any labelled C3D or TRC (reconstruct/filter_file.h), each run between gaps on its own.
#include <cstdio>
#include <memory>
#include <string>

#include "app/commands.h"
#include "reconstruct/filter_file.h"

namespace hamilton::app {

namespace {

struct FilterArgs {
  std::string input, output;
  double butterworth_hz = -1.0;  // 0: residual analysis; < 0: not given
  bool gcv = false;
  int order = 2;
};

void PrintSummary(const FilterFileSummary& s, bool gcv, int order) {
  std::printf("markers                %d, %d frames at %.6g Hz\n", s.markers, s.frames, s.rate_hz);
  if (gcv) {
    std::printf(
        "filter                 GCV cubic smoothing spline, mean equivalent cutoff %.2f Hz\n",
        s.filter.mean_gcv_cutoff_hz);
  } else {
    std::printf(
        "filter                 Butterworth order %d (zero lag: order %d), cutoff %.2f Hz%s\n",
        order, 2 * order, s.filter.cutoff_hz,
        s.filter.cutoff_chosen ? " (Winter's residual analysis)" : "");
    if (s.filter.cutoff_chosen)
      std::printf("noise estimate         %.3f mm RMS\n", 1000.0 * s.filter.noise_rms_m);
  }
  std::printf("runs filtered          %d (%ld samples)\n", s.filter.runs_filtered,
              s.filter.samples_filtered);
  if (!s.filter.short_runs.empty()) {
    std::printf("runs left as they are  %zu (too short for the filter):\n",
                s.filter.short_runs.size());
    for (const TrajectoryRun& run : s.filter.short_runs)
      std::printf("  %s frames %d-%d\n", run.marker.c_str(), run.first_frame, run.last_frame);
  }
  if (!s.other_points.empty())
    std::printf("other points           %zu kept as they were (not markers)\n",
                s.other_points.size());
}

void Run(const FilterArgs& args) {
  CheckInput(args.gcv != (args.butterworth_hz >= 0.0), "", "options",
             "give exactly one of --butterworth HZ and --gcv");
  TrajectoryFilterOptions options;
  options.kind = args.gcv ? TrajectoryFilterKind::kGcvSpline : TrajectoryFilterKind::kButterworth;
  options.cutoff_hz = args.gcv ? 0.0 : args.butterworth_hz;
  options.order = args.order;
  CheckOptions(options);
  const FilterFileSummary s = FilterMarkerFile(args.input, args.output, options);
  PrintSummary(s, args.gcv, args.order);
  std::printf("wrote %s\n", args.output.c_str());
}

}  // namespace

void RegisterFilter(CLI::App& app) {
  auto args = std::make_shared<FilterArgs>();
  CLI::App* cmd = app.add_subcommand(
      "filter",
      "Low-pass filter the markers of a labelled C3D or TRC: a zero-lag Butterworth (SciPy's\n"
      "butter + filtfilt) or a GCV smoothing spline, each run between gaps on its own; writes\n"
      "OUT. See docs/filters.md");
  cmd->add_option("IN", args->input, "labelled marker file (.c3d or .trc)")->required();
  cmd->add_option("OUT", args->output, "filtered marker file (.c3d or .trc); written atomically")
      ->required();
  cmd->add_option("--butterworth", args->butterworth_hz,
                  "Butterworth cutoff, Hz (6 is the gait convention); 0: chosen by Winter's "
                  "residual analysis")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--order", args->order,
                  "Butterworth order as designed (scipy.signal.butter(N)), applied forward and "
                  "backward: 2 is Winter's fourth-order zero-lag filter")
      ->capture_default_str()
      ->check(CLI::Range(1, 10));
  cmd->add_flag("--gcv", args->gcv,
                "a cubic smoothing spline, its smoothing chosen by generalised cross-validation");
  cmd->callback([args] { Run(*args); });
}

}  // namespace hamilton::app
