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
};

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
  const std::string problem = options.Check();
  CheckInput(problem.empty(), "", "options", problem);
  if (ShowProgress()) {
    options.progress = [](const std::string& stage, int done, int total) {
      if (total > 0 && stage == "intrinsics")
        std::fprintf(stderr, "\r%s: %d/%d   ", stage.c_str(), done, total);
      else
        std::fprintf(stderr, "\r%s: iteration %d   ", stage.c_str(), done);
      std::fflush(stderr);
    };
  }
  RigCalibrationSummary summary;
  const Rig rig = CalibrateSession(dir, options, &summary);
  if (ShowProgress()) std::fprintf(stderr, "\r%60s\r", "");
  const std::filesystem::path rig_path = SessionPaths(dir).rig_toml();
  WriteRigToml(rig_path, rig);
  PrintSummary(summary, rig_path);
}

}  // namespace

void RegisterCalibrate(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Calibrate the rig from the session's board corners (calibration/<camera>.corners.csv, and\n"
      "calibration/floor/<camera>.corners.csv for the world frame); writes DIR/rig.toml");
  cmd->add_option("dir", args->dir, "session folder")->required();
  cmd->add_option("--distortion", args->num_distortion,
                  "distortion coefficients per camera: 0, 4, 5 or 8")
      ->capture_default_str()
      ->check(CLI::IsMember({0, 4, 5, 8}));
  cmd->add_option("--huber", args->huber_px, "Huber loss scale, pixels (0: none)")
      ->capture_default_str();
  cmd->add_option("--outlier-sigmas", args->outlier_sigmas,
                  "drop corners beyond this many noise sigmas, then adjust again (0: keep all)")
      ->capture_default_str();
  cmd->add_option("--max-iterations", args->max_iterations, "bundle adjustment iterations")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "threads for the bundle adjustment")
      ->capture_default_str();
  cmd->callback([args] { Run(*args); });
}

}  // namespace hamilton::app
