// `hamilton calibrate DIR`: multi-camera calibration from the session's board corners
// (calibration/<camera>.corners.csv and calibration/floor/<camera>.corners.csv) or, when the
// session has a wand take (calibration/wand/), from the wand and the L-frame (board intrinsics
// first when there is a board take too); writes DIR/rig.toml and prints each camera's errors.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "app/calibration_figures.h"
#include "app/commands.h"
#include "calib/calibrate_rig.h"
#include "calib/session_corners.h"
#include "calib/wand/calibrate_wand.h"
#include "core/error.h"
#include "core/io/text_io.h"
#include "core/session.h"
#include "reconstruct/blobs/image_centroids.h"

namespace hamilton::app {

namespace {

struct CalibrateArgs {
  std::string dir;
  int num_distortion = 5;
  double huber_px = 1.5;
  double outlier_sigmas = 5.0;
  int max_iterations = 200;
  int threads = 2;
  int stride = 1;
  bool redetect = false;
};

// What the image front-end did, one line per camera whose take was detected.
void PrintDetection(const SessionCornerSummary& detection) {
  bool any = false;
  for (const CameraCornerSummary& camera : detection.cameras) any |= !camera.skipped;
  if (!any) return;
  std::printf("%-16s %7s %11s %9s %6s  %s\n", "camera", "frames", "with board", "corners", "floor",
              "take");
  for (const CameraCornerSummary& camera : detection.cameras) {
    if (camera.skipped) continue;
    std::printf("%-16s %7d %11d %9ld %6s  %s\n", camera.name.c_str(), camera.frames,
                camera.frames_with_board, camera.corners, camera.floor ? "yes" : "no",
                camera.source.c_str());
  }
  std::printf("board corners detected in %.2f s\n", detection.seconds);
}

void PrintSummary(const RigCalibrationSummary& summary, const std::filesystem::path& rig_path) {
  std::printf("%-16s %7s %9s %9s %10s\n", "camera", "views", "corners", "outliers", "rms_px");
  for (const CameraCalibrationSummary& camera : summary.cameras)
    std::printf("%-16s %7d %9d %9d %10.4f\n", camera.name.c_str(), camera.num_views,
                camera.num_observations, camera.num_outliers, camera.rms_px);
  std::printf(
      "overall RMS reprojection error %.4f px over %d corners, %d board poses "
      "(noise estimate %.4f px)\n",
      summary.rms_px, summary.num_observations, summary.num_board_poses, summary.sigma_estimate_px);
  std::printf("bundle adjustment: %s after %d iterations; calibration took %.2f s\n",
              summary.termination.c_str(), summary.iterations, summary.time_s);
  if (!summary.floor_used)
    std::printf(
        "warning: no floor view: the world frame is camera %s's frame, not Z-up on the "
        "floor\n",
        summary.cameras.front().name.c_str());
  std::printf("wrote %s, results/calibration.toml and results/board_coverage_<camera>.png\n",
              rig_path.string().c_str());
}

void PrintWandSummary(const WandCalibrationSummary& summary, const Rig& rig) {
  std::printf("%-16s %6s %7s %8s %9s %8s %10s\n", "camera", "refl", "frames", "points", "outliers",
              "rms_px", "ray_mm");
  for (const WandCameraSummary& camera : summary.cameras) {
    if (!camera.calibrated) {
      std::printf("%-16s %6d %7d %8s\n", camera.name.c_str(), camera.reflections,
                  camera.frames_identified, "(left out)");
      continue;
    }
    std::printf("%-16s %6d %7d %8d %9d %8.4f %10.3f\n", camera.name.c_str(), camera.reflections,
                camera.frames_identified, camera.points_used, camera.outliers, camera.rms_px,
                camera.mean_ray_error_mm);
  }
  std::printf(
      "overall RMS reprojection error %.4f px over %d centroids of %d wand poses (noise estimate "
      "%.4f px), mean ray error %.3f mm\n",
      summary.rms_px, summary.points_used, summary.frames_used, summary.sigma_estimate_px,
      summary.mean_ray_error_mm);
  if (summary.wand_length_frames > 0)
    std::printf(
        "wand length %.3f mm mean, %.3f mm sd over %d frames (triangulated as free points)\n",
        summary.wand_length_mean_mm, summary.wand_length_sd_mm, summary.wand_length_frames);
  else
    std::printf("one-marker wand: no length; the L-frame set the scale\n");
  std::printf("bundle adjustment: %s after %d iterations; calibration took %.2f s\n",
              summary.termination.c_str(), summary.iterations, summary.time_s);
  if (summary.lframe_used) {
    std::printf("L-frame: %zu markers matched (max distance error %.2f mm, fit RMS %.2f mm)\n",
                summary.lframe.cameras_per_marker.size(),
                1000.0 * summary.lframe.max_distance_error_m, 1000.0 * summary.lframe.rms_fit_m);
  } else if (!rig.cameras.empty()) {
    std::printf(
        "warning: no L-frame take: the world frame is camera %s's frame, not Z-up on the floor\n",
        summary.root_camera.c_str());
  }
  for (const std::string& warning : summary.warnings)
    std::fprintf(stderr, "warning: %s\n", warning.c_str());
}

}  // namespace

namespace {

// A wand or L-frame take recorded as images (calibration/wand/<camera>/, calibration/lframe/
// <camera>/): the marker detector writes the centroid files the wand calibration reads.
void DetectWandImages(const SessionPaths& paths, const SessionConfig& session, int threads,
                      bool quiet) {
  ImageCentroidOptions options;
  options.num_threads = threads;
  for (const std::filesystem::path& folder : {paths.wand_dir(), paths.lframe_dir()}) {
    if (!std::filesystem::is_directory(folder)) continue;
    const ImageCentroidSummary s = DetectTakeCentroids(folder, session.cameras, 0, options);
    if (!quiet && !s.cameras.empty())
      std::printf("%s: blobs detected in the images of %zu cameras, %d frames, %ld centroids\n",
                  folder.string().c_str(), s.cameras.size(), s.frames, s.centroids);
  }
}

}  // namespace

double CalibrateWandTake(const std::filesystem::path& dir, const WandCalibrateFlags& flags,
                         bool quiet) {
  const SessionPaths paths(dir);
  std::optional<Rig> board_intrinsics;
  const SessionConfig session = ReadSessionToml(paths.session_toml());
  DetectWandImages(paths, session, flags.threads, quiet);
  const std::string& first = session.cameras.front();
  if (!std::filesystem::exists(paths.intrinsics_toml()) &&
      (std::filesystem::exists(paths.calibration_corners(first)) ||
       HasCalibrationImages(dir, first))) {
    RigCalibrationOptions board;
    board.bundle_adjustment.num_threads = flags.threads;
    RigCalibrationSummary board_summary;
    board_intrinsics = CalibrateSession(dir, board, &board_summary);
    if (!quiet)
      std::printf("board take: intrinsics of %zu cameras, RMS %.4f px\n",
                  board_intrinsics->cameras.size(), board_summary.rms_px);
  }
  WandCalibrationOptions options;
  options.bundle_adjustment.num_threads = flags.threads;
  options.bundle_adjustment.huber_px = flags.huber_px;
  options.bundle_adjustment.max_iterations = flags.max_iterations;
  options.outlier_sigmas = flags.outlier_sigmas;
  CheckOptions(options);
  if (ShowProgress())
    options.progress = [](const std::string& stage, int done, int total) {
      if (total > 0)
        ProgressLine("%s: %d/%d", stage.c_str(), done, total);
      else
        ProgressLine("%s: %d", stage.c_str(), done);
    };
  WandCalibrationSummary summary;
  const Rig rig =
      CalibrateWandSession(dir, options, &summary, board_intrinsics ? &*board_intrinsics : nullptr);
  ClearProgressLine();
  WriteRigToml(paths.rig_toml(), rig);
  WriteWandCalibrationFigures(dir, rig, summary);
  if (quiet) {
    std::printf(
        "calibrate    %zu cameras from the wand, RMS reprojection error %.4f px, %.2f s -> "
        "rig.toml\n",
        rig.cameras.size(), summary.rms_px, summary.time_s);
    for (const std::string& warning : summary.warnings)
      std::fprintf(stderr, "warning: %s\n", warning.c_str());
  } else {
    PrintWandSummary(summary, rig);
    std::printf("wrote %s, results/calibration.toml and results/wand_coverage_<camera>.png\n",
                paths.rig_toml().c_str());
  }
  return summary.time_s;
}

namespace {

void Run(const CalibrateArgs& args) {
  const std::filesystem::path dir(args.dir);
  CheckInput(std::filesystem::is_directory(dir), args.dir, "", "not a folder");
  if (std::filesystem::is_directory(SessionPaths(dir).wand_dir())) {
    CheckInput(std::filesystem::exists(SessionPaths(dir).session_toml()),
               SessionPaths(dir).session_toml().string(), "",
               "no session.toml: is this a session folder?");
    WandCalibrateFlags flags;
    flags.threads = args.threads;
    flags.huber_px = args.huber_px;
    flags.outlier_sigmas = args.outlier_sigmas;
    flags.max_iterations = args.max_iterations;
    CalibrateWandTake(dir, flags, false);
    return;
  }
  RigCalibrationOptions options;
  options.intrinsics.num_distortion = args.num_distortion;
  options.bundle_adjustment.huber_px = args.huber_px;
  options.bundle_adjustment.max_iterations = args.max_iterations;
  options.bundle_adjustment.num_threads = args.threads;
  options.outlier_sigmas = args.outlier_sigmas;
  CheckOptions(options);
  if (ShowProgress()) {
    options.progress = [](const std::string& stage, int done, int total) {
      if (stage == "board corners")
        ProgressLine("%s: %d %%", stage.c_str(), done);
      else if (total > 0 && stage == "intrinsics")
        ProgressLine("%s: %d/%d", stage.c_str(), done, total);
      else
        ProgressLine("%s: iteration %d", stage.c_str(), done);
    };
  }
  SessionCornerOptions corners;
  corners.stride = args.stride;
  corners.overwrite = args.redetect;
  CheckOptions(corners);
  RigCalibrationSummary summary;
  SessionCornerSummary detection;
  const Rig rig = CalibrateSession(dir, options, &summary, corners, &detection);
  ClearProgressLine();
  PrintDetection(detection);
  const std::filesystem::path rig_path = SessionPaths(dir).rig_toml();
  WriteRigToml(rig_path, rig);
  WriteBoardCalibrationFigures(dir, rig, summary);
  PrintSummary(summary, rig_path);
}

}  // namespace

void RegisterCalibrate(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Calibrate the rig from the session's calibration take: board corners detected in\n"
      "calibration/<camera>/ images or calibration/<camera>.mp4 (.mkv, .avi, ...) videos, or read\n"
      "from calibration/<camera>.corners.csv; the board on the floor (calibration/floor/) sets\n"
      "the world frame, else the first camera does. With a wand take "
      "(calibration/wand/<camera>.csv\n"
      "and [wand] markers_m) the wand calibrates the rig and the L-frame (calibration/lframe/,\n"
      "[lframe] markers_m) sets the world frame; first intrinsics from "
      "calibration/intrinsics.toml,\n"
      "else the board take, else [intrinsics] focal_px; the wand refines k1, k2, p1, p2\n"
      "(--distortion applies to the board). Writes DIR/rig.toml, results/calibration.toml (the\n"
      "figures per camera) and results/<board|wand>_coverage_<camera>.png");
  cmd->add_option("dir", args->dir, "session folder")->required();
  AddDistortionOption(cmd, &args->num_distortion);
  cmd->add_option("--huber", args->huber_px, "Huber loss scale, pixels (0: none)")
      ->capture_default_str();
  cmd->add_option("--outlier-sigmas", args->outlier_sigmas,
                  "drop corners beyond this many noise sigmas, then adjust again (0: keep all)")
      ->capture_default_str();
  cmd->add_option("--max-iterations", args->max_iterations, "bundle adjustment iterations")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "threads for the bundle adjustment")
      ->capture_default_str();
  cmd->add_option("--stride", args->stride,
                  "detect the board in every N-th frame of the calibration take (long videos)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag(
      "--redetect", args->redetect,
      "detect the board corners again even where calibration/<camera>.corners.csv exists");
  cmd->callback([args] { Run(*args); });
}

}  // namespace hamilton::app
