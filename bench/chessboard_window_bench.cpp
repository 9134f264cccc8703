// Which cornerSubPix window gives the most accurate chessboard corners and intrinsics, against
// known truth: a 10 x 7 chessboard (9 x 6 inner corners, 25 mm squares) rendered through a 640 x
// 480 camera like the one of OpenCV's left*.jpg photos (the intrinsics and distortion of
// opencv460_reference_results.json), in 18 views like the photos' (their 13 poses, jittered, and 5
// random ones), blurred, noisy and JPEG-compressed. For each corner refinement (fixed half-windows,
// windows of a ratio of the corner spacing, findChessboardCornersSB) it prints the corner error
// against the true projections and the error of cv::calibrateCamera's fx, fy, cx, cy (5
// coefficients, flags 0) against the true camera, per seed and averaged; with --photos, also the
// calibration of the 13 real photos with each refinement. --print opencv renders the photos'
// board, whose outer squares are cut (PrintLayout). Run:
//   ninja -C build-chess chessboard_window_bench
//   ./build-chess/bench/chessboard_window_bench --seeds 3 --jpeg 90 --print opencv --photos DIR
// (DIR: ../shared/data/images/chessboard-opencv; --print full for the whole-square board)
// Pixel-centre convention throughout (pixel (u, v)'s centre is at (u, v)), as OpenCV's
// cornerSubPix and calibrateCamera.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "calib/detect/chessboard_detector.h"
#include "core/board.h"
#include "core/camera.h"
#include "synthetic/random.h"
#include "synthetic/render/board_render.h"
#include "synthetic/render/render_util.h"

