#include "synthetic/render/board_render.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <Eigen/LU>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/parallel.h"
#include "synthetic/random.h"
#include "synthetic/render/render_util.h"

namespace hamilton {

namespace {

cv::aruco::PREDEFINED_DICTIONARY_NAME DictionaryId(const std::string& name) {
  const int index = ArucoDictionaryIndex(name);
  if (index < 0)
    throw std::invalid_argument("BoardTexture: unknown ArUco dictionary '" + name + "'");
  return static_cast<cv::aruco::PREDEFINED_DICTIONARY_NAME>(index);
}

// Bilinear sample of `level` at texel coordinates (x, y) (texel centres at integers); false when
// (x, y) lies outside the texture.
inline bool Sample(const cv::Mat& level, double x, double y, float* value) {
  if (!(x >= -0.5 && y >= -0.5 && x < level.cols - 0.5 && y < level.rows - 0.5)) return false;
  const double cx = std::clamp(x, 0.0, level.cols - 1.0);
  const double cy = std::clamp(y, 0.0, level.rows - 1.0);
  const int x0 = std::min(static_cast<int>(cx), level.cols - 2);
  const int y0 = std::min(static_cast<int>(cy), level.rows - 2);
  const float fx = static_cast<float>(cx - x0), fy = static_cast<float>(cy - y0);
  const float* r0 = level.ptr<float>(y0) + x0;
  const float* r1 = level.ptr<float>(y0 + 1) + x0;
  *value = (1 - fy) * ((1 - fx) * r0[0] + fx * r0[1]) + fy * ((1 - fx) * r1[0] + fx * r1[1]);
  return true;
}

// Board-plane point (metres, board frame) hit by the ray through normalised coordinates n, or
// false when the plane is behind the camera along that ray.
struct RayToBoard {
  Eigen::Matrix3d r;  // board_from_cam rotation
  Eigen::Vector3d t;  // board_from_cam translation (the camera centre in the board frame)
  bool Hit(float nx, float ny, Eigen::Vector2d* b) const {
    const Eigen::Vector3d d = r * Eigen::Vector3d(nx, ny, 1.0);
    if (!(t.z() * d.z() < 0.0)) return false;  // the plane is ahead only if z decreases to 0
    const double s = -t.z() / d.z();
    *b = Eigen::Vector2d(t.x() + s * d.x(), t.y() + s * d.y());
    return true;
  }
};

// A legacy-pattern ChArUco board (BoardConfig::legacy_pattern, even rows), which OpenCV 4.6's
// CharucoBoard::draw cannot draw: the squares BoardConfig::IsBlackSquare says, and marker i (one
// bit of black border, as draw's) in the i-th white square, at `s` texels a square.
cv::Mat DrawLegacyCharuco(const BoardConfig& board, const cv::aruco::Dictionary& dictionary, int s,
                          int border) {
  cv::Mat drawn(board.rows * s + 2 * border, board.cols * s + 2 * border, CV_8UC1, cv::Scalar(255));
  for (int y = 0; y < board.rows; ++y)
    for (int x = 0; x < board.cols; ++x)
      if (board.IsBlackSquare(x, y)) drawn(cv::Rect(border + x * s, border + y * s, s, s)) = 0;
  const double texels_per_metre = s / board.square_m;
  const int side = static_cast<int>(std::lround(board.marker_m * texels_per_metre));
  const std::vector<std::array<Eigen::Vector3d, 4>> markers = board.CharucoMarkers();
  for (size_t i = 0; i < markers.size(); ++i) {
    cv::Mat marker;
    dictionary.drawMarker(static_cast<int>(i), side, marker, 1);
    const int x0 = border + static_cast<int>(std::lround(markers[i][0].x() * texels_per_metre));
    const int y0 = border + static_cast<int>(std::lround(markers[i][0].y() * texels_per_metre));
    marker.copyTo(drawn(cv::Rect(x0, y0, side, side)));
  }
  return drawn;
}

}  // namespace

std::string BoardRenderOptions::Check() const {
  if (texels_per_square < 8 || texels_per_square > 1024)
    return "texels_per_square must be in [8, 1024]";
  if (!(border_squares >= 0.0 && border_squares <= 5.0)) return "border_squares must be in [0, 5]";
  if (supersample < 1 || supersample > 16) return "supersample must be in [1, 16]";
  if (!(gain_min > 0.0 && gain_min <= gain_max && gain_max <= 1.1))
    return "need 0 < gain_min <= gain_max <= 1.1";
  if (!(offset_min >= 0.0 && offset_min <= offset_max && offset_max <= 100.0))
    return "need 0 <= offset_min <= offset_max <= 100";
  if (!(blur_sigma_px >= 0.0 && blur_sigma_px <= 10.0)) return "blur_sigma_px must be in [0, 10]";
  if (!(read_noise >= 0.0 && shot_noise_gain >= 0.0)) return "noise must not be negative";
  if (png_compression < 0 || png_compression > 9) return "png_compression must be in [0, 9]";
  if (num_threads < 0) return "num_threads must not be negative";
  return "";
}

BoardTexture::BoardTexture(const BoardConfig& board, const BoardRenderOptions& options)
    : board_(board) {
  CheckArgument(board.type == BoardType::kCharuco,
                "BoardTexture: only ChArUco boards are rendered");
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "BoardRenderOptions: " + problem);
  const int s = options.texels_per_square;
  const int border = static_cast<int>(std::lround(options.border_squares * s));
  const auto dictionary = cv::aruco::getPredefinedDictionary(DictionaryId(board.dictionary));
  const auto charuco =
      cv::aruco::CharucoBoard::create(board.cols, board.rows, static_cast<float>(board.square_m),
                                      static_cast<float>(board.marker_m), dictionary);
  cv::Mat drawn;
  if (board.legacy_pattern && board.rows % 2 == 0) {
    drawn = DrawLegacyCharuco(board, *dictionary, s, border);
  } else {
    charuco->draw(cv::Size(board.cols * s + 2 * border, board.rows * s + 2 * border), drawn, border,
                  1);
  }
  cv::Mat level;
  drawn.convertTo(level, CV_32F, 1.0 / 255.0);
  levels_.push_back(level);
  // Exact halvings only, so that level L's texel centres stay where level 0's predict.
  while (level.cols % 2 == 0 && level.rows % 2 == 0 && level.cols >= 16 && level.rows >= 16) {
    cv::Mat half;
    cv::resize(level, half, cv::Size(level.cols / 2, level.rows / 2), 0, 0, cv::INTER_AREA);
    levels_.push_back(half);
    level = half;
  }
  texels_per_metre_ = s / board.square_m;
  border_m_ = border / texels_per_metre_;
}

