#include "calib/detect/charuco_detector.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "calib/detect/refine_corner.h"
#include "core/error.h"

namespace hamilton {

namespace {

// OpenCV 4.6's CharucoBoard puts the markers of boards with an even number of rows one square over
// from the boards made before 4.6 (opencv_contrib issue #3291). For such a legacy board, the
// markers go where BoardConfig::CharucoMarkers puts them, and each chessboard corner's nearest
// markers and their nearest corners (what interpolateCornersCharuco reads) are found again as
// OpenCV finds them: the markers whose centres are closest to the corner (ties within 1 % of a
// square), and of each the corner closest to it.
void UseLegacyLayout(const BoardConfig& config, cv::aruco::CharucoBoard* board) {
  board->objPoints.clear();
  for (const std::array<Eigen::Vector3d, 4>& marker : config.CharucoMarkers()) {
    std::vector<cv::Point3f> corners;
    for (const Eigen::Vector3d& p : marker)
      corners.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f);
    board->objPoints.push_back(corners);
  }
  const double tie = std::pow(0.01 * config.square_m, 2);
  board->nearestMarkerIdx.assign(board->chessboardCorners.size(), {});
  board->nearestMarkerCorners.assign(board->chessboardCorners.size(), {});
  for (size_t i = 0; i < board->chessboardCorners.size(); ++i) {
    const cv::Point3f& corner = board->chessboardCorners[i];
    auto squared = [&](const cv::Point3f& p) {
      return std::pow(p.x - corner.x, 2.0) + std::pow(p.y - corner.y, 2.0);
    };
    double best = std::numeric_limits<double>::infinity();
    for (size_t m = 0; m < board->objPoints.size(); ++m) {
      cv::Point3f centre(0, 0, 0);
      for (const cv::Point3f& p : board->objPoints[m]) centre += 0.25f * p;
      const double d = squared(centre);
      if (d < best - tie) {
        best = d;
        board->nearestMarkerIdx[i].clear();
      }
      if (std::abs(d - best) <= tie) board->nearestMarkerIdx[i].push_back(static_cast<int>(m));
    }
    for (const int m : board->nearestMarkerIdx[i]) {
      int nearest = 0;
      for (int k = 1; k < 4; ++k)
        if (squared(board->objPoints[m][k]) < squared(board->objPoints[m][nearest])) nearest = k;
      board->nearestMarkerCorners[i].push_back(nearest);
    }
  }
}

Eigen::Vector2d ToEigen(const cv::Point2f& p) { return Eigen::Vector2d(p.x, p.y); }

cv::Point2d Apply(const cv::Matx33d& h, const cv::Point2d& p) {
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1.0);
  return cv::Point2d(q[0] / q[2], q[1] / q[2]);
}

}  // namespace

std::string CharucoDetectorOptions::Check() const {
  if (min_markers != 1 && min_markers != 2)
    return "CharucoDetectorOptions: min_markers must be 1 or 2";
  if (!(window_ratio > 0.0)) return "CharucoDetectorOptions: window_ratio must be positive";
  if (min_window_px < 1 || max_window_px < min_window_px)
    return "CharucoDetectorOptions: need 1 <= min_window_px <= max_window_px";
  if (!(smoothing_sigma_px >= 0.0 && smoothing_sigma_px <= 5.0))
    return "CharucoDetectorOptions: smoothing_sigma_px must be in [0, 5]";
  if (!(saddle_reach_ratio > 0.0) || !(saddle_max_reach_px >= 1.0))
    return "CharucoDetectorOptions: saddle_reach_ratio must be positive, saddle_max_reach_px >= 1";
  if (saddle_below_window_px < 0)
    return "CharucoDetectorOptions: saddle_below_window_px must not be negative";
  if (!(auto_max_disagreement_px > 0.0))
    return "CharucoDetectorOptions: auto_max_disagreement_px must be positive";
  if (max_iterations < 1) return "CharucoDetectorOptions: max_iterations must be positive";
  if (!(epsilon_px > 0.0)) return "CharucoDetectorOptions: epsilon_px must be positive";
  if (!(max_shift_ratio > 0.0) || !(min_shift_px >= 0.0))
    return "CharucoDetectorOptions: max_shift_ratio must be positive, min_shift_px not negative";
  return "";
}

struct CharucoDetector::Impl {
  BoardConfig config;
  CharucoDetectorOptions options;
  cv::Ptr<cv::aruco::Dictionary> dictionary;
  cv::Ptr<cv::aruco::CharucoBoard> board;
  cv::Ptr<cv::aruco::DetectorParameters> parameters;
  std::map<int, int> marker_index;  // marker id -> index into board->ids / objPoints