namespace hamilton {
namespace {

constexpr int kWidth = 640, kHeight = 480;

// One corner refinement under test: the project's detector with these options, or OpenCV's
// findChessboardCornersSB (the detector's flags for its fallback).
struct Setting {
  std::string name;
  bool sector_based = false;
  ChessboardDetectorOptions options;
};

std::vector<Setting> Settings() {
  std::vector<Setting> settings;
  for (int half : {3, 5, 7, 9, 11}) {
    Setting s{"fixed " + std::to_string(half) + " px", false, {}};
    s.options.window_ratio = 1e3;  // always clamped to the cap: a fixed half-window
    s.options.max_half_window_px = half;
    settings.push_back(s);
  }
  for (double ratio : {0.4, 0.5, 0.75}) {
    char name[32];
    std::snprintf(name, sizeof(name), "ratio %.2f cap 11", ratio);
    Setting s{name, false, {}};
    s.options.window_ratio = ratio;
    s.options.max_half_window_px = 11;
    settings.push_back(s);
  }
  settings.push_back(Setting{"findChessboardCornersSB", true, {}});
  return settings;
}

BoardConfig Chessboard() {
  BoardConfig board;
  board.type = BoardType::kChessboard;
  board.cols = 10;
  board.rows = 7;
  board.square_m = 0.025;
  return board;
}

// opencv460_reference_results.json, "left" / "flags0".
Camera TrueCamera() {
  Eigen::Matrix3d k;
  k << 536.0742564017249, 0, 342.3700030517329, 0, 536.017168423211, 235.53759239656185, 0, 0, 1;
  return MakeCamera("left", kWidth, kHeight, k,
                    {-0.2650900382150153, -0.04673254235418284, 0.0018332382998097678,
                     -0.00031465316449915125, 0.25227423723315995},
                    Rigid3d());
}

// Corner pixels, board order; empty when the board is not found.
std::vector<cv::Point2f> DetectCorners(const cv::Mat& grey, const BoardConfig& board,
                                       const Setting& setting) {
  if (setting.sector_based) {
    std::vector<cv::Point2f> grid;
    if (!cv::findChessboardCornersSB(grey, cv::Size(board.cols - 1, board.rows - 1), grid,
                                     cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_ACCURACY))
      return {};
    return grid;
  }
  const BoardDetection detection = ChessboardDetector(board, setting.options).Detect(grey);
  std::vector<cv::Point2f> pixels;
  for (const Eigen::Vector2d& p : detection.pixels)
    pixels.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  return pixels;
}

std::vector<cv::Point3f> ObjectPoints(const BoardConfig& board, const std::vector<int>& ids) {
  const std::vector<Eigen::Vector3d> corners = board.CornersInBoard();
  std::vector<cv::Point3f> points;
  for (int id : ids)
    points.emplace_back(static_cast<float>(corners[id].x()), static_cast<float>(corners[id].y()),
                        0.0f);
  return points;
}

struct Calibration {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double opencv_rms_px = 0;  // cv::calibrateCamera's RMS (sqrt of the mean squared distance)
};

// cv::calibrateCamera with 5 distortion coefficients and flags 0, as the reference.
Calibration Calibrate(const std::vector<std::vector<cv::Point3f>>& object_points,
                      const std::vector<std::vector<cv::Point2f>>& image_points) {
  cv::Mat k, d;
  std::vector<cv::Mat> rvecs, tvecs;
  Calibration c;
  c.opencv_rms_px = cv::calibrateCamera(object_points, image_points, cv::Size(kWidth, kHeight), k,
                                        d, rvecs, tvecs, 0);
  c.fx = k.at<double>(0, 0);
  c.fy = k.at<double>(1, 1);
  c.cx = k.at<double>(0, 2);
  c.cy = k.at<double>(1, 2);
  return c;
}

// ---------------------------------------------------------------------------------------------
// Rendered views.

struct View {
  Rigid3d cam_from_board;
  double blur_sigma_px = 1.0;
  double white = 200, black = 30, background = 100;  // grey levels
};

Rigid3d FromRodrigues(double rx, double ry, double rz, double tx, double ty, double tz) {
  const Eigen::Vector3d r(rx, ry, rz);
  const double angle = r.norm();
  const Eigen::Quaterniond q(angle > 0 ? Eigen::AngleAxisd(angle, r / angle)
                                       : Eigen::AngleAxisd::Identity());
  return Rigid3d(q, Eigen::Vector3d(tx, ty, tz));
}

// cam_from_board of the 13 left photos (solvePnP with the reference camera on our corners, the
// board in our corner order): Rodrigues vector, then translation in metres.
std::vector<Rigid3d> PhotoPoses() {
  const double poses[13][6] = {
      {0.1685, 0.2758, 0.0135, -0.0996, -0.1345, 0.4024},    // left01.jpg
      {0.4204, 0.6575, -1.3357, -0.0852, 0.0959, 0.3729},    // left02.jpg
      {-0.2770, 0.1869, 0.3548, -0.0538, -0.1308, 0.3298},   // left03.jpg
      {-0.1108, 0.2397, -0.0021, -0.1225, -0.0918, 0.3396},  // left04.jpg
      {-0.2919, 0.4283, 1.3127, 0.0779, -0.1428, 0.3280},    // left05.jpg
      {0.4077, 0.3038, 1.6491, 0.1919, -0.0874, 0.3237},     // left06.jpg
      {0.1803, 0.3444, 1.8689, 0.0500, -0.0882, 0.3826},     // left07.jpg
      {-0.0910, 0.4797, 1.7534, 0.1088, -0.1069, 0.3179},    // left08.jpg
      {0.2022, -0.4262, 0.1324, -0.0846, -0.1074, 0.2635},   // left09.jpg
      {-0.4193, -0.4999, 1.3355, 0.0631, -0.1402, 0.3495},   // left11.jpg
      {-0.2385, 0.3478, 1.5307, 0.0755, -0.1266, 0.3298},    // left12.jpg
      {0.4661, -0.2861, 1.2387, 0.0497, -0.1186, 0.2753},    // left13.jpg
      {-0.1702, -0.4714, 1.3460, 0.0637, -0.1379, 0.3164},   // left14.jpg
  };
  std::vector<Rigid3d> out;
  for (const auto& p : poses) out.push_back(FromRodrigues(p[0], p[1], p[2], p[3], p[4], p[5]));
  return out;
}

// True pixels of the inner corners; false when one is behind the camera or closer than
// `margin_px` to the image border.
bool TrueCorners(const Camera& camera, const BoardConfig& board, const Rigid3d& cam_from_board,
                 double margin_px, std::vector<Eigen::Vector2d>* pixels) {
  pixels->clear();
  for (const Eigen::Vector3d& corner : board.CornersInBoard()) {
    const std::optional<Eigen::Vector2d> p = camera.Project(cam_from_board * corner);
    if (!p || !camera.InImage(*p, margin_px)) return false;
    pixels->push_back(*p);
  }
  return true;
}

double SmallestSpacing(const std::vector<Eigen::Vector2d>& pixels, int nc, int nr) {
  double spacing = std::numeric_limits<double>::infinity();
  for (int r = 0; r < nr; ++r)
    for (int c = 0; c < nc; ++c) {
      const Eigen::Vector2d& p = pixels[r * nc + c];
      if (c + 1 < nc) spacing = std::min(spacing, (pixels[r * nc + c + 1] - p).norm());
      if (r + 1 < nr) spacing = std::min(spacing, (pixels[(r + 1) * nc + c] - p).norm());
    }
  return spacing;
}

// The view keeps every inner corner 12 px inside the image (a half-window 11 fits) and the
// board's outer squares inside it (findChessboardCorners needs them), corners 18-50 px apart.
bool GoodPose(const Camera& camera, const BoardConfig& board, const Rigid3d& cam_from_board) {
  std::vector<Eigen::Vector2d> pixels;
  if (!TrueCorners(camera, board, cam_from_board, 12.0, &pixels)) return false;
  const double s = board.square_m;
  for (double x : {0.0, board.cols * s})
    for (double y : {0.0, board.rows * s}) {
      const std::optional<Eigen::Vector2d> p =
          camera.Project(cam_from_board * Eigen::Vector3d(x, y, 0));
      if (!p || !camera.InImage(*p, 2.0)) return false;
    }
  const double spacing = SmallestSpacing(pixels, board.cols - 1, board.rows - 1);
  return spacing >= 18.0 && spacing <= 50.0;
}

Eigen::Quaterniond RandomTilt(Rng* rng, double max_rad) {
  const double azimuth = rng->Uniform(0.0, 2.0 * M_PI);
  return Eigen::Quaterniond(Eigen::AngleAxisd(
      rng->Uniform(0.0, max_rad), Eigen::Vector3d(std::cos(azimuth), std::sin(azimuth), 0.0)));
}

// A photo pose turned by up to 4 degrees and moved by up to 1.5 cm (2.5 cm in depth).
Rigid3d Jitter(const Rigid3d& pose, Rng* rng) {
  const Eigen::Vector3d axis = Eigen::Vector3d(rng->Gaussian(), rng->Gaussian(), rng->Gaussian());
  const Eigen::Quaterniond turn(
      Eigen::AngleAxisd(rng->Uniform(0.0, 4.0 * M_PI / 180.0), axis.normalized()));
  const Eigen::Vector3d shift(rng->Uniform(-0.015, 0.015), rng->Uniform(-0.015, 0.015),
                              rng->Uniform(-0.025, 0.025));
  return Rigid3d(turn * pose.rotation, pose.translation + shift);
}

// A board 0.3-0.5 m away, tilted by up to 40 degrees, turned in its plane at random, its centre
// towards a random point of the image.
Rigid3d RandomPose(const Camera& camera, const BoardConfig& board, Rng* rng) {
  const Eigen::Quaterniond spin(
      Eigen::AngleAxisd(rng->Uniform(0.0, 2.0 * M_PI), Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond rotation = RandomTilt(rng, 40.0 * M_PI / 180.0) * spin;
  const Eigen::Vector2d target(rng->Uniform(0.0, kWidth - 1.0), rng->Uniform(0.0, kHeight - 1.0));
  const Eigen::Vector2d n = camera.UndistortToNormalized(target);
  const Eigen::Vector3d centre = rng->Uniform(0.3, 0.5) * Eigen::Vector3d(n.x(), n.y(), 1.0);
  const Eigen::Vector3d middle(0.5 * board.cols * board.square_m, 0.5 * board.rows * board.square_m,
                               0.0);
  return Rigid3d(rotation, centre - rotation * middle);
}

View RandomLight(const Rigid3d& cam_from_board, Rng* rng) {
  View view;
  view.cam_from_board = cam_from_board;
  view.blur_sigma_px = rng->Uniform(0.7, 1.2);
  view.white = rng->Uniform(150.0, 220.0);
  view.black = rng->Uniform(20.0, 45.0);
  view.background = rng->Uniform(60.0, 160.0);
  return view;
}

// The photos' 13 poses jittered, then 5 random ones.
std::vector<View> MakeViews(const Camera& camera, const BoardConfig& board, uint64_t seed) {
  Rng rng = Rng::Stream(seed, "views");
  std::vector<View> views;
  for (const Rigid3d& photo : PhotoPoses()) {
    Rigid3d pose = photo;
    for (int attempt = 0; attempt < 100; ++attempt) {
      const Rigid3d candidate = Jitter(photo, &rng);
      if (!GoodPose(camera, board, candidate)) continue;
      pose = candidate;
      break;
    }
    views.push_back(RandomLight(pose, &rng));
  }
  while (views.size() < 18) {
    const Rigid3d pose = RandomPose(camera, board, &rng);
    if (GoodPose(camera, board, pose)) views.push_back(RandomLight(pose, &rng));
  }
  return views;
}

// The camera of an image `n` times finer: its pixel (U, V) is centred on the coarse image's
// ((U + 0.5) / n - 0.5, (V + 0.5) / n - 0.5), so that n x n fine pixels tile one coarse pixel.
Camera FineCamera(const Camera& camera, int n) {
  Camera fine = camera;
  fine.width = camera.width * n;
  fine.height = camera.height * n;
  fine.intrinsics[kFx] = n * camera.fx();
  fine.intrinsics[kFy] = n * camera.fy();
  fine.intrinsics[kCx] = n * (camera.cx() + 0.5) - 0.5;
  fine.intrinsics[kCy] = n * (camera.cy() + 0.5) - 0.5;
  return fine;
}

// How the board is printed. `full`: every square whole, a white margin of 0.75 squares. `opencv`:
// like the board of OpenCV's left*.jpg photos, whose outer column of squares on a short side is cut
// to about half a square by the paper's edge: both outer columns 0.55 squares wide (the photos'
// poses come from our corner order, whose end is not the same physical end in every photo), a
// white margin of 0.2 squares, then the grey clipboard (0.65 of the white) 0.6 squares wide.
struct PrintLayout {
  double margin_squares = 0.75;
  double end_column_squares = 1.0;
  double frame_squares = 0.0;
  double frame_level = 0.65;  // of the white
};

PrintLayout OpenCvPrint() { return PrintLayout{0.2, 0.55, 0.6, 0.65}; }

// Radiance of the printed face at board point (x, y) metres: squares (i + j) even black, the
// margin white, then the frame, the room beyond.
float BoardRadiance(const BoardConfig& board, const PrintLayout& print, const View& view, double x,
                    double y) {
  const double s = board.square_m, cut = (1.0 - print.end_column_squares) * s;
  const double x0 = cut, x1 = board.cols * s - cut, h = board.rows * s;
  const double margin = print.margin_squares * s, frame = margin + print.frame_squares * s;
  if (x < x0 - frame || y < -frame || x >= x1 + frame || y >= h + frame)
    return static_cast<float>(view.background);
  if (x < x0 - margin || y < -margin || x >= x1 + margin || y >= h + margin)
    return static_cast<float>(print.frame_level * view.white);
  if (x < x0 || y < 0 || x >= x1 || y >= h) return static_cast<float>(view.white);
  const long i = static_cast<long>(std::floor(x / s)), j = static_cast<long>(std::floor(y / s));
  return static_cast<float>((i + j) % 2 == 0 ? view.black : view.white);
}

// The view as an 8-bit image: point samples of the fine image (`fine_map` is UndistortionMap of
// FineCamera(camera, n)) area-averaged n x n into pixels, Gaussian blur, noise of 2 grey levels,
// then JPEG at `jpeg_quality` (0: none).
cv::Mat RenderView(const cv::Mat& fine_map, int n, const BoardConfig& board,
                   const PrintLayout& print, const View& view, uint64_t noise_seed,
                   int jpeg_quality) {
  const Rigid3d board_from_cam = view.cam_from_board.Inverse();
  const Eigen::Matrix3d r = board_from_cam.RotationMatrix();
  const Eigen::Vector3d t = board_from_cam.translation;
  cv::Mat fine(fine_map.rows, fine_map.cols, CV_32F);
  for (int v = 0; v < fine.rows; ++v) {
    const cv::Vec2f* map = fine_map.ptr<cv::Vec2f>(v);
    float* out = fine.ptr<float>(v);
    for (int u = 0; u < fine.cols; ++u) {
      const Eigen::Vector3d d = r * Eigen::Vector3d(map[u][0], map[u][1], 1.0);
      const double s = -t.z() / d.z();
      out[u] = s > 0 ? BoardRadiance(board, print, view, t.x() + s * d.x(), t.y() + s * d.y())
                     : static_cast<float>(view.background);
    }
  }
  cv::Mat radiance;
  cv::resize(fine, radiance, cv::Size(fine.cols / n, fine.rows / n), 0, 0, cv::INTER_AREA);
  cv::GaussianBlur(radiance, radiance, cv::Size(0, 0), view.blur_sigma_px, view.blur_sigma_px,
                   cv::BORDER_REPLICATE);
  cv::Mat image = AddNoiseAndQuantize(radiance, 0.0, 2.0, 0.0, noise_seed);
  if (jpeg_quality <= 0) return image;
  std::vector<uint8_t> buffer;
  cv::imencode(".jpg", image, buffer, {cv::IMWRITE_JPEG_QUALITY, jpeg_quality});
  return cv::imdecode(buffer, cv::IMREAD_GRAYSCALE);
}

// ---------------------------------------------------------------------------------------------
// Measurement.

// Detected corners given the true ids: the detected grid (row-major, nc corners a row, in the
// detector's or findChessboardCornersSB's order) laid on the true one in whichever of its four
// symmetries (identity, mirrored columns, mirrored rows, half turn) gives the smallest median
// distance; false when even that is 1 px or more (a grid that is not the board). Gross errors of
// single corners are kept: they are what a window too large produces.
bool MatchToTruth(const std::vector<cv::Point2f>& detected,
                  const std::vector<Eigen::Vector2d>& truth, int nc, int nr,
                  std::vector<int>* ids) {
  if (detected.size() != truth.size()) return false;
  double best_median = std::numeric_limits<double>::infinity();
  for (int flip = 0; flip < 4; ++flip) {
    std::vector<int> candidate(detected.size());
    std::vector<double> distances;
    for (int r = 0; r < nr; ++r)
      for (int c = 0; c < nc; ++c) {
        const int tc = flip & 1 ? nc - 1 - c : c, tr = flip & 2 ? nr - 1 - r : r;
        const size_t i = static_cast<size_t>(r * nc + c);
        candidate[i] = tr * nc + tc;
        distances.push_back(
            (Eigen::Vector2d(detected[i].x, detected[i].y) - truth[candidate[i]]).norm());
      }
    std::nth_element(distances.begin(), distances.begin() + distances.size() / 2, distances.end());
    const double median = distances[distances.size() / 2];
    if (median < best_median) best_median = median, *ids = candidate;
  }
  return best_median < 1.0;
}

struct Errors {
  double sum_sq = 0, sum_norm = 0, sum_dx = 0, sum_dy = 0, max = 0;
  long count = 0, over_half_px = 0;
  void Add(const Eigen::Vector2d& e) {
    sum_sq += e.squaredNorm();
    sum_norm += e.norm();
    sum_dx += e.x();
    sum_dy += e.y();
    max = std::max(max, e.norm());
    if (e.norm() > 0.5) ++over_half_px;
    ++count;
  }
  double Rms() const { return std::sqrt(sum_sq / count); }
  double Mean() const { return sum_norm / count; }
};

// One setting's figures for one seed.
struct Result {
  Errors errors;
  Calibration calibration;
  int views = 0;
};

struct Detections {
  std::vector<std::vector<std::vector<cv::Point2f>>> pixels;  // [setting][view]
  std::vector<std::vector<std::vector<int>>> ids;             // [setting][view], matched ids
  std::vector<bool> usable;  // [view]: every setting found the board and matched it
};

Detections DetectAll(const std::vector<Setting>& settings, const std::vector<cv::Mat>& images,
                     const std::vector<std::vector<Eigen::Vector2d>>& truth,
                     const BoardConfig& board) {
  Detections d;
  d.pixels.assign(settings.size(), std::vector<std::vector<cv::Point2f>>(images.size()));
  d.ids.assign(settings.size(), std::vector<std::vector<int>>(images.size()));
  d.usable.assign(images.size(), true);
  const size_t num_corners = static_cast<size_t>(board.NumCorners());
  for (size_t s = 0; s < settings.size(); ++s)
    for (size_t v = 0; v < images.size(); ++v) {
      d.pixels[s][v] = DetectCorners(images[v], board, settings[s]);
      if (d.pixels[s][v].size() != num_corners ||
          !MatchToTruth(d.pixels[s][v], truth[v], board.cols - 1, board.rows - 1, &d.ids[s][v]))
        d.usable[v] = false;
    }
  return d;
}

Result Evaluate(const Detections& d, size_t s,
                const std::vector<std::vector<Eigen::Vector2d>>& truth, const BoardConfig& board) {
  Result result;
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  for (size_t v = 0; v < truth.size(); ++v) {
    if (!d.usable[v]) continue;
    for (size_t i = 0; i < d.pixels[s][v].size(); ++i) {
      const cv::Point2f& p = d.pixels[s][v][i];
      result.errors.Add(Eigen::Vector2d(p.x, p.y) - truth[v][d.ids[s][v][i]]);
    }
    object_points.push_back(ObjectPoints(board, d.ids[s][v]));
    image_points.push_back(d.pixels[s][v]);
    ++result.views;
  }
  result.calibration = Calibrate(object_points, image_points);
  return result;
}

struct Args {
  int seeds = 3;
  int jpeg_quality = 90;
  int supersample = 8;
  std::string print = "full";  // PrintLayout: full or opencv
  std::filesystem::path photos;
  std::filesystem::path dump;  // when set, the rendered views are written there as PNG
};

std::vector<Result> RunSeed(const std::vector<Setting>& settings, const Camera& camera,
                            const cv::Mat& fine_map, const Args& args, uint64_t seed) {
  const BoardConfig board = Chessboard();
  const PrintLayout print = args.print == "opencv" ? OpenCvPrint() : PrintLayout();
  const std::vector<View> views = MakeViews(camera, board, seed);
  std::vector<cv::Mat> images;
  std::vector<std::vector<Eigen::Vector2d>> truth(views.size());
  for (size_t v = 0; v < views.size(); ++v) {
    images.push_back(RenderView(fine_map, args.supersample, board, print, views[v],
                                Mix64(seed * 1000 + v), args.jpeg_quality));
    TrueCorners(camera, board, views[v].cam_from_board, -1e9, &truth[v]);
    if (!args.dump.empty())
      cv::imwrite(
          (args.dump / ("seed" + std::to_string(seed) + "_view" + std::to_string(v) + ".png"))
              .string(),
          images.back());
  }
  const Detections detections = DetectAll(settings, images, truth, board);
  std::vector<Result> results;
  for (size_t s = 0; s < settings.size(); ++s)
    results.push_back(Evaluate(detections, s, truth, board));
  return results;
}

double Percent(double value, double truth) { return 100.0 * (value - truth) / truth; }

void PrintResult(const char* name, const Result& r, const Camera& truth) {
  const Errors& e = r.errors;
  std::printf(
      "  %-24s %2d views  corner RMS %.4f mean %.4f max %.3f (%ld > 0.5) bias (%+.4f, %+.4f) px | "
      "fx %+.3f %% fy %+.3f %% cx %+.3f cy %+.3f px | calib RMS %.4f\n",
      name, r.views, e.Rms(), e.Mean(), e.max, e.over_half_px, e.sum_dx / e.count,
      e.sum_dy / e.count, Percent(r.calibration.fx, truth.fx()),
      Percent(r.calibration.fy, truth.fy()), r.calibration.cx - truth.cx(),
      r.calibration.cy - truth.cy(), r.calibration.opencv_rms_px);
}

// Per-seed averages of the figures (corner RMS averaged as mean squares).
void PrintAverages(const std::vector<Setting>& settings,
                   const std::vector<std::vector<Result>>& per_seed, const Camera& truth) {
  std::printf(
      "\nAverages over %zu seeds (fx, fy: %% error; cx, cy: px error; >0.5px: corners off by more, "
      "all seeds; fx range over seeds):\n",
      per_seed.size());
  std::printf("  %-24s %8s %8s %6s %8s %8s %7s %7s %16s\n", "setting", "RMS px", "mean px",
              ">0.5px", "fx %", "fy %", "cx px", "cy px", "fx % range");
  for (size_t s = 0; s < settings.size(); ++s) {
    double sq = 0, mean = 0, fx = 0, fy = 0, cx = 0, cy = 0;
    double fx_min = 1e9, fx_max = -1e9;
    long outliers = 0;
    for (const std::vector<Result>& seed : per_seed) {
      const Result& r = seed[s];
      sq += r.errors.sum_sq / r.errors.count;
      mean += r.errors.Mean();
      outliers += r.errors.over_half_px;
      const double f = Percent(r.calibration.fx, truth.fx());
      fx += f;
      fx_min = std::min(fx_min, f), fx_max = std::max(fx_max, f);
      fy += Percent(r.calibration.fy, truth.fy());
      cx += r.calibration.cx - truth.cx();
      cy += r.calibration.cy - truth.cy();
    }
    const double k = static_cast<double>(per_seed.size());
    std::printf("  %-24s %8.4f %8.4f %6ld %+8.3f %+8.3f %+7.3f %+7.3f %+7.3f..%+.3f\n",
                settings[s].name.c_str(), std::sqrt(sq / k), mean / k, outliers, fx / k, fy / k,
                cx / k, cy / k, fx_min, fx_max);
  }
}

// ---------------------------------------------------------------------------------------------
// The 13 real photos.

std::vector<std::filesystem::path> LeftPhotos(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> images;
  for (int i = 1; i <= 14; ++i) {
    if (i == 10) continue;  // left10.jpg is not in OpenCV's sample set
    char name[16];
    std::snprintf(name, sizeof(name), "left%02d.jpg", i);
    images.push_back(dir / name);
  }
  return images;
}

// Both the detector's order and findChessboardCornersSB's row-major grid are a planar grid of
// the board's corner positions (a mirrored labelling is the board seen turned over).
void RunPhotos(const std::vector<Setting>& settings, const std::filesystem::path& dir) {
  const BoardConfig board = Chessboard();
  const Camera reference = TrueCamera();
  std::vector<int> all_ids(static_cast<size_t>(board.NumCorners()));
  for (size_t i = 0; i < all_ids.size(); ++i) all_ids[i] = static_cast<int>(i);
  std::vector<cv::Mat> images;
  for (const auto& path : LeftPhotos(dir))
    images.push_back(cv::imread(path.string(), cv::IMREAD_GRAYSCALE));
  std::printf("\nThe 13 real left*.jpg photos (%s), against the reference (flags0):\n",
              dir.c_str());
  for (const Setting& setting : settings) {
    std::vector<std::vector<cv::Point3f>> object_points;
    std::vector<std::vector<cv::Point2f>> image_points;
    for (const cv::Mat& image : images) {
      std::vector<cv::Point2f> pixels = DetectCorners(image, board, setting);
      if (pixels.size() != all_ids.size()) continue;
      object_points.push_back(ObjectPoints(board, all_ids));
      image_points.push_back(pixels);
    }
    const Calibration c = Calibrate(object_points, image_points);
    std::printf(
        "  %-24s %2zu views  fx %.3f (%+.3f %%) fy %.3f (%+.3f %%) cx %.3f cy %.3f  "
        "OpenCV RMS %.4f px\n",
        setting.name.c_str(), image_points.size(), c.fx, Percent(c.fx, reference.fx()), c.fy,
        Percent(c.fy, reference.fy()), c.cx, c.cy, c.opencv_rms_px);
  }
}

void Run(const Args& args) {
  const std::vector<Setting> settings = Settings();
  const Camera camera = TrueCamera();
  const cv::Mat fine_map = UndistortionMap(FineCamera(camera, args.supersample));
  std::printf(
      "Rendered 10 x 7 chessboard, 25 mm squares, %d x %d, %dx%d supersampling, "
      "blur 0.7-1.2 px, noise 2 grey levels, JPEG %d\n",
      kWidth, kHeight, args.supersample, args.supersample, args.jpeg_quality);
  std::vector<std::vector<Result>> per_seed;
  for (int seed = 1; seed <= args.seeds; ++seed) {
    std::printf("seed %d:\n", seed);
    per_seed.push_back(RunSeed(settings, camera, fine_map, args, seed));
    for (size_t s = 0; s < settings.size(); ++s)
      PrintResult(settings[s].name.c_str(), per_seed.back()[s], camera);
    std::fflush(stdout);
  }
  PrintAverages(settings, per_seed, camera);
  if (!args.photos.empty()) RunPhotos(settings, args.photos);
}

}  // namespace
}  // namespace hamilton

int main(int argc, char** argv) {
  hamilton::Args args;
  CLI::App app("cornerSubPix windows against rendered truth and on OpenCV's left photos");
  app.add_option("--seeds", args.seeds, "seeds 1..N")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--jpeg", args.jpeg_quality, "JPEG quality of the renders (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100));
  app.add_option("--supersample", args.supersample, "samples per pixel and axis")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--print", args.print, "the printed board: full or opencv (outer squares cut)")
      ->capture_default_str()
      ->check(CLI::IsMember({"full", "opencv"}));
  app.add_option("--photos", args.photos, "folder of OpenCV's left*.jpg, to calibrate them too");
  app.add_option("--dump", args.dump, "write the rendered views there as PNG");
  CLI11_PARSE(app, argc, argv);
  hamilton::Run(args);
  return 0;
}
