// ChArUco corner accuracy against exact truth, by the size of the squares in the image: the board
// of the synthetic presets (8 x 6 squares of 0.10 m, markers 0.075 m, DICT_6X6_250) rendered by
// synthetic/render/board_render.h through a 1280 x 1024 camera with distortion like the presets'
// (synthetic/rig_generator.h), blur 0.6 px, read noise 1.5 + shot noise, at random poses whose
// squares span ~11-110 px and tilts 0-60 degrees. Every CharucoDetector setting below detects
// every view; corner errors against the true projections (pixel-centre convention: pixel (u, v)'s
// centre is at (u, v), as the renderer and Camera::Project use) are binned by the corner's square
// size: the shorter of the two image lengths of one square side through the corner along the
// board's x and y. With --calibrate, each setting's corners also calibrate the camera
// (calib/camera_calibration.h, 5 coefficients), all corners and only those of squares >= 16 px.
// Run:
//   ninja -C build-charuco charuco_corner_bench
//   ./build-charuco/bench/charuco_corner_bench --views 200 --seed 1 [--calibrate 1]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Geometry>

#include "calib/camera_calibration.h"
#include "calib/detect/charuco_detector.h"
#include "core/board.h"
#include "core/camera.h"
#include "synthetic/random.h"
#include "synthetic/render/board_render.h"
#include "synthetic/render/render_util.h"
#include "synthetic/synthetic_session.h"

namespace hamilton {
namespace {

constexpr int kWidth = 1280, kHeight = 1024;

BoardConfig PresetBoard() { return SyntheticSessionOptions::DefaultSyntheticBoard(); }

// A camera like GenerateSyntheticRig's defaults (focal 1100-1250 px, k1 -0.10..-0.05, k2 0..0.02,
// tangential up to 2e-4), at the world origin.
Camera TrueCamera() {
  Eigen::Matrix3d k;
  k << 1175.0, 0, 643.1, 0, 1175.0, 507.3, 0, 0, 1;
  Camera camera =
      MakeCamera("cam_01", kWidth, kHeight, k, {-0.075, 0.012, 1.3e-4, -0.8e-4, 0.0}, Rigid3d());
  camera.num_distortion = 5;
  return camera;
}

struct Setting {
  std::string name;
  CharucoDetectorOptions options;
};

std::vector<Setting> Settings() {
  std::vector<Setting> settings;
  CharucoDetectorOptions before;  // the refinement before this bench: cornerSubPix, [2, 15] px
  before.refinement = CornerRefinement::kCornerSubPix;
  before.smoothing_sigma_px = 0.0;
  settings.push_back({"cornerSubPix, half-window 0.8 margin in [2, 15] (before)", before});
  CharucoDetectorOptions min3 = before;
  min3.min_window_px = 3;
  settings.push_back({"cornerSubPix, half-window 0.8 margin in [3, 15]", min3});
  CharucoDetectorOptions wide = before;
  wide.window_ratio = 1.2;
  settings.push_back({"cornerSubPix, half-window 1.2 margin in [2, 15]", wide});
  struct Saddle {
    double sigma, ratio, reach;
  };
  for (const Saddle& v : {Saddle{1.0, 0.8, 4.0}, Saddle{1.0, 0.6, 4.0}, Saddle{0.0, 0.6, 4.0},
                          Saddle{0.7, 0.5, 4.0}, Saddle{0.7, 0.6, 3.0}}) {
    CharucoDetectorOptions o;
    o.refinement = CornerRefinement::kSaddleFit;  // everywhere
    o.smoothing_sigma_px = v.sigma;
    o.saddle_reach_ratio = v.ratio;
    o.saddle_max_reach_px = v.reach;
    char name[96];
    std::snprintf(name, sizeof(name), "saddle fit, blur %.1f, reach %.1f margin <= %.0f px",
                  v.sigma, v.ratio, v.reach);
    settings.push_back({name, o});
  }
  CharucoDetectorOptions saddle;
  saddle.refinement = CornerRefinement::kSaddleFit;
  settings.push_back({"saddle fit, blur 0.7, reach 0.6 margin <= 4 px, everywhere", saddle});
  CharucoDetectorOptions auto8;
  auto8.saddle_below_window_px = 8;
  settings.push_back({"saddle fit where cornerSubPix's window < 8 px", auto8});
  settings.push_back({"saddle fit where cornerSubPix's window < 5 px (default)", {}});
  return settings;
}

// One rendered view with its truth: pixels of every corner and its square size in pixels.
struct View {
  Rigid3d cam_from_board;
  cv::Mat image;
  std::vector<Eigen::Vector2d> truth;
  std::vector<double> square_px;
};

Eigen::Vector2d Project(const Camera& camera, const Rigid3d& cam_from_board,
                        const Eigen::Vector3d& p) {
  const std::optional<Eigen::Vector2d> pixel = camera.Project(cam_from_board * p);
  return pixel ? *pixel : Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
}

// The whole board (its outer edge and white border) inside the image, 8 px from its edges.
bool BoardInImage(const Camera& camera, const BoardConfig& board, const Rigid3d& cam_from_board) {
  const double w = board.cols * board.square_m, h = board.rows * board.square_m,
               b = 0.5 * board.square_m;
  for (int i = 0; i <= 8; ++i)
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(-b + (w + 2 * b) * i / 8, -b, 0),
                                     Eigen::Vector3d(-b + (w + 2 * b) * i / 8, h + b, 0),
                                     Eigen::Vector3d(-b, -b + (h + 2 * b) * i / 8, 0),
                                     Eigen::Vector3d(w + b, -b + (h + 2 * b) * i / 8, 0)}) {
      if ((cam_from_board * p).z() <= 0.1) return false;
      const Eigen::Vector2d pixel = Project(camera, cam_from_board, p);
      if (!pixel.allFinite() || !camera.InImage(pixel, 8.0)) return false;
    }
  return true;
}