  // The homography board plane (metres) -> image of the detected markers adjacent to corner `id`,
  // with the margin in pixels; false when no adjacent marker was detected.
  bool LocalHomography(int id, const std::map<int, int>& detected,
                       const std::vector<std::vector<cv::Point2f>>& marker_corners,
                       cv::Matx33d* homography, double* margin_px) const;
  // Refines one interpolated corner in `grey` (cornerSubPix) or `smoothed` (its smoothed float
  // copy, for the saddle fit; empty when never used); false when it must be dropped.
  bool RefineOne(const cv::Mat& grey, const cv::Mat& smoothed, int id,
                 const cv::Point2f& interpolated, const std::map<int, int>& detected,
                 const std::vector<std::vector<cv::Point2f>>& marker_corners,
                 Eigen::Vector2d* refined) const;
};

bool CharucoDetector::Impl::LocalHomography(
    int id, const std::map<int, int>& detected,
    const std::vector<std::vector<cv::Point2f>>& marker_corners, cv::Matx33d* homography,
    double* margin_px) const {
  std::vector<cv::Point2f> on_board, in_image;
  for (const int marker : board->nearestMarkerIdx[id]) {
    const auto it = detected.find(board->ids[marker]);
    if (it == detected.end()) continue;
    for (int k = 0; k < 4; ++k) {
      const cv::Point3f& p = board->objPoints[marker][k];
      on_board.emplace_back(p.x, p.y);
      in_image.push_back(marker_corners[it->second][k]);
    }
  }
  if (on_board.size() < 4) return false;
  const cv::Mat h = on_board.size() == 4 ? cv::getPerspectiveTransform(on_board, in_image)
                                         : cv::findHomography(on_board, in_image, 0);
  if (h.empty()) return false;
  *homography = cv::Matx33d(h);
  // The margin along one square side, measured in the image around the corner.
  const cv::Point3f& c = board->chessboardCorners[id];
  const double gap = 0.5 * (config.square_m - config.marker_m);
  const cv::Point2d at = Apply(*homography, {c.x, c.y});
  const cv::Point2d dx = Apply(*homography, {c.x + gap, c.y}) - at;
  const cv::Point2d dy = Apply(*homography, {c.x, c.y + gap}) - at;
  *margin_px = std::min(std::hypot(dx.x, dx.y), std::hypot(dy.x, dy.y));
  return std::isfinite(*margin_px) && *margin_px > 0.0;
}

bool CharucoDetector::Impl::RefineOne(const cv::Mat& grey, const cv::Mat& smoothed, int id,
                                      const cv::Point2f& interpolated,
                                      const std::map<int, int>& detected,
                                      const std::vector<std::vector<cv::Point2f>>& marker_corners,
                                      Eigen::Vector2d* refined) const {
  cv::Matx33d homography;
  double margin_px = 0.0;
  if (!LocalHomography(id, detected, marker_corners, &homography, &margin_px)) return false;
  const cv::Point3f& c = board->chessboardCorners[id];
  const cv::Point2d predicted = Apply(homography, {c.x, c.y});
  const int half_window = std::clamp(static_cast<int>(std::floor(options.window_ratio * margin_px)),
                                     options.min_window_px, options.max_window_px);
  const bool saddle_fit = options.refinement == CornerRefinement::kSaddleFit ||
                          (options.refinement == CornerRefinement::kAuto &&
                           half_window < options.saddle_below_window_px);
  SaddleRefineOptions refine;
  refine.half_window_px = half_window;
  refine.max_iterations = options.max_iterations;
  refine.epsilon_px = options.epsilon_px;
  // The saddle fit's window along the board's directions through the corner.
  const double gap = 0.5 * (config.square_m - config.marker_m);
  Eigen::Matrix2d axes;
  double reach_px = 0.0;
  for (int a = 0; a < 2; ++a) {
    const cv::Point2d along =
        Apply(homography, {c.x + (a == 0 ? gap : 0.0), c.y + (a == 1 ? gap : 0.0)}) - predicted;
    const Eigen::Vector2d direction(along.x, along.y);  // image offset of one margin
    const double reach =
        std::min(options.saddle_reach_ratio * direction.norm(), options.saddle_max_reach_px);
    axes.col(a) = direction.normalized() * reach;
    reach_px = std::max(reach_px, reach);
  }
  SaddleFitOptions fit;
  fit.half_samples = std::max(2, static_cast<int>(std::ceil(reach_px)));
  axes /= fit.half_samples;
  fit.epsilon_px = options.epsilon_px;
  const double max_shift = std::max(options.max_shift_ratio * margin_px, options.min_shift_px);
  const Eigen::Vector2d prediction(predicted.x, predicted.y);
  for (const Eigen::Vector2d& start : {ToEigen(interpolated), prediction}) {
    Eigen::Vector2d corner;
    const bool ok = saddle_fit ? FitSaddle(smoothed, start, axes, fit, &corner)
                               : RefineSaddle(grey, start, refine, &corner);
    if (!ok) continue;
    if (!saddle_fit && options.refinement == CornerRefinement::kAuto) {
      Eigen::Vector2d check;
      if (FitSaddle(smoothed, start, axes, fit, &check) &&
          (check - corner).norm() > options.auto_max_disagreement_px)
        corner = check;
    }
    if ((corner - prediction).norm() <= max_shift) {
      *refined = corner;
      return true;
    }
  }
  return false;
}