cv::Mat UndistortionMap(const Camera& camera) {
  // Exact inversion (Camera::UndistortToNormalized) on a grid every kStep pixels, bilinear
  // interpolation in between as the start of two Newton steps on the forward model per pixel.
  constexpr int kStep = 8;
  const int gw = (camera.width + kStep - 1) / kStep + 1,
            gh = (camera.height + kStep - 1) / kStep + 1;
  std::vector<Eigen::Vector2d> grid(static_cast<size_t>(gw) * gh);
  for (int j = 0; j < gh; ++j)
    for (int i = 0; i < gw; ++i)
      grid[static_cast<size_t>(j) * gw + i] =
          camera.UndistortToNormalized(Eigen::Vector2d(i * kStep, j * kStep));
  const double* k = camera.intrinsics.data();
  auto pixel_of = [&](const Eigen::Vector2d& n) {
    double xd, yd;
    DistortNormalized(k, n.x(), n.y(), &xd, &yd);
    return Eigen::Vector2d(k[kFx] * xd + k[kCx], k[kFy] * yd + k[kCy]);
  };
  cv::Mat map(camera.height, camera.width, CV_32FC2);
  for (int v = 0; v < camera.height; ++v) {
    cv::Vec2f* row = map.ptr<cv::Vec2f>(v);
    const int j = v / kStep;
    const double fy = static_cast<double>(v - j * kStep) / kStep;
    for (int u = 0; u < camera.width; ++u) {
      const int i = u / kStep;
      const double fx = static_cast<double>(u - i * kStep) / kStep;
      const size_t g = static_cast<size_t>(j) * gw + i;
      Eigen::Vector2d n = (1 - fy) * ((1 - fx) * grid[g] + fx * grid[g + 1]) +
                          fy * ((1 - fx) * grid[g + gw] + fx * grid[g + gw + 1]);
      const Eigen::Vector2d target(u, v);
      for (int iteration = 0; iteration < 2; ++iteration) {
        constexpr double kEps = 1e-7;
        const Eigen::Vector2d p = pixel_of(n);
        Eigen::Matrix2d jacobian;
        jacobian.col(0) = (pixel_of(n + Eigen::Vector2d(kEps, 0)) - p) / kEps;
        jacobian.col(1) = (pixel_of(n + Eigen::Vector2d(0, kEps)) - p) / kEps;
        n -= jacobian.inverse() * (p - target);
      }
      row[u] = cv::Vec2f(static_cast<float>(n.x()), static_cast<float>(n.y()));
    }
  }
  return map;
}