// A board whose frontal squares are `square_px` pixels, tilted by `tilt_rad` about a random axis
// in its plane, turned in its plane at random, its centre towards a random pixel; the identity
// rotation shows the printed face (-z) to the camera.
bool RandomPose(const Camera& camera, const BoardConfig& board, double square_px, double tilt_rad,
                Rng* rng, Rigid3d* cam_from_board) {
  for (int attempt = 0; attempt < 400; ++attempt) {
    const double azimuth = rng->Uniform(0.0, 2.0 * M_PI);
    const Eigen::Quaterniond tilt(
        Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d(std::cos(azimuth), std::sin(azimuth), 0.0)));
    const Eigen::Quaterniond spin(
        Eigen::AngleAxisd(rng->Uniform(0.0, 2.0 * M_PI), Eigen::Vector3d::UnitZ()));
    const Eigen::Quaterniond rotation = tilt * spin;
    const Eigen::Vector2d target(rng->Uniform(0.2, 0.8) * kWidth, rng->Uniform(0.2, 0.8) * kHeight);
    const Eigen::Vector2d n = camera.UndistortToNormalized(target);
    const double depth = camera.fx() * board.square_m / square_px;
    const Eigen::Vector3d centre = depth * Eigen::Vector3d(n.x(), n.y(), 1.0);
    const Eigen::Vector3d middle(0.5 * board.cols * board.square_m,
                                 0.5 * board.rows * board.square_m, 0.0);
    const Rigid3d pose(rotation, centre - rotation * middle);
    if (!BoardInImage(camera, board, pose)) continue;
    *cam_from_board = pose;
    return true;
  }
  return false;
}

