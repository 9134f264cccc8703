// `hamilton calibrate DIR`: multi-camera calibration from the session's board corners
// (calibration/<camera>.corners.csv and calibration/floor/<camera>.corners.csv); writes
// DIR/rig.toml and prints each camera's RMS reprojection error.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "app/commands.h"
#include "calib/calibrate_rig.h"
#include "core/error.h"
#include "core/io/text_io.h"
#include "core/session.h"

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
  std::printf("wrote %s\n", rig_path.string().c_str());
}

void Run(const CalibrateArgs& args) {
  const std::filesystem::path dir(args.dir);
  CheckInput(std::filesystem::is_directory(dir), args.dir, "", "not a folder");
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
      "the world frame, else the first camera does. Writes DIR/rig.toml");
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
