// `hamilton fill IN OUT`: gap filling on any labelled C3D or TRC (reconstruct/fill_file.h); writes
// OUT and OUT's fills.csv (OUT with the extension .fills.csv) and prints what it filled.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/fill_summary.h"
#include "reconstruct/fill_file.h"
#include "solve/model_fill.h"

namespace hamilton::app {

namespace {

struct FillArgs {
  std::string input, output, skeleton, donor, model;
  std::vector<std::string> methods = {"spline"};
  std::vector<double> max_gap_s = {0.1};
  std::vector<std::string> segments;
  double spread_mm = 3.0;
  double rate_window_s = GapFillOptions{}.rigid_rate_window_s;
  double peer_window_s = GapFillOptions{}.peer_window_s;
  double weight_floor_mm = 1000.0 * GapFillOptions{}.rigid_weight_floor_m;
  std::string peers = GapFillOptions{}.peer_all_markers ? "all" : "segment";
};

void Run(const FillArgs& args) {
  // A model alone has no subject's dimensions or marker offsets: those come from a static trial.
  CheckInput(args.model.empty(), "", "--model",
             "the model '" + args.model +
                 "' needs a calibrated subject: calibrate one from the static trial first "
                 "(hamilton calibrate-subject STATIC --model " +
                 args.model + " --out skeleton.toml) and pass --skeleton skeleton.toml");
  FillFileOptions options;
  options.methods.clear();
  for (const std::string& name : args.methods) {
    FillMethod method;
    CheckInput(ParseFillMethod(name, &method), "", "--method",
               "unknown method '" + name + "' (spline, quintic, pattern, rigid or model)");
    options.methods.push_back(method);
  }
  ModelPositions model;  // the model method's IK, for the summary
  if (!args.skeleton.empty())
    options.model = [&](const MarkerTrajectories& t) {
      model = SolveModelPositions(args.skeleton, t);
      return model.positions;
    };
  options.max_gap_s = args.max_gap_s;
  options.skeleton = args.skeleton;
  options.donor = args.donor;
  for (const std::string& segment : args.segments)
    options.segments.push_back(ParseSegmentOption(segment, "--segment"));
  options.gap_fill.rigid_auto_spread_m = args.spread_mm / 1000.0;
  options.gap_fill.rigid_rate_window_s = args.rate_window_s;
  options.gap_fill.peer_window_s = args.peer_window_s;
  options.gap_fill.rigid_weight_floor_m = args.weight_floor_mm / 1000.0;
  options.gap_fill.peer_all_markers = args.peers == "all";
  CheckOptions(options);
  const FillFileSummary s = FillMarkerFile(args.input, args.output, options);
  std::printf("markers                %d, %d frames at %.6g Hz\n", s.markers, s.frames, s.rate_hz);
  for (size_t i = 0; i < options.methods.size(); ++i)
    std::printf("  %-20s gaps up to %d frames\n", FillMethodName(options.methods[i]),
                s.max_gap_frames[i]);
  if (model.positions.num_frames > 0)
    std::printf(
        "model                  %d markers on the skeleton, %d of %d frames solved, "
        "marker residual %.3f mm RMS\n",
        model.model_markers, model.solve.solved_frames, model.solve.frames,
        model.solve.marker_rmse_mm);
  std::printf("gaps filled            %d (%d samples)\n", s.gap_fill.gaps_filled,
              s.gap_fill.samples_filled);
  PrintFillsByMethod(s.gap_fill);
  if (!s.other_points.empty())
    std::printf("other points           %zu kept as they were (not markers)\n",
                s.other_points.size());
  std::printf("wrote %s\nwrote %s\n", s.output.string().c_str(), s.fills_csv.string().c_str());
}

}  // namespace

void RegisterFill(CLI::App& app) {
  auto args = std::make_shared<FillArgs>();
  CLI::App* cmd = app.add_subcommand(
      "fill",
      "Fill the gaps of a labelled C3D or TRC (a lab's export or Hamilton's results) by spline,\n"
      "quintic, pattern, rigid-body or model-based fill (the IK pose of a calibrated subject); "
      "writes OUT (filled samples: residual 0) and OUT's\n"
      "fills.csv (OUT with the extension .fills.csv). See docs/gap_filling.md");
  cmd->add_option("IN", args->input, "labelled marker file (.c3d or .trc)")->required();
  cmd->add_option("OUT", args->output, "filled marker file (.c3d or .trc); written atomically")
      ->required();
  cmd->add_option("--method", args->methods,
                  "spline, quintic, pattern, rigid or model; several (--method rigid,model,spline) "
                  "are tried in order for every gap")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--max-gap", args->max_gap_s,
                  "longest gap filled, seconds: one for every method or one per method")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--skeleton", args->skeleton,
                  "rigid: skeleton.toml whose markers' segments give the rigid groups; model: the "
                  "skeleton (or calibrated subject) whose IK pose fills the gaps")
      ->check(CLI::ExistingFile);
  cmd->add_option("--model", args->model,
                  "model: a model by name is not enough (an error that says to calibrate the "
                  "subject first); give --skeleton");
  cmd->add_option("--segment", args->segments,
                  "rigid: NAME:M1,M2,M3[,...] markers of one rigid segment (repeatable)");
  cmd->add_option("--donor", args->donor,
                  "pattern: the donor marker (default: per gap, the marker whose distance to the "
                  "gapped one varies least)");
  cmd->add_option("--rigid-spread-mm", args->spread_mm,
                  "rigid without segments: markers whose distance to the gapped one varies by "
                  "at most this (RMS) form its body")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--rigid-rate-window", args->rate_window_s,
                  "rigid: seconds on each side of a gap over which the rates of the marker's "
                  "position in the segment's frame are measured; 0: that position goes linearly "
                  "across the gap (Nexus)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--rigid-weight-floor-mm", args->weight_floor_mm,
                  "rigid: each marker of the segment weighs 1 / (s^2 + floor^2) in the fit, s the "
                  "RMS change of its distance to the gapped marker; 0: equal weights")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--peer-window", args->peer_window_s,
                  "rigid, model: seconds on each side of a gap over which the marker's position "
                  "in its segment's frame (model: its offset to the model) is regressed on its "
                  "peers', so that a slide of the skin with "
                  "the posture is followed into the gap; 0: off")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--peers", args->peers,
                  "rigid, model: the peers of that regression: all (every marker seen throughout "
                  "the gap) or segment (the other markers of the gapped marker's segments)")
      ->check(CLI::IsMember({"all", "segment"}))
      ->capture_default_str();
  cmd->callback([args] { Run(*args); });
}

}  // namespace hamilton::app
