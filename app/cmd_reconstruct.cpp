// `hamilton reconstruct DIR`: 3D marker trajectories from the session's 2D centroids
// (capture/<camera>.csv, detected first from capture/<camera>/ images or a capture/<camera>.mkv
// video where only those exist) and calibrated rig (rig.toml), labelled against skeleton.toml when
// present; writes DIR/results/markers.c3d and DIR/results/markers.trc and prints a summary.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "app/commands.h"
#include "app/fill_summary.h"
#include "core/error.h"
#include "core/io/frame_source.h"
#include "reconstruct/blobs/image_centroids.h"
#include "reconstruct/reconstruct_session.h"

namespace hamilton::app {

namespace {

struct ReconstructArgs {
  std::string dir;
  int threads = 0;
  double pair_px = 2.0;
  double support_px = 3.0;
  int fill_gaps = 0;
  std::string fill_method = "spline";
  double smooth_s = 0.0125;
  bool keep_unlabelled = false;
  std::string first_labels = "auto";
  // Blob detection in the capture take's images or videos.
  BlobOptions blobs;
  bool redetect = false;
};

void PrintSummary(const ReconstructSummary& s) {
  std::printf("frames                 %d (%d cameras, %ld centroids)\n", s.frames, s.cameras,
              s.centroids);
  std::printf("points per frame       %.2f (%.2f views each)\n", s.points_per_frame,
              s.mean_views_per_point);
  std::printf("mean reprojection      %.3f px\n", s.mean_residual_px);
  std::printf("tracks                 %d\n", s.tracks);
  if (s.labelled && s.labelling.any_pose) {
    const AnyPoseFit& fit = s.labelling.any_pose_fit;
    std::printf(
        "labelled tracks        %d (any pose at frame %d: %d of %d points matched, %d by the "
        "kinematic chain; %d segments posed, rms %.1f mm)\n",
        s.labelled_tracks, s.labelling.tpose_frame, fit.matched, s.labelling.first_points,
        fit.chain_matched, fit.posed_segments, 1000.0 * fit.rms_m);
    std::printf("labelled share         %.1f %% of the points\n", 100.0 * s.labelled_share);
  } else if (s.labelled) {
    std::printf(
        "labelled tracks        %d (T-pose at frame %d: %d markers matched, rms %.1f mm, "
        "heading %.0f deg)\n",
        s.labelled_tracks, s.labelling.tpose_frame, s.labelling.tpose_matched,
        1000.0 * s.labelling.tpose_rms_m, s.labelling.tpose_yaw_rad * 180.0 / M_PI);
    std::printf("labelled share         %.1f %% of the points\n", 100.0 * s.labelled_share);
  } else {
    std::printf("unlabelled markers     %d (no skeleton.toml), %.1f %% of the points\n", s.markers,
                100.0 * s.labelled_share);
  }
  std::printf("markers written        %d, %.1f %% of the samples present\n", s.markers,
              100.0 * s.coverage);
  if (s.gap_fill.samples_filled > 0)
    std::printf("gaps filled            %d (%d samples)\n", s.gap_fill.gaps_filled,
                s.gap_fill.samples_filled);
  PrintFillsByMethod(s.gap_fill);
  std::printf("time                   %.3f s (%.0f frames per second)\n", s.seconds,
              s.frames_per_second);
  std::printf("wrote %s\nwrote %s\nwrote %s\n", s.c3d_path.string().c_str(),
              s.trc_path.string().c_str(), s.fills_path.string().c_str());
}

// The blobs detected in the capture take's images or videos, and the cameras cut to the shortest
// one (session.toml's frames = 0).
void PrintDetected(const ImageCentroidSummary& detected) {
  if (detected.cameras.empty()) return;
  size_t videos = 0;
  for (const std::string& source : detected.sources) videos += LooksLikeVideo(source) ? 1 : 0;
  const size_t images = detected.sources.size() - videos;
  std::printf("blobs detected         %ld centroids in %zu cameras' %s (%.2f s)\n",
              detected.centroids, detected.cameras.size(),
              videos == 0   ? "images"
              : images == 0 ? "videos"
                            : "images and videos",
              detected.seconds);
  for (size_t i = 0; i < detected.cameras.size(); ++i)
    if (detected.camera_frames[i] > detected.frames)
      std::printf("  %s holds %d frames, cut to the shortest camera's %d\n",
                  detected.sources[i].c_str(), detected.camera_frames[i], detected.frames);
}

void Run(const ReconstructArgs& args) {
  const std::filesystem::path dir(args.dir);
  CheckInput(std::filesystem::is_directory(dir), args.dir, "", "not a folder");
  ReconstructOptions options;
  options.num_threads = args.threads;
  options.correspondence.pair_max_px = args.pair_px;
  options.correspondence.support_radius_px = args.support_px;
  if (args.fill_gaps > 0) {
    FillStep step;
    CheckInput(ParseFillMethod(args.fill_method, &step.method), "", "--fill-method",
               "unknown method '" + args.fill_method + "' (spline, quintic, pattern or rigid)");
    step.max_gap_frames = args.fill_gaps;
    options.gap_fill.steps = {step};
  }
  options.smoothing.half_window_s = args.smooth_s;
  options.drop_unlabelled = !args.keep_unlabelled;
  options.labelling.start = args.first_labels == "tpose"      ? LabellingOptions::Start::kTPose
                            : args.first_labels == "any-pose" ? LabellingOptions::Start::kAnyPose
                                                              : LabellingOptions::Start::kAuto;
  options.images.blobs = args.blobs;
  options.images.overwrite = args.redetect;
  CheckOptions(options);
  ReconstructProgress progress;
  if (ShowProgress()) {
    progress = [](const std::string& stage, double fraction) {
      ProgressLine("%-16s %5.1f %%", stage.c_str(), 100.0 * fraction);
    };
  }
  // Cameras recorded as images or videos get their blobs detected first (ReconstructSession:
  // ReconstructSummary::images says what was detected).
  const ReconstructSummary summary = ReconstructSession(dir, options, progress);
  ClearProgressLine();
  PrintDetected(summary.images);
  PrintSummary(summary);
}

}  // namespace

void RegisterReconstruct(CLI::App& app) {
  auto args = std::make_shared<ReconstructArgs>();
  CLI::App* cmd = app.add_subcommand(
      "reconstruct",
      "Reconstruct 3D marker trajectories from the session's centroids (capture/<camera>.csv,\n"
      "detected first from capture/<camera>/ images or a capture/<camera>.mkv video where only\n"
      "those exist) and rig.toml, labelled against skeleton.toml when present; writes\n"
      "DIR/results/markers.c3d and DIR/results/markers.trc");
  cmd->add_option("dir", args->dir, "session folder")->required();
  cmd->add_option("--threads", args->threads, "threads for the correspondence (0: all)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--pair-px", args->pair_px,
                  "epipolar gate: distance between two rays, pixels at the point's depth")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--support-px", args->support_px,
                  "centroids this close to a candidate's projection join it, pixels")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--first-labels", args->first_labels,
                  "how the first labels are found: any-pose (skeleton.toml's segments and joints,\n"
                  "any pose), tpose (the rest-pose template; the take starts in it), auto\n"
                  "(any-pose, the T-pose template when it matches under half the points)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "any-pose", "tpose"}));
  cmd->add_option("--smooth", args->smooth_s,
                  "Savitzky-Golay smoothing of the measured samples: half window in seconds "
                  "(at least 2 frames; 0: none)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--fill-gaps", args->fill_gaps,
                  "fill gaps up to this many frames (0: none; --fill-method); filled samples "
                  "get residual 0")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--fill-method", args->fill_method,
                  "how --fill-gaps fills: spline, quintic, pattern or rigid (docs/gap_filling.md); "
                  "results/fills.csv lists every filled run")
      ->capture_default_str()
      ->check(CLI::IsMember({"spline", "quintic", "pattern", "rigid"}));
  cmd->add_flag("--keep-unlabelled", args->keep_unlabelled,
                "also write tracks that fit no label of the marker set (U001, ...)");
  cmd->add_option("--threshold", args->blobs.threshold,
                  "blobs: grey level (1-255) from which pixels belong to a marker")
      ->capture_default_str()
      ->check(CLI::Range(1, 255));
  cmd->add_option("--min-radius", args->blobs.min_radius_px, "blobs: smallest marker radius, px")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-radius", args->blobs.max_radius_px, "blobs: largest marker radius, px")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--min-axis-ratio", args->blobs.min_axis_ratio,
                  "blobs: least minor/major axis ratio of a round marker (0-1)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--keep-border-blobs", args->blobs.keep_border_blobs,
                "blobs: keep markers cut by the image border (their centroids are biased)");
  cmd->add_flag("--redetect", args->redetect,
                "detect the blobs again even where capture/<camera>.csv exists");
  cmd->callback([args] { Run(*args); });
}

}  // namespace hamilton::app
