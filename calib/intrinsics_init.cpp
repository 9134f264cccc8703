#include "calib/intrinsics_init.h"

#include <algorithm>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "core/error.h"

namespace hamilton {

int OpenCvDistortionFlags(int num_distortion) {
  switch (num_distortion) {
    case 0:
      return cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_FIX_K1 | cv::CALIB_FIX_K2 | cv::CALIB_FIX_K3;
    case 4:
      return cv::CALIB_FIX_K3;
    case 8:
      return cv::CALIB_RATIONAL_MODEL;
    default:
      return 0;
  }
}

namespace {

std::vector<cv::Point3f> ObjectPoints(const BoardView& view) {
  std::vector<cv::Point3f> points;
  points.reserve(view.size());
  for (const Eigen::Vector3d& p : view.points_in_board) points.emplace_back(p.x(), p.y(), p.z());
  return points;
}

std::vector<cv::Point2f> ImagePoints(const BoardView& view) {
  std::vector<cv::Point2f> points;
  points.reserve(view.size());
  for (const Eigen::Vector2d& p : view.pixels) points.emplace_back(p.x(), p.y());
  return points;
}

// Evenly spaced views, at most `count`, over the frame order (the board moves through the volume
// over the take, so frame order spreads the views over space).
std::vector<const BoardView*> SpreadSubset(const std::vector<BoardView>& views, int count) {
  std::vector<const BoardView*> subset;
  const int n = static_cast<int>(views.size());
  const int m = std::min(n, count);
  for (int i = 0; i < m; ++i) subset.push_back(&views[static_cast<size_t>(i) * n / m]);
  return subset;
}

// The first guess holds k3 (and the rational terms) at zero when fix_higher_order_in_init is set:
// it is the 4-coefficient model then.
int CalibrationFlags(const IntrinsicsInitOptions& options) {
  const bool fix_higher = options.fix_higher_order_in_init && options.num_distortion >= 5;
  return OpenCvDistortionFlags(fix_higher ? 4 : options.num_distortion);
}

Rigid3d RigidFromRvecTvec(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat rotation_cv;
  cv::Rodrigues(rvec, rotation_cv);
  Eigen::Matrix3d rotation;
  cv::cv2eigen(rotation_cv, rotation);
  Eigen::Vector3d translation(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  return Rigid3d(Eigen::Quaterniond(rotation).normalized(), translation);
}

}  // namespace

std::string IntrinsicsInitOptions::Check() const {
  if (num_distortion != 0 && num_distortion != 4 && num_distortion != 5 && num_distortion != 8)
    return "IntrinsicsInitOptions: num_distortion must be 0, 4, 5 or 8";
  if (max_views < 3) return "IntrinsicsInitOptions: max_views must be at least 3";
  if (min_views < 1 || min_views > max_views)
    return "IntrinsicsInitOptions: min_views must be in [1, max_views]";
  return "";
}

bool EstimateBoardPose(const Camera& camera, const BoardView& view, Rigid3d* cam_from_board) {
  cv::Mat K;
  cv::eigen2cv(camera.K(), K);
  cv::Mat distortion(1, 8, CV_64F);
  for (int i = 0; i < 8; ++i) distortion.at<double>(i) = camera.intrinsics[kK1 + i];
  const std::vector<cv::Point3f> object = ObjectPoints(view);
  const std::vector<cv::Point2f> image = ImagePoints(view);
  cv::Mat rvec, tvec;
  if (!cv::solvePnP(object, image, K, distortion, rvec, tvec, false, cv::SOLVEPNP_IPPE))
    return false;
  cv::solvePnPRefineLM(object, image, K, distortion, rvec, tvec);
  if (!cv::checkRange(rvec) || !cv::checkRange(tvec)) return false;
  *cam_from_board = RigidFromRvecTvec(rvec, tvec);
  return cam_from_board->translation.z() > 0.0;
}

IntrinsicsInit InitializeIntrinsics(const std::string& name, int width, int height,
                                    const std::vector<BoardView>& views,
                                    const IntrinsicsInitOptions& options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  CheckArgument(width > 0 && height > 0,
                "InitializeIntrinsics: camera " + name + ": the image size must be positive");
  CheckArgument(static_cast<int>(views.size()) >= options.min_views,
                "InitializeIntrinsics: camera " + name + " has too few usable views");

  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  for (const BoardView* view : SpreadSubset(views, options.max_views)) {
    object_points.push_back(ObjectPoints(*view));
    image_points.push_back(ImagePoints(*view));
  }
  cv::Mat K, distortion;
  std::vector<cv::Mat> rvecs, tvecs;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30, 1e-10);
  IntrinsicsInit result;
  result.num_views_calibrated = static_cast<int>(object_points.size());
  // OpenCV's RMS is per corner (sqrt of the mean squared distance); per component it is 1/sqrt(2).
  result.calibrate_rms_px =
      M_SQRT1_2 * cv::calibrateCamera(object_points, image_points, cv::Size(width, height), K,
                                      distortion, rvecs, tvecs, CalibrationFlags(options),
                                      criteria);

  Eigen::Matrix3d K_eigen;
  cv::cv2eigen(K, K_eigen);
  std::vector<double> coefficients(8, 0.0);
  for (int i = 0; i < std::min<int>(8, static_cast<int>(distortion.total())); ++i)
    coefficients[i] = distortion.at<double>(i);
  result.camera = MakeCamera(name, width, height, K_eigen, coefficients, Rigid3d());
  result.camera.num_distortion = options.num_distortion;
  for (int i = options.num_distortion; i < 8; ++i) result.camera.intrinsics[kK1 + i] = 0.0;

  for (const BoardView& view : views) {
    Rigid3d cam_from_board;
    if (EstimateBoardPose(result.camera, view, &cam_from_board))
      result.cam_from_board[view.frame] = cam_from_board;
  }
  return result;
}

}  // namespace hamilton
