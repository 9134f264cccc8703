#include "calib/camera_calibration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "calib/intrinsics_init.h"
#include "core/error.h"
#include "core/io/frame_source.h"

namespace hamilton {

namespace {

int CalibrationFlags(const CameraIntrinsicsOptions& options) {
  int flags = OpenCvDistortionFlags(options.num_distortion);
  if (options.fix_aspect_ratio) flags |= cv::CALIB_FIX_ASPECT_RATIO;
  if (options.fix_principal_point) flags |= cv::CALIB_FIX_PRINCIPAL_POINT;
  if (options.zero_tangential) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  return flags;
}

// Evenly spaced indices into `count` items, at most `limit`.
std::vector<int> SpreadSubset(int count, int limit) {
  std::vector<int> subset;
  const int m = std::min(count, limit);
  for (int i = 0; i < m; ++i) subset.push_back(static_cast<int>(static_cast<long>(i) * count / m));
  return subset;
}

std::string BoardDescription(const BoardConfig& board) {
  return std::string("board (") + BoardTypeName(board.type) + ", " + std::to_string(board.cols) +
         " x " + std::to_string(board.rows) +
         (board.type == BoardType::kAprilTagGrid ? " tags)" : " squares)");
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Calibrates from the usable views; view i's summary entry is summary->views[entries[i]].
Camera CalibrateViews(const std::vector<BoardView>& views, const std::vector<int>& entries,
                      int width, int height, const std::string& input,
                      const CameraIntrinsicsOptions& options, CameraIntrinsicsSummary* summary) {
  std::vector<int> usable;
  for (size_t i = 0; i < views.size(); ++i)
    if (IsUsableView(views[i], options.views)) usable.push_back(static_cast<int>(i));
  summary->num_usable = static_cast<int>(usable.size());
  CheckInput(summary->num_usable >= options.min_views, input, "",
             std::to_string(summary->num_usable) + " of " + std::to_string(summary->num_frames) +
                 " views show enough of the board (at least " +
                 std::to_string(options.views.min_corners) +
                 " corners, spread over the board); calibration needs " +
                 std::to_string(options.min_views));
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  std::vector<int> used;
  for (const int subset_index : SpreadSubset(summary->num_usable, options.max_views)) {
    const BoardView& view = views[usable[subset_index]];
    std::vector<cv::Point3f> object;
    std::vector<cv::Point2f> image;
    for (int k = 0; k < view.size(); ++k) {
      object.emplace_back(view.points_in_board[k].x(), view.points_in_board[k].y(),
                          view.points_in_board[k].z());
      image.emplace_back(view.pixels[k].x(), view.pixels[k].y());
    }
    object_points.push_back(std::move(object));
    image_points.push_back(std::move(image));
    used.push_back(usable[subset_index]);
  }
  cv::Mat camera_matrix = cv::Mat::eye(3, 3, CV_64F), distortion;
  std::vector<cv::Mat> rvecs, tvecs;
  double opencv_rms = 0.0;
  try {
    opencv_rms =
        cv::calibrateCamera(object_points, image_points, cv::Size(width, height), camera_matrix,
                            distortion, rvecs, tvecs, CalibrationFlags(options));
  } catch (const cv::Exception& e) {
    throw InputError(input, "", std::string("cv::calibrateCamera failed: ") + e.what());
  }
  Eigen::Matrix3d K;
  cv::cv2eigen(camera_matrix, K);
  std::vector<double> coefficients(distortion.begin<double>(), distortion.end<double>());
  coefficients.resize(options.num_distortion == 0 ? 0 : (options.num_distortion == 8 ? 8 : 5), 0.0);
  if (options.num_distortion == 4) coefficients.resize(4);
  CheckInput(K.allFinite() &&
                 std::all_of(coefficients.begin(), coefficients.end(),
                             [](double c) { return std::isfinite(c); }) &&
                 std::isfinite(opencv_rms) && K(0, 0) > 0.0 && K(1, 1) > 0.0,
             input, "", "the calibration diverged (parameters that are not finite numbers)");
  // Per-view and overall reprojection errors.
  double sum_sq = 0.0;
  int n = 0;
  for (size_t v = 0; v < used.size(); ++v) {
    std::vector<cv::Point2f> projected;
    cv::projectPoints(object_points[v], rvecs[v], tvecs[v], camera_matrix, distortion, projected);
    double view_sq = 0.0;
    for (size_t k = 0; k < projected.size(); ++k) {
      const cv::Point2f d = projected[k] - image_points[v][k];
      view_sq += d.x * d.x + d.y * d.y;
    }
    CalibrationViewSummary& entry = summary->views[entries[used[v]]];
    entry.used = true;
    entry.rms_px = std::sqrt(view_sq / (2.0 * projected.size()));
    sum_sq += view_sq;
    n += static_cast<int>(projected.size());
  }
  summary->num_used = static_cast<int>(used.size());
  summary->num_corners = n;
  summary->rms_px = std::sqrt(sum_sq / (2.0 * n));
  summary->opencv_rms_px = opencv_rms;
  Camera camera = MakeCamera(options.camera_name, width, height, K, coefficients, Rigid3d());
  camera.num_distortion = options.num_distortion;
  return camera;
}

// Detection over a sequence of frames, shared by images and videos.
struct DetectionTake {
  std::vector<BoardView> views;
  std::vector<int> entries;  // summary entry of each view
  int width = 0, height = 0;
  bool video = false;  // errors name the frame

  void Add(const BoardDetector& detector, const cv::Mat& image, const std::string& source,
           int frame, CameraIntrinsicsSummary* summary) {
    const std::string place = video ? "frame " + std::to_string(frame) : "";
    if (width == 0) {
      width = image.cols;
      height = image.rows;
    }
    CheckInput(image.cols == width && image.rows == height, source, place,
               "the image is " + std::to_string(image.cols) + " x " + std::to_string(image.rows) +
                   " pixels, the first was " + std::to_string(width) + " x " +
                   std::to_string(height));
    const BoardDetection detection = detector.Detect(image);
    CalibrationViewSummary entry;
    entry.source = source;
    entry.frame = frame;
    entry.num_corners = detection.size();
    entry.inverted = detection.inverted;
    summary->views.push_back(entry);
    ++summary->num_frames;
    if (detection.empty()) return;
    ++summary->num_detected;
    views.push_back(MakeDetectionView(detection, detector.board(), frame, source, place));
    entries.push_back(static_cast<int>(summary->views.size()) - 1);
  }
};

}  // namespace

std::string CameraIntrinsicsOptions::Check() const {
  if (const std::string problem = detector.Check(); !problem.empty()) return problem;
  if (const std::string problem = views.Check(); !problem.empty()) return problem;
  if (num_distortion != 0 && num_distortion != 4 && num_distortion != 5 && num_distortion != 8)
    return "CameraIntrinsicsOptions: num_distortion must be 0, 4, 5 or 8";
  if (min_views < 1) return "CameraIntrinsicsOptions: min_views must be positive";
  if (max_views < min_views) return "CameraIntrinsicsOptions: max_views must be >= min_views";
  if (video_stride < 1) return "CameraIntrinsicsOptions: video_stride must be positive";
  if (camera_name.empty()) return "CameraIntrinsicsOptions: camera_name must not be empty";
  return "";
}

BoardView MakeDetectionView(const BoardDetection& detection, const BoardConfig& board, int frame,
                            const std::string& source, const std::string& place) {
  const std::vector<Eigen::Vector3d> corners_in_board = board.CornersInBoard();
  BoardView view;
  view.frame = frame;
  std::set<int> seen;
  for (int i = 0; i < detection.size(); ++i) {
    const int id = detection.corner_ids[i];
    CheckInput(id >= 0 && id < static_cast<int>(corners_in_board.size()) && seen.insert(id).second,
               source, place,
               "corner id " + std::to_string(id) + " is outside the board or repeated");
    CheckInput(detection.pixels[i].allFinite(), source, place,
               "corner " + std::to_string(id) + " has a pixel that is not a finite number");
    view.corner_ids.push_back(id);
    view.points_in_board.push_back(corners_in_board[id]);
    view.pixels.push_back(detection.pixels[i]);
  }
  return view;
}

Camera CalibrateCameraFromViews(const std::vector<BoardView>& views, int width, int height,
                                const std::string& input, const CameraIntrinsicsOptions& options,
                                CameraIntrinsicsSummary* summary) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  CheckArgument(width > 0 && height > 0, "CalibrateCameraFromViews: the size must be positive");
  CheckArgument(summary != nullptr, "CalibrateCameraFromViews: summary must not be null");
  const auto start = std::chrono::steady_clock::now();
  *summary = CameraIntrinsicsSummary();
  std::vector<int> entries;
  for (const BoardView& view : views) {
    for (const Eigen::Vector2d& pixel : view.pixels)
      CheckInput(pixel.allFinite(), input, "frame " + std::to_string(view.frame),
                 "a corner pixel is not a finite number");
    CalibrationViewSummary entry;
    entry.source = input;
    entry.frame = view.frame;
    entry.num_corners = view.size();
    summary->views.push_back(entry);
    entries.push_back(static_cast<int>(summary->views.size()) - 1);
  }
  summary->num_frames = summary->num_detected = static_cast<int>(views.size());
  Camera camera = CalibrateViews(views, entries, width, height, input, options, summary);
  summary->time_s = SecondsSince(start);
  return camera;
}

Camera CalibrateCameraFromImages(const BoardConfig& board,
                                 const std::vector<std::filesystem::path>& images,
                                 const CameraIntrinsicsOptions& options,
                                 CameraIntrinsicsSummary* summary) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  CheckArgument(summary != nullptr, "CalibrateCameraFromImages: summary must not be null");
  CheckInput(!images.empty(), "", "", "no image given");
  const auto start = std::chrono::steady_clock::now();
  *summary = CameraIntrinsicsSummary();
  const BoardDetector detector(board, options.detector);
  DetectionTake take;
  for (size_t i = 0; i < images.size(); ++i) {
    const std::string source = images[i].string();
    CheckInput(std::filesystem::is_regular_file(images[i]), source, "", "no such file");
    take.Add(detector, ReadGreyImage(images[i]), source, 0, summary);
    if (options.progress)
      options.progress(static_cast<int>(i) + 1, static_cast<int>(images.size()));
  }
  const std::string input =
      images.size() == 1
          ? images[0].string()
          : images[0].string() + " (and " + std::to_string(images.size() - 1) + " other images)";
  CheckInput(summary->num_detected > 0, input, "",
             "the " + BoardDescription(board) + " was not found in any image");
  Camera camera =
      CalibrateViews(take.views, take.entries, take.width, take.height, input, options, summary);
  summary->time_s = SecondsSince(start);
  return camera;
}

