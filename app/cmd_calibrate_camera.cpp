// `hamilton calibrate-camera --board BOARD.toml --out RIG.toml IMAGES...|VIDEO`: one camera's
// intrinsics from images or a video of a moving board; writes a one-camera rig.toml and prints the
// RMS reprojection error.
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/commands.h"
#include "calib/camera_calibration.h"
#include "core/error.h"
#include "core/io/frame_source.h"
#include "core/io/text_io.h"

namespace hamilton::app {

namespace {

struct CalibrateCameraArgs {
  std::string board;
  std::string out;
  std::vector<std::string> inputs;
  std::string name = "cam_01";
  int num_distortion = 5;
  bool fix_aspect = false;
  bool zero_tangential = false;
  int stride = 1;
  int max_views = 60;
  bool no_inverted = false;
  int subpix_window = 0;  // chessboards: fixed cornerSubPix half-window, 0: adaptive
  bool verbose = false;
};

void PrintSummary(const Camera& camera, const CameraIntrinsicsSummary& summary,
                  const std::filesystem::path& out, bool verbose) {
  if (verbose) {
    std::printf("%-40s %6s %8s %5s %9s\n", "view", "frame", "corners", "used", "rms_px");
    for (const CalibrationViewSummary& view : summary.views)
      std::printf("%-40s %6d %8d %5s %9.4f\n",
                  std::filesystem::path(view.source).filename().string().c_str(), view.frame,
                  view.num_corners, view.used ? "yes" : "no", view.rms_px);
  }
  std::printf("board found in %d of %d frames, %d usable, %d used (%d corners)\n",
              summary.num_detected, summary.num_frames, summary.num_usable, summary.num_used,
              summary.num_corners);
  std::printf("fx %.3f  fy %.3f  cx %.3f  cy %.3f  (%d x %d pixels)\n", camera.fx(), camera.fy(),
              camera.cx(), camera.cy(), camera.width, camera.height);
  std::printf("distortion");
  for (int i = 0; i < camera.num_distortion; ++i) std::printf(" %.6g", camera.intrinsics[kK1 + i]);
  std::printf("\n");
  std::printf(
      "RMS reprojection error %.4f px per component (OpenCV's calibrateCamera RMS %.4f px), "
      "%.2f s\n",
      summary.rms_px, summary.opencv_rms_px, summary.time_s);
  std::printf("wrote %s\n", out.string().c_str());
}

void Run(const CalibrateCameraArgs& args) {
  const std::filesystem::path board_path(args.board);
  CheckInput(std::filesystem::is_regular_file(board_path), args.board, "", "no such file");
  const BoardConfig board = ReadBoardToml(board_path);
  // ReadBoardToml ran board.Check(); what the detectors need besides (a known AprilTag family, a
  // dictionary with enough markers) is the same check as `hamilton calibrate`'s.
  const std::string board_problem = BoardDetectorProblem(board);
  CheckInput(board_problem.empty(), args.board, "[board]", board_problem);
  CheckInput(!args.inputs.empty(), "", "arguments", "give images or one video");

  CameraIntrinsicsOptions options;
  options.camera_name = args.name;
  options.num_distortion = args.num_distortion;
  options.fix_aspect_ratio = args.fix_aspect;
  options.zero_tangential = args.zero_tangential;
  options.video_stride = args.stride;
  options.max_views = args.max_views;
  options.detector.try_inverted = !args.no_inverted;
  options.detector.chessboard.fixed_half_window_px = args.subpix_window;
  CheckOptions(options);
  if (ShowProgress())
    options.progress = [](int done, int total) {
      if (total > 0)
        ProgressLine("detecting the board: %d/%d", done, total);
      else
        ProgressLine("detecting the board: frame %d", done);
    };

  CameraIntrinsicsSummary summary;
  Camera camera;
  const bool video = args.inputs.size() == 1 && LooksLikeVideo(args.inputs[0]);
  if (video) {
    camera = CalibrateCameraFromVideo(board, args.inputs[0], options, &summary);
  } else {
    for (const std::string& input : args.inputs)
      CheckInput(!LooksLikeVideo(input), input, "", "give one video alone, or images");
    const std::vector<std::filesystem::path> images(args.inputs.begin(), args.inputs.end());
    camera = CalibrateCameraFromImages(board, images, options, &summary);
  }
  ClearProgressLine();
  Rig rig;
  rig.cameras.push_back(camera);
  rig.adjusted = false;
  rig.error_px = summary.rms_px;
  const std::filesystem::path out(args.out);
  WriteRigToml(out, rig);
  PrintSummary(camera, summary, out, args.verbose);
}

}  // namespace

void RegisterCalibrateCamera(CLI::App& app) {
  auto args = std::make_shared<CalibrateCameraArgs>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate-camera",
      "Calibrate one camera's intrinsics from images or one video of a moving board (charuco,\n"
      "apriltag_grid or chessboard, described by the [board] table of BOARD.toml); writes a\n"
      "one-camera rig.toml and prints the RMS reprojection error");
  cmd->add_option("--board", args->board, "BOARD.toml holding a [board] table (as session.toml's)")
      ->required();
  cmd->add_option("--out", args->out, "the rig.toml to write (atomically)")->required();
  cmd->add_option("inputs", args->inputs, "images, or one video (.mp4, .mkv, .avi, ...)")
      ->required();
  cmd->add_option("--name", args->name, "the camera's name in the rig")->capture_default_str();
  AddDistortionOption(cmd, &args->num_distortion, "distortion coefficients");
  cmd->add_flag("--fix-aspect", args->fix_aspect, "keep fx = fy");
  cmd->add_flag("--zero-tangential", args->zero_tangential, "keep p1 = p2 = 0");
  cmd->add_option("--stride", args->stride, "videos: detect in every N-th frame")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-views", args->max_views,
                  "views given to the calibration, evenly spread over the take")
      ->capture_default_str()
      ->check(CLI::Range(3, 100000));
  cmd->add_option("--subpix-window", args->subpix_window,
                  "chessboards: a fixed cornerSubPix half-window of N px in every view (11 gives\n"
                  "OpenCV's samples' corners); default 0: 0.4 of the corner spacing, at most 11,\n"
                  "which is more accurate (docs/board_detection.md)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--no-inverted", args->no_inverted,
                "do not look for boards printed white on black");
  cmd->add_flag("--verbose", args->verbose, "print every view's corners and error");
  cmd->callback([args] { Run(*args); });
}

}  // namespace hamilton::app
