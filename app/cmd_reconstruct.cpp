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
#include "app/session_fill.h"
#include "app/window_flags.h"
#include "core/error.h"
#include "core/io/frame_source.h"
#include "core/io/text_io.h"
#include "reconstruct/blobs/image_centroids.h"
#include "reconstruct/reconstruct_session.h"
#include "reconstruct/windowed_session.h"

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
  // Real-condition rules (docs/hard_conditions.md).
  int min_rays_start = 3;
  int min_rays_continue = 2;
  bool no_reflection_mask = false;
  bool no_ghost_filter = false;
  bool no_swap_repair = false;
  bool no_bump_check = false;
  bool bump_intrinsics = false;  // a bumped camera's intrinsics re-solved too
  bool full_matcher =
      false;             // the full epipolar matcher on every frame (docs/predicted_matching.md)
  WindowOptions window;  // long takes window by window (docs/streaming.md)
};

// A change's re-solved intrinsics (--bump-intrinsics).
void PrintResolvedIntrinsics(const CameraChange& c) {
  const auto& k = c.lens->intrinsics;
  const auto& se = c.intrinsics.standard_error;
  char principal_point[96] = "cx, cy kept";
  if (c.intrinsics.principal_point_freed)
    std::snprintf(principal_point, sizeof(principal_point), "cx %.2f (sd %.2f), cy %.2f (sd %.2f)",
                  k[kCx], se[2], k[kCy], se[3]);
  std::printf(
      "    intrinsics re-solved: focal %+.3f %%, fx %.2f (sd %.2f), fy %.2f (sd %.2f) px; %s; "
      "k1, k2 %s\n",
      c.focal_change_percent, k[kFx], se[0], k[kFy], se[1], principal_point,
      c.intrinsics.distortion_freed ? "re-solved" : "kept");
}

// The bumped-camera check: the cameras found to move and their re-solved poses.
void PrintBumpCheck(const ReconstructSummary& s) {
  const BumpCheckSummary& b = s.bump_check;
  if (!b.ran) {
    std::printf("bumped cameras         not checked (--no-bump-check)\n");
    return;
  }
  if (b.changes.empty())
    std::printf("bumped cameras         none%s (%d cameras, %d frames sampled, %.3f s)\n",
                b.unrepaired.empty() ? "" : " repaired", s.cameras, b.frames_sampled, b.seconds);
  else
    std::printf(
        "bumped cameras         %zu changes in %d rounds (%d frames sampled each, %.3f s)\n",
        b.changes.size(), b.rounds, b.frames_sampled, b.seconds);
  for (const CameraChange& c : b.changes) {
    char found[96];
    if (c.lost_views)
      std::snprintf(found, sizeof(found), "its matches vanished");
    else
      std::snprintf(found, sizeof(found), "residual step %.2f px, %.0f x its noise",
                    c.step_px.norm(), c.z);
    std::printf(
        "  %s from frame %d: turned %.4f deg, centre moved %.2f mm "
        "(%s; re-solved from %d points, %.3f px RMS)\n",
        c.name.c_str(), c.from_frame, c.turn_deg, c.shift_mm, found, c.points, c.rms_px);
    if (c.lens) PrintResolvedIntrinsics(c);
  }
  for (const CameraChange& c : b.unrepaired)
    std::printf(
        "warning: %s seems to move at frame %d (residual step %.2f px, %.0f x its noise) but no "
        "pose explains it (%.0f %% of its markers matched, images moved %.2f px): the frames keep "
        "the pose before\n",
        c.name.c_str(), c.from_frame, c.step_px.norm(), c.z, 100.0 * c.inlier_share,
        c.image_move_px);
}