std::vector<View> MakeViews(const Camera& camera, const BoardConfig& board, int num_views,
                            uint64_t seed) {
  Rng rng = Rng::Stream(seed, "charuco_corner_bench");
  BoardRenderOptions render;
  render.seed = seed;
  const BoardTexture texture(board, render);
  const cv::Mat map = UndistortionMap(camera);
  const std::vector<Eigen::Vector3d> corners = board.CornersInBoard();
  const double s = board.square_m;
  std::vector<View> views;
  while (static_cast<int>(views.size()) < num_views) {
    const double square_px = std::exp(rng.Uniform(std::log(11.0), std::log(110.0)));
    const double tilt = rng.Uniform(0.0, 60.0) * M_PI / 180.0;
    View view;
    if (!RandomPose(camera, board, square_px, tilt, &rng, &view.cam_from_board)) continue;
    const double gain = rng.Uniform(render.gain_min, render.gain_max);
    const double offset = rng.Uniform(render.offset_min, render.offset_max);
    view.image = RenderBoardView(camera, map, texture, view.cam_from_board, gain, offset, render,
                                 Mix64(seed * 100000 + views.size()));
    for (const Eigen::Vector3d& c : corners) {
      view.truth.push_back(Project(camera, view.cam_from_board, c));
      const Eigen::Vector3d dx(0.5 * s, 0, 0), dy(0, 0.5 * s, 0);
      const double sx = (Project(camera, view.cam_from_board, c + dx) -
                         Project(camera, view.cam_from_board, c - dx))
                            .norm();
      const double sy = (Project(camera, view.cam_from_board, c + dy) -
                         Project(camera, view.cam_from_board, c - dy))
                            .norm();
      view.square_px.push_back(std::min(sx, sy));
    }
    views.push_back(std::move(view));
  }
  return views;
}

// Square-size bins, pixels: [kBins[i], kBins[i + 1]).
const std::vector<double> kBins = {0, 10, 15, 20, 30, 45, 70, 1e9};

int BinOf(double square_px) {
  for (size_t i = 0; i + 1 < kBins.size(); ++i)
    if (square_px < kBins[i + 1]) return static_cast<int>(i);
  return static_cast<int>(kBins.size()) - 2;
}

std::string BinName(int b) {
  char name[32];
  if (kBins[b + 1] > 1e8)
    std::snprintf(name, sizeof(name), ">= %.0f", kBins[b]);
  else
    std::snprintf(name, sizeof(name), "%.0f-%.0f", kBins[b], kBins[b + 1]);
  return name;
}

struct BinErrors {
  std::vector<double> errors;  // lengths, px
  long truth = 0;              // corners in the views of this bin
  long over_half_px = 0;
  void Add(double e) {
    errors.push_back(e);
    if (e > 0.5) ++over_half_px;
  }
  double Rms() const {
    double sq = 0;
    for (double e : errors) sq += e * e;
    return errors.empty() ? 0.0 : std::sqrt(sq / errors.size());
  }
  double Quantile(double q) {
    if (errors.empty()) return 0.0;
    std::sort(errors.begin(), errors.end());
    return errors[std::min(errors.size() - 1, static_cast<size_t>(q * errors.size()))];
  }
};

struct Args {
  int views = 200;
  uint64_t seed = 1;
  bool calibrate = false;
};