CharucoDetector::CharucoDetector(const BoardConfig& board, const CharucoDetectorOptions& options)
    : impl_(std::make_unique<Impl>()) {
  CheckArgument(board.type == BoardType::kCharuco,
                "CharucoDetector: the board is not a charuco board");
  const std::string problem = board.Check();
  CheckArgument(problem.empty(), "CharucoDetector: " + problem);
  const std::string options_problem = options.Check();
  CheckArgument(options_problem.empty(), options_problem);
  const int dictionary_id = ArucoDictionaryIndex(board.dictionary);
  CheckArgument(dictionary_id >= 0, "CharucoDetector: unknown dictionary \"" + board.dictionary +
                                        "\" (expected DICT_6X6_250 or another cv::aruco name)");
  impl_->config = board;
  impl_->options = options;
  impl_->dictionary = cv::aruco::getPredefinedDictionary(dictionary_id);
  const int markers_needed = board.cols * board.rows / 2;
  CheckArgument(impl_->dictionary->bytesList.rows >= markers_needed,
                "CharucoDetector: dictionary " + board.dictionary + " has fewer than the " +
                    std::to_string(markers_needed) + " markers the board needs");
  impl_->board =
      cv::aruco::CharucoBoard::create(board.cols, board.rows, static_cast<float>(board.square_m),
                                      static_cast<float>(board.marker_m), impl_->dictionary);
  if (board.legacy_pattern && board.rows % 2 == 0) UseLegacyLayout(board, impl_->board.get());
  impl_->parameters = cv::aruco::DetectorParameters::create();
  for (size_t i = 0; i < impl_->board->ids.size(); ++i)
    impl_->marker_index[impl_->board->ids[i]] = static_cast<int>(i);
}

CharucoDetector::~CharucoDetector() = default;

BoardDetection CharucoDetector::Detect(const cv::Mat& grey) const {
  CheckArgument(grey.type() == CV_8UC1, "CharucoDetector::Detect: needs an 8-bit grey image");
  BoardDetection detection;
  std::vector<std::vector<cv::Point2f>> marker_corners, rejected;
  std::vector<int> marker_ids;
  cv::aruco::detectMarkers(grey, impl_->dictionary, marker_corners, marker_ids, impl_->parameters,
                           rejected);
  if (impl_->options.refine_markers && !marker_ids.empty())
    cv::aruco::refineDetectedMarkers(grey, impl_->board, marker_corners, marker_ids, rejected,
                                     cv::noArray(), cv::noArray(), 10.f, 3.f, true, cv::noArray(),
                                     impl_->parameters);
  std::map<int, int> detected;  // board marker id -> index into marker_corners
  for (size_t i = 0; i < marker_ids.size(); ++i) {
    std::array<Eigen::Vector2d, 4> corners;
    for (int k = 0; k < 4; ++k) corners[k] = ToEigen(marker_corners[i][k]);
    detection.tag_ids.push_back(marker_ids[i]);
    detection.tag_corners.push_back(corners);
    if (impl_->marker_index.count(marker_ids[i])) detected[marker_ids[i]] = static_cast<int>(i);
  }
  if (detected.empty()) return detection;
  cv::Mat smoothed;  // for the saddle fit
  const double sigma = impl_->options.smoothing_sigma_px;
  if (impl_->options.refinement != CornerRefinement::kCornerSubPix) {
    grey.convertTo(smoothed, CV_32F);
    if (sigma > 0.0)
      cv::GaussianBlur(smoothed, smoothed, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  }
  std::vector<cv::Point2f> interpolated;
  std::vector<int> ids;
  cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, grey, impl_->board, interpolated,
                                       ids, cv::noArray(), cv::noArray(),
                                       impl_->options.min_markers);
  for (size_t i = 0; i < ids.size(); ++i) {
    Eigen::Vector2d refined;
    if (!impl_->RefineOne(grey, smoothed, ids[i], interpolated[i], detected, marker_corners,
                          &refined))
      continue;
    detection.corner_ids.push_back(ids[i]);
    detection.pixels.push_back(refined);
  }
  SortCornersById(&detection);
  return detection;
}

}  // namespace hamilton