cv::Mat RenderBoardView(const Camera& camera, const cv::Mat& undistortion,
                        const BoardTexture& texture, const Rigid3d& world_from_board, double gain,
                        double offset, const BoardRenderOptions& options, uint64_t noise_seed) {
  CheckArgument(undistortion.rows == camera.height && undistortion.cols == camera.width &&
                    undistortion.type() == CV_32FC2,
                "RenderBoardView: undistortion map does not fit the camera");
  const Rigid3d board_from_cam = (camera.cam_from_world * world_from_board).Inverse();
  const RayToBoard ray{board_from_cam.RotationMatrix(), board_from_cam.translation};
  const bool front = ray.t.z() < 0.0;  // the printed face looks towards -z
  const std::vector<cv::Mat>& levels = texture.levels();
  const double tpm = texture.texels_per_metre();
  const double border = texture.border_m();
  const int n = options.supersample;
  const float white = static_cast<float>(gain * 230.0);
  const float black = static_cast<float>(offset);
  const float back = static_cast<float>(options.back_level * gain);

  cv::Mat radiance(camera.height, camera.width, CV_32F, cv::Scalar(options.background_level));
  for (int v = 0; v < camera.height; ++v) {
    const cv::Vec2f* row = undistortion.ptr<cv::Vec2f>(v);
    const cv::Vec2f* next = undistortion.ptr<cv::Vec2f>(v + 1 < camera.height ? v + 1 : v - 1);
    const double dv = v + 1 < camera.height ? 1.0 : -1.0;
    float* out = radiance.ptr<float>(v);
    for (int u = 0; u < camera.width; ++u) {
      Eigen::Vector2d b, bu, bv;
      if (!ray.Hit(row[u][0], row[u][1], &b)) continue;
      // Texel coordinates of level 0 (centres at integers) and their Jacobian over the pixel.
      const Eigen::Vector2d t = (b.array() + border) * tpm - 0.5;
      const int un = u + 1 < camera.width ? u + 1 : u - 1;
      const double du = u + 1 < camera.width ? 1.0 : -1.0;
      if (!ray.Hit(row[un][0], row[un][1], &bu) || !ray.Hit(next[u][0], next[u][1], &bv)) continue;
      Eigen::Matrix2d jacobian;
      jacobian.col(0) = (bu - b) * tpm / du;
      jacobian.col(1) = (bv - b) * tpm / dv;
      const double reach = jacobian.cwiseAbs().rowwise().sum().maxCoeff();
      const cv::Mat& level0 = levels[0];
      if (t.x() < -reach - 1 || t.y() < -reach - 1 || t.x() > level0.cols + reach ||
          t.y() > level0.rows + reach)
        continue;
      const double spacing = jacobian.colwise().norm().maxCoeff() / n;
      int l = spacing > 1.0 ? static_cast<int>(std::ceil(std::log2(spacing))) : 0;
      l = std::min<int>(l, static_cast<int>(levels.size()) - 1);
      const double scale = 1.0 / (1 << l);
      const cv::Mat& level = levels[l];
      float sum = 0.0f;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const Eigen::Vector2d o((j + 0.5) / n - 0.5, (i + 0.5) / n - 0.5);
          const Eigen::Vector2d p = t + jacobian * o;
          float value;
          if (Sample(level, (p.x() + 0.5) * scale - 0.5, (p.y() + 0.5) * scale - 0.5, &value))
            sum += front ? black + (white - black) * value : back;
          else
            sum += static_cast<float>(options.background_level);
        }
      }
      out[u] = sum / static_cast<float>(n * n);
    }
  }
  if (options.blur_sigma_px > 0.0)
    cv::GaussianBlur(radiance, radiance, cv::Size(0, 0), options.blur_sigma_px,
                     options.blur_sigma_px, cv::BORDER_REPLICATE);
  return AddNoiseAndQuantize(radiance, 0.0, options.read_noise, options.shot_noise_gain,
                             noise_seed);
}