// Calibrates from the detections' corners whose square is at least `min_square_px`; prints the
// intrinsics' errors against the truth.
void CalibrateAndPrint(const std::vector<View>& views, const std::vector<BoardDetection>& found,
                       const BoardConfig& board, const Camera& truth, double min_square_px) {
  std::vector<BoardView> board_views;
  for (size_t v = 0; v < views.size(); ++v) {
    BoardDetection kept;
    for (int i = 0; i < found[v].size(); ++i) {
      if (views[v].square_px[found[v].corner_ids[i]] < min_square_px) continue;
      kept.corner_ids.push_back(found[v].corner_ids[i]);
      kept.pixels.push_back(found[v].pixels[i]);
    }
    if (kept.size() >= 8)
      board_views.push_back(MakeDetectionView(kept, board, static_cast<int>(v), "rendered"));
  }
  CameraIntrinsicsOptions options;
  options.max_views = 60;  // evenly spread over the views; the solve's cost grows as its cube
  CameraIntrinsicsSummary summary;
  const Camera c =
      CalibrateCameraFromViews(board_views, kWidth, kHeight, "rendered", options, &summary);
  std::printf(
      "    squares >= %2.0f px: %3d views %5d corners  fx %+.3f fy %+.3f cx %+.3f cy %+.3f px  "
      "k1 %+.5f k2 %+.5f  rms %.4f px\n",
      min_square_px, summary.num_used, summary.num_corners, c.fx() - truth.fx(),
      c.fy() - truth.fy(), c.cx() - truth.cx(), c.cy() - truth.cy(),
      c.intrinsics[kK1] - truth.intrinsics[kK1], c.intrinsics[kK2] - truth.intrinsics[kK2],
      summary.rms_px);
}

void Run(const Args& args) {
  const BoardConfig board = PresetBoard();
  const Camera camera = TrueCamera();
  std::printf(
      "ChArUco 8 x 6 x 0.10 m, markers 0.075 m, DICT_6X6_250; %d x %d, f %.0f px, k1 %.3f; "
      "%d views, seed %llu; blur 0.6 px, noise 1.5 + shot\n",
      kWidth, kHeight, camera.fx(), camera.intrinsics[kK1], args.views,
      static_cast<unsigned long long>(args.seed));
  std::fflush(stdout);
  const std::vector<View> views = MakeViews(camera, board, args.views, args.seed);
  for (const Setting& setting : Settings()) {
    const CharucoDetector detector(board, setting.options);
    std::vector<BinErrors> bins(kBins.size() - 1);
    BinErrors all;
    std::vector<BoardDetection> found;
    for (const View& view : views) {
      for (double s : view.square_px) ++bins[BinOf(s)].truth;
      all.truth += static_cast<long>(view.truth.size());
      found.push_back(detector.Detect(view.image));
      const BoardDetection& d = found.back();
      for (int i = 0; i < d.size(); ++i) {
        const int id = d.corner_ids[i];
        const double e = (d.pixels[i] - view.truth[id]).norm();
        bins[BinOf(view.square_px[id])].Add(e);
        all.Add(e);
      }
    }
    std::printf("\n%s\n", setting.name.c_str());
    std::printf("  | square px | found / all | RMS px | p99 px | max px | > 0.5 px |\n");
    std::printf("  |---|---|---|---|---|---|\n");
    for (size_t b = 0; b < bins.size(); ++b) {
      if (bins[b].truth == 0) continue;
      std::printf("  | %s | %zu / %ld | %.3f | %.3f | %.3f | %ld |\n",
                  BinName(static_cast<int>(b)).c_str(), bins[b].errors.size(), bins[b].truth,
                  bins[b].Rms(), bins[b].Quantile(0.99), bins[b].Quantile(1.0),
                  bins[b].over_half_px);
    }
    std::printf("  | all | %zu / %ld | %.3f | %.3f | %.3f | %ld |\n", all.errors.size(), all.truth,
                all.Rms(), all.Quantile(0.99), all.Quantile(1.0), all.over_half_px);
    if (args.calibrate)
      for (double min_square : {0.0, 16.0})
        CalibrateAndPrint(views, found, board, camera, min_square);
    std::fflush(stdout);
  }
}

}  // namespace
}  // namespace hamilton

int main(int argc, char** argv) {
  hamilton::Args args;
  CLI::App app("ChArUco corner refinements against rendered truth, by square size");
  app.add_option("--views", args.views, "rendered views")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--seed", args.seed, "seed of the poses and the noise")->capture_default_str();
  app.add_option("--calibrate", args.calibrate, "also calibrate with each refinement (0 or 1)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  hamilton::Run(args);
  return 0;
}