Camera CalibrateCameraFromVideo(const BoardConfig& board, const std::filesystem::path& video,
                                const CameraIntrinsicsOptions& options,
                                CameraIntrinsicsSummary* summary) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  CheckArgument(summary != nullptr, "CalibrateCameraFromVideo: summary must not be null");
  const std::string source = video.string();
  CheckInput(std::filesystem::is_regular_file(video), source, "", "no such file");
  const auto start = std::chrono::steady_clock::now();
  *summary = CameraIntrinsicsSummary();
  const FrameSource take_source{FrameSource::Kind::kVideo, video, {}};
  const int total = ApproximateFrameCount(take_source);
  const BoardDetector detector(board, options.detector);
  DetectionTake take;
  take.video = true;
  ForEachFrame(
      take_source,
      [&](int frame, const cv::Mat& grey) {
        take.Add(detector, grey, source, frame, summary);
        if (options.progress) options.progress(frame + 1, total);
        return true;
      },
      options.video_stride);
  CheckInput(summary->num_detected > 0, source, "",
             "the " + BoardDescription(board) + " was not found in any of the " +
                 std::to_string(summary->num_frames) + " frames read");
  Camera camera =
      CalibrateViews(take.views, take.entries, take.width, take.height, source, options, summary);
  summary->time_s = SecondsSince(start);
  return camera;
}

}  // namespace hamilton