ImageWriteSummary WriteCalibrationImages(const SyntheticSession& session,
                                         const std::filesystem::path& dir,
                                         const BoardRenderOptions& options,
                                         const RenderProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const BoardTexture texture(session.options.board, options);
  const int num_cameras = static_cast<int>(session.rig.cameras.size());
  const int num_frames = static_cast<int>(session.calibration.world_from_board.size());
  std::vector<cv::Mat> maps(num_cameras);
  ParallelFor(num_cameras, options.num_threads,
              [&](long c, int) { maps[c] = UndistortionMap(session.rig.cameras[c]); });
  std::vector<int> floor_cameras;
  for (int c = 0; c < num_cameras; ++c) {
    std::filesystem::create_directories(dir / "calibration" / session.rig.cameras[c].name);
    if (c < static_cast<int>(session.floor.corners.size()) &&
        !session.floor.corners[c].frames.empty() && !session.floor.corners[c].frames[0].empty())
      floor_cameras.push_back(c);
  }
  if (!floor_cameras.empty()) std::filesystem::create_directories(dir / "calibration" / "floor");
  const uint64_t seed = Mix64(options.seed ^ Mix64(session.options.seed ^ 0xb0a4d));
  const long take_jobs = static_cast<long>(num_cameras) * num_frames;
  const long jobs = take_jobs + static_cast<long>(floor_cameras.size());
  ImageWriteSummary summary;
  ParallelWrite(
      jobs, options.num_threads, progress,
      [&](long job) {
        if (job >= take_jobs) {
          const int c = floor_cameras[job - take_jobs];
          const Camera& camera = session.rig.cameras[c];
          const cv::Mat image = RenderBoardView(
              camera, maps[c], texture, session.floor.world_from_board[0],
              0.5 * (options.gain_min + options.gain_max),
              0.5 * (options.offset_min + options.offset_max), options, Mix64(seed + 7919 * c + 1));
          return WritePng(dir / "calibration" / "floor" / (camera.name + ".png"), image,
                          options.png_compression);
        }
        const int c = static_cast<int>(job / num_frames);
        const int f = static_cast<int>(job % num_frames);
        // The light of frame f is the same for every camera.
        Rng light = Rng::Stream(seed + static_cast<uint64_t>(f), "board_light");
        const double gain = light.Uniform(options.gain_min, options.gain_max);
        const double offset = light.Uniform(options.offset_min, options.offset_max);
        const Camera& camera = session.rig.cameras[c];
        const cv::Mat image =
            RenderBoardView(camera, maps[c], texture, session.calibration.world_from_board[f], gain,
                            offset, options, Mix64(seed ^ Mix64(1000003ull * (c + 1) + f)));
        return WritePng(dir / "calibration" / camera.name / FrameFileName(f), image,
                        options.png_compression);
      },
      &summary);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace hamilton