void PrintSummary(const ReconstructSummary& s) {
  std::printf("frames                 %d (%d cameras, %ld centroids)\n", s.frames, s.cameras,
              s.centroids);
  std::printf("points per frame       %.2f (%.2f views each)\n", s.points_per_frame,
              s.mean_views_per_point);
  std::printf("mean reprojection      %.3f px\n", s.mean_residual_px);
  std::printf("reflections masked     %d spots (%ld centroids; %d still markers kept)\n",
              s.reflections.reflections, s.reflections.masked_centroids,
              s.reflections.still_markers);
  std::printf("ghost points dropped   %ld\n", s.ghost_points);
  std::printf("tracks                 %d (%ld points before a track start dropped)\n", s.tracks,
              s.track_rays.points_dropped);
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
    std::printf("labelled stretches     %zu (swaps repaired %d)\n", s.labels.size(),
                s.swaps_repaired);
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
  PrintBumpCheck(s);
  std::printf("wrote %s\nwrote %s\nwrote %s\nwrote %s\n", s.c3d_path.string().c_str(),
              s.trc_path.string().c_str(), s.fills_path.string().c_str(),
              s.labels_path.string().c_str());
  std::printf("wrote %s\n", s.figures_path.string().c_str());
  if (!s.rig_changes_path.empty())
    std::printf("wrote %s (rig.toml unchanged)\n", s.rig_changes_path.string().c_str());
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
  } else if (const SessionPaths paths(dir); std::filesystem::exists(paths.session_toml())) {
    // session.toml's [fill], but for its model step, which `hamilton run` takes after solve
    options.gap_fill =
        SessionGapFillOptions(ReadSessionToml(paths.session_toml()), paths.session_toml());
  }
  options.smoothing.half_window_s = args.smooth_s;
  options.drop_unlabelled = !args.keep_unlabelled;
  options.labelling.start = args.first_labels == "tpose"      ? LabellingOptions::Start::kTPose
                            : args.first_labels == "any-pose" ? LabellingOptions::Start::kAnyPose
                                                              : LabellingOptions::Start::kAuto;
  options.images.blobs = args.blobs;
  options.images.overwrite = args.redetect;
  options.track_rays.min_rays_to_start = args.min_rays_start;
  options.track_rays.min_rays_to_continue = args.min_rays_continue;
  options.reflections.enabled = !args.no_reflection_mask;
  options.ghosts.enabled = !args.no_ghost_filter;
  options.swaps.enabled = !args.no_swap_repair;
  options.bump_check.enabled = !args.no_bump_check;
  options.bump_check.resolve_intrinsics = args.bump_intrinsics;
  options.predicted_matching.enabled = !args.full_matcher;
  CheckOptions(options);
  ReconstructProgress progress;
  if (ShowProgress()) {
    progress = [](const std::string& stage, double fraction) {
      ProgressLine("%-16s %5.1f %%", stage.c_str(), 100.0 * fraction);
    };
  }
  // Cameras recorded as images or videos get their blobs detected first (ReconstructSession:
  // ReconstructSummary::images says what was detected).
  const WindowedSessionSummary windowed =
      ReconstructSessionWindowed(dir, options, args.window, progress);
  ClearProgressLine();
  PrintDetected(windowed.reconstruct.images);
  if (windowed.windows > 1)
    std::printf("windows                %d of %g s (%g s read on each side)\n", windowed.windows,
                args.window.window_s, args.window.overlap_s);
  else if (!windowed.whole_take_reason.empty())
    std::printf("note: a take longer than --window %g s, reconstructed whole in memory (%s)\n",
                args.window.window_s, windowed.whole_take_reason.c_str());
  PrintSummary(windowed.reconstruct);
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
                  "fill gaps up to this many frames (--fill-method; 0: session.toml's [fill] "
                  "steps, none without it); filled samples get residual 0")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--fill-method", args->fill_method,
                  "how --fill-gaps fills: spline, quintic, pattern or rigid (docs/gap_filling.md); "
                  "results/fills.csv lists every filled run")
      ->capture_default_str()
      ->check(CLI::IsMember({"spline", "quintic", "pattern", "rigid"}));
  cmd->add_option("--min-rays-start", args->min_rays_start,
                  "cameras that must see a point for it to start a track (Motive's default 3)")
      ->capture_default_str()
      ->check(CLI::Range(2, 64));
  cmd->add_option("--min-rays-continue", args->min_rays_continue,
                  "cameras that must see a point for it to continue a track (Motive's default 2)")
      ->capture_default_str()
      ->check(CLI::Range(2, 64));
  cmd->add_flag("--no-reflection-mask", args->no_reflection_mask,
                "keep centroids at the same pixel in most frames (static reflections)");
  cmd->add_flag("--no-ghost-filter", args->no_ghost_filter,
                "keep points whose rays other markers explain better (ghosts)");
  cmd->add_flag("--no-swap-repair", args->no_swap_repair,
                "leave label swaps as found (results/labels.csv still rates every stretch)");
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
  cmd->add_flag("--full-matcher", args->full_matcher,
                "match every frame with the full epipolar matcher instead of from the previous\n"
                "frames' markers (slower; docs/predicted_matching.md)");
  cmd->add_flag("--no-bump-check", args->no_bump_check,
                "do not look for cameras that moved during the take (by default they are found,\n"
                "re-solved and listed in results/rig_changes.toml; rig.toml is never changed)");
  cmd->add_flag("--bump-intrinsics", args->bump_intrinsics,
                "re-solve a moved camera's intrinsics too (fx, fy, cx, cy; k1, k2 when the data\n"
                "determine them), written to results/rig_changes.toml (docs/bumped_cameras.md)");
  AddWindowFlags(cmd, &args->window);
  cmd->callback([args] { Run(*args); });
}

}  // namespace hamilton::app
