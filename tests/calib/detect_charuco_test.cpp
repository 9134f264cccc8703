// ChArUco detection: against rendered boards with exact truth (OpenCV 4.6's +0.5 px bias must be
// gone), and against OpenCV's own expectations on real photos
// (../shared/data/images/charuco-opencv).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/imgcodecs.hpp>

#include "calib/camera_calibration.h"
#include "calib/detect/board_detector.h"
#include "calib/detect/charuco_detector.h"
#include "synthetic/render/board_render.h"
#include "synthetic/synthetic_session.h"
#include "tests/calib/detect_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

using testing::ApplyHomography;

constexpr int kSquarePx = 100;  // flat rendering
constexpr int kMarginPx = 50;

// 7 x 5 squares of 40 mm, 28 mm markers (OpenCV's CharucoBoard::create(7, 5, 0.04f, 0.028f) below).
BoardConfig TestBoard() { return testing::MakeCharucoBoard(7, 5, 0.04, 0.028); }

cv::Mat FlatBoard(const BoardConfig& board) {
  const auto dictionary =
      cv::aruco::getPredefinedDictionary(ArucoDictionaryIndex(board.dictionary));
  const auto charuco =
      cv::aruco::CharucoBoard::create(board.cols, board.rows, static_cast<float>(board.square_m),
                                      static_cast<float>(board.marker_m), dictionary);
  cv::Mat flat;
  charuco->draw(
      cv::Size(board.cols * kSquarePx + 2 * kMarginPx, board.rows * kSquarePx + 2 * kMarginPx),
      flat, kMarginPx, 1);
  return flat;
}

// A board point (metres) in the flat image: squares are kSquarePx pixels wide from the margin on,
// and pixel edges sit at half-integers in the pixel-centre convention.
Eigen::Vector2d FlatPixel(const BoardConfig& board, const Eigen::Vector3d& point_in_board) {
  return Eigen::Vector2d(point_in_board.x() / board.square_m * kSquarePx + kMarginPx - 0.5,
                         point_in_board.y() / board.square_m * kSquarePx + kMarginPx - 0.5);
}

struct ErrorStats {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double sum_sq = 0.0;
  int n = 0;
  double max = 0.0;
  void Add(const Eigen::Vector2d& e) {
    sum += e;
    sum_sq += e.squaredNorm();
    max = std::max(max, e.norm());
    ++n;
  }
  Eigen::Vector2d mean() const { return sum / n; }
  double rms() const { return std::sqrt(sum_sq / n); }  // of the error's length
};

TEST(CharucoDetector, RemovesOpenCvBiasOnRenderedBoards) {
  const BoardConfig board = TestBoard();
  const cv::Mat flat = FlatBoard(board);
  const std::vector<Eigen::Vector3d> corners = board.CornersInBoard();
  const CharucoDetector detector(board);
  const auto dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250);
  const auto charuco = cv::aruco::CharucoBoard::create(7, 5, 0.04f, 0.028f, dictionary);
  ErrorStats ours, opencv;
  int view = 0;
  for (const auto& quad : testing::TestQuads()) {
    const cv::Matx33d h = testing::HomographyTo(flat.size(), quad);
    const cv::Mat image = testing::RenderWarped(flat, h, cv::Size(800, 600), 4, 0.7, 2.0, view++);
    const BoardDetection detection = detector.Detect(image);
    EXPECT_EQ(detection.size(), board.NumCorners()) << "view " << view;
    for (int i = 0; i < detection.size(); ++i) {
      const int id = detection.corner_ids[i];
      ours.Add(detection.pixels[i] - ApplyHomography(h, FlatPixel(board, corners[id])));
    }
    // OpenCV 4.6 alone, for the record.
    std::vector<std::vector<cv::Point2f>> markers;
    std::vector<int> ids, corner_ids;
    std::vector<cv::Point2f> interpolated;
    cv::aruco::detectMarkers(image, dictionary, markers, ids);
    cv::aruco::interpolateCornersCharuco(markers, ids, image, charuco, interpolated, corner_ids);
    for (size_t i = 0; i < corner_ids.size(); ++i)
      opencv.Add(Eigen::Vector2d(interpolated[i].x, interpolated[i].y) -
                 ApplyHomography(h, FlatPixel(board, corners[corner_ids[i]])));
  }
  std::printf("OpenCV 4.6 interpolateCornersCharuco: n=%d mean (%+.4f, %+.4f) px, rms %.4f px\n",
              opencv.n, opencv.mean().x(), opencv.mean().y(), opencv.rms());
  std::printf("CharucoDetector: n=%d mean (%+.4f, %+.4f) px, rms %.4f px, max %.4f px\n", ours.n,
              ours.mean().x(), ours.mean().y(), ours.rms(), ours.max);
  ASSERT_GT(ours.n, 0);
  EXPECT_LT(std::abs(ours.mean().x()), 0.05);
  EXPECT_LT(std::abs(ours.mean().y()), 0.05);
  EXPECT_LT(ours.rms(), 0.1);
  EXPECT_LT(ours.max, 0.3);
}

// Detection through calibration: a pinhole camera seen through eight rendered board poses.
TEST(CharucoDetector, CalibratesARenderedCamera) {
  const BoardConfig board = TestBoard();
  const cv::Mat flat = FlatBoard(board);
  const double s = board.square_m / kSquarePx;  // metres a flat pixel
  const cv::Matx33d flat_to_board(s, 0, (0.5 - kMarginPx) * s, 0, s, (0.5 - kMarginPx) * s, 0, 0,
                                  1);
  const testing::RenderedCalibration rendered =
      testing::CalibrateRenderedCamera(board, flat, flat_to_board, {0.14, 0.10}, "ChArUco");
  const Camera& camera = rendered.camera;
  const CameraIntrinsicsSummary& summary = rendered.summary;
  for (size_t frame = 0; frame < rendered.corners_per_view.size(); ++frame)
    EXPECT_GE(rendered.corners_per_view[frame], 20) << "pose " << frame;
  EXPECT_EQ(summary.num_used, 8);
  EXPECT_NEAR(camera.fx(), 700.0, 0.7);
  EXPECT_NEAR(camera.fy(), 705.0, 0.7);
  EXPECT_NEAR(camera.cx(), 402.3, 0.5);
  EXPECT_NEAR(camera.cy(), 297.8, 0.5);
  EXPECT_LT(summary.rms_px, 0.06);
}

// Small, oblique squares: the synthetic presets' board (8 x 6 squares of 0.10 m, markers 0.075 m)
// rendered through a distorted 1280 x 1024 camera (synthetic/render/board_render.h: blur 0.6 px,
// read noise 1.5 + shot noise), squares of 15-18 px (their shorter side) seen frontally and
// tilted by 45 and 60 degrees; truth is Camera::Project of the corners (pixel-centre convention, as
// the renderer). The bounds come from bench/charuco_corner_bench (200 random views, seeds 1 and 2):
// the saddle fit's RMS is 0.03-0.05 px for squares of 10-30 px, its largest error there 0.2-0.3 px,
// where the earlier cornerSubPix refinement gave 0.11-0.15 px RMS and errors up to 1.6 px. These 6
// views
// (~200 corners) measure 0.037 px RMS, max 0.13 px (earlier: 0.10 px, max 0.44 px). RMS < 0.08 px
// is twice the measurement: the RMS of 200 corners scatters by ~5 % with the noise, the rest is
// room for other noise seeds; max < 0.3 px (about 7 sigma of a 0.04 px per-axis error) fails on
// a corner pulled off its saddle.
TEST(CharucoDetector, IsAccurateOnSmallObliqueSquares) {
  const BoardConfig board = SyntheticSessionOptions::DefaultSyntheticBoard();
  Eigen::Matrix3d k;
  k << 1175.0, 0, 643.1, 0, 1175.0, 507.3, 0, 0, 1;
  Camera camera =
      MakeCamera("cam", 1280, 1024, k, {-0.075, 0.012, 1.3e-4, -0.8e-4, 0.0}, Rigid3d());
  camera.num_distortion = 5;
  const BoardRenderOptions render;
  const BoardTexture texture(board, render);
  const cv::Mat map = UndistortionMap(camera);
  const CharucoDetector detector(board);
  CharucoDetectorOptions before_options;  // the earlier refinement, for the record
  before_options.refinement = CornerRefinement::kCornerSubPix;
  before_options.smoothing_sigma_px = 0.0;
  const CharucoDetector before(board, before_options);
  const std::vector<Eigen::Vector3d> corners = board.CornersInBoard();
  const Eigen::Vector3d middle(0.4, 0.3, 0.0);
  struct Pose {
    double square_px, tilt_deg, azimuth_deg, spin_deg;
  };
  ErrorStats ours, earlier;
  int view = 0;
  // Frontal square sizes; the tilted views' foreshortened sides are 15-18 px.
  for (const Pose& pose : {Pose{15, 0, 0, 10}, Pose{22, 45, 30, -20}, Pose{30, 60, 100, 35},
                           Pose{18, 0, 0, 40}, Pose{36, 60, -60, 5}, Pose{25, 45, 150, -30}}) {
    const double azimuth = pose.azimuth_deg * M_PI / 180.0;
    const Eigen::Quaterniond rotation =
        Eigen::AngleAxisd(pose.tilt_deg * M_PI / 180.0,
                          Eigen::Vector3d(std::cos(azimuth), std::sin(azimuth), 0.0)) *
        Eigen::AngleAxisd(pose.spin_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ());
    const double depth = camera.fx() * board.square_m / pose.square_px;
    const Rigid3d cam_from_board(rotation, Eigen::Vector3d(0.03, -0.02, depth) - rotation * middle);
    const cv::Mat image = RenderBoardView(camera, map, texture, cam_from_board, 0.8, 15.0, render,
                                          100 + static_cast<uint64_t>(view));
    const BoardDetection detection = detector.Detect(image);
    // Small squares still give corners (OpenCV misses some of the smallest markers).
    EXPECT_GE(detection.size(), board.NumCorners() / 2) << "view " << view;
    for (int i = 0; i < detection.size(); ++i)
      ours.Add(detection.pixels[i] -
               *camera.Project(cam_from_board * corners[detection.corner_ids[i]]));
    const BoardDetection old = before.Detect(image);
    for (int i = 0; i < old.size(); ++i)
      earlier.Add(old.pixels[i] - *camera.Project(cam_from_board * corners[old.corner_ids[i]]));
    ++view;
  }
  std::printf("small squares, earlier cornerSubPix: n=%d rms %.4f px, max %.4f px\n", earlier.n,
              earlier.rms(), earlier.max);
  std::printf(
      "small squares, CharucoDetector: n=%d mean (%+.4f, %+.4f) px, rms %.4f px, max %.4f px\n",
      ours.n, ours.mean().x(), ours.mean().y(), ours.rms(), ours.max);
  ASSERT_GT(ours.n, 0);
  EXPECT_LT(ours.rms(), 0.08);
  EXPECT_LT(ours.max, 0.3);
}

// A frontal view (40 px squares) of `printed` rendered through the presets' camera, detected as
// `assumed`: how many corners, and the largest error against the truth.
std::pair<int, double> DetectRenderedBoard(const BoardConfig& printed, const BoardConfig& assumed) {
  Eigen::Matrix3d k;
  k << 1175.0, 0, 643.1, 0, 1175.0, 507.3, 0, 0, 1;
  Camera camera = MakeCamera("cam", 1280, 1024, k, {-0.075, 0.012, 0, 0, 0.0}, Rigid3d());
  camera.num_distortion = 5;
  const BoardRenderOptions render;
  const BoardTexture texture(printed, render);
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()));
  const Rigid3d cam_from_board(
      tilt, Eigen::Vector3d(0, 0, camera.fx() * printed.square_m / 40.0) -
                tilt * Eigen::Vector3d(0.5 * printed.cols * printed.square_m,
                                       0.5 * printed.rows * printed.square_m, 0.0));
  const cv::Mat image = RenderBoardView(camera, UndistortionMap(camera), texture, cam_from_board,
                                        0.9, 15.0, render, 7);
  const BoardDetection detection = CharucoDetector(assumed).Detect(image);
  const std::vector<Eigen::Vector3d> corners = assumed.CornersInBoard();
  double worst = 0.0;
  for (int i = 0; i < detection.size(); ++i)
    worst = std::max(worst, (detection.pixels[i] -
                             *camera.Project(cam_from_board * corners[detection.corner_ids[i]]))
                                .norm());
  return {detection.size(), worst};
}

TEST(CharucoDetector, ReadsBoardsOfTheLegacyLayout) {
  // An 8 x 6 board (even rows) as OpenCV drew it before 4.6: square (0, 0) white, marker 0 in it.
  BoardConfig legacy = SyntheticSessionOptions::DefaultSyntheticBoard();
  legacy.legacy_pattern = true;
  EXPECT_FALSE(legacy.IsBlackSquare(0, 0));
  EXPECT_NEAR(legacy.CharucoMarkers()[0][0].x(), 0.0125, 1e-12);  // inset (0.1 - 0.075) / 2
  const BoardConfig current = SyntheticSessionOptions::DefaultSyntheticBoard();
  EXPECT_TRUE(current.IsBlackSquare(0, 0));
  EXPECT_NEAR(current.CharucoMarkers()[0][0].x(), 0.1125, 1e-12);  // marker 0 in square (1, 0)
  // Each read in its own layout: every corner, within the detector's bounds (0.3 px).
  for (const BoardConfig& board : {legacy, current}) {
    const auto [found, worst] = DetectRenderedBoard(board, board);
    EXPECT_EQ(found, board.NumCorners()) << board.legacy_pattern;
    EXPECT_LT(worst, 0.3) << board.legacy_pattern;
  }
  // Read in the other layout, the markers sit in the other white squares around each corner, yet
  // with two markers around every corner OpenCV 4.6's interpolation is symmetric about the corner
  // and lands on it: measured 35 of 35 corners within 0.11 px either way. The layout matters for
  // the markers themselves (their board poses) and for corners next to a lone marker.
  for (const auto& [printed, assumed] : {std::pair{legacy, current}, std::pair{current, legacy}}) {
    const auto [found, worst] = DetectRenderedBoard(printed, assumed);
    std::printf("legacy %d read as legacy %d: %d corners, worst %.2f px\n", printed.legacy_pattern,
                assumed.legacy_pattern, found, worst);
  }
  // With an odd number of rows both layouts are the same board.
  BoardConfig odd = current;
  odd.rows = 5;
  BoardConfig odd_legacy = odd;
  odd_legacy.legacy_pattern = true;
  EXPECT_EQ(odd.CharucoMarkers(), odd_legacy.CharucoMarkers());
}

TEST(CharucoDetector, FindsInvertedBoards) {
  const BoardConfig board = TestBoard();
  cv::Mat flat = FlatBoard(board);
  const cv::Matx33d h = testing::HomographyTo(flat.size(), testing::TestQuads()[1]);
  const cv::Mat image = testing::RenderWarped(flat, h, cv::Size(800, 600));
  cv::Mat inverted;
  cv::bitwise_not(image, inverted);
  const BoardDetector detector(board);
  const BoardDetection normal = detector.Detect(image);
  const BoardDetection found = detector.Detect(inverted);
  EXPECT_FALSE(normal.inverted);
  EXPECT_TRUE(found.inverted);
  ASSERT_EQ(found.corner_ids, normal.corner_ids);
  for (int i = 0; i < found.size(); ++i)
    EXPECT_LT((found.pixels[i] - normal.pixels[i]).norm(), 0.05)
        << "corner " << found.corner_ids[i];
  BoardDetectorOptions no_retry;
  no_retry.try_inverted = false;
  EXPECT_TRUE(BoardDetector(board, no_retry).Detect(inverted).empty());
}

TEST(CharucoDetector, EmptyOnABlankImage) {
  const BoardDetector detector(TestBoard());
  const BoardDetection detection = detector.Detect(cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
  EXPECT_TRUE(detection.empty());
  EXPECT_TRUE(detection.tag_ids.empty());
}

TEST(CharucoDetector, RejectsUnknownDictionaries) {
  BoardConfig board = TestBoard();
  board.dictionary = "DICT_9X9_1";
  EXPECT_THROW(CharucoDetector{board}, std::invalid_argument);
  board.dictionary = "DICT_4X4_50";
  board.cols = 15;
  board.rows = 15;  // 112 markers
  EXPECT_THROW(CharucoDetector{board}, std::invalid_argument);
}

// core/board.h keeps the dictionary names without the aruco header: every one must sit at
// OpenCV's enum value.
TEST(CharucoDetector, DictionaryIndicesAreOpenCvsEnum) {
  const std::pair<const char*, int> kExpected[] = {
      {"DICT_4X4_50", cv::aruco::DICT_4X4_50},
      {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
      {"DICT_4X4_250", cv::aruco::DICT_4X4_250},
      {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000},
      {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
      {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
      {"DICT_5X5_250", cv::aruco::DICT_5X5_250},
      {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000},
      {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
      {"DICT_6X6_100", cv::aruco::DICT_6X6_100},
      {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
      {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000},
      {"DICT_7X7_50", cv::aruco::DICT_7X7_50},
      {"DICT_7X7_100", cv::aruco::DICT_7X7_100},
      {"DICT_7X7_250", cv::aruco::DICT_7X7_250},
      {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000},
      {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
      {"DICT_APRILTAG_16h5", cv::aruco::DICT_APRILTAG_16h5},
      {"DICT_APRILTAG_25h9", cv::aruco::DICT_APRILTAG_25h9},
      {"DICT_APRILTAG_36h10", cv::aruco::DICT_APRILTAG_36h10},
      {"DICT_APRILTAG_36h11", cv::aruco::DICT_APRILTAG_36h11}};
  for (const auto& [name, id] : kExpected) EXPECT_EQ(ArucoDictionaryIndex(name), id) << name;
  EXPECT_EQ(ArucoDictionaryIndex("DICT_6X6_251"), -1);
}

void ExpectGoldMarkers(const std::filesystem::path& image_path, const nlohmann::json& gold) {
  const cv::Mat image = cv::imread(image_path.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty()) << image_path;
  const BoardDetection detection =
      BoardDetector(testing::OpenCvCharucoTutorialBoard()).Detect(image);
  std::map<int, std::array<Eigen::Vector2d, 4>> found;
  for (size_t i = 0; i < detection.tag_ids.size(); ++i)
    found[detection.tag_ids[i]] = detection.tag_corners[i];
  const auto& ids = gold["ids"];
  const auto& corners = gold["corners"];
  for (size_t m = 0; m < ids.size(); ++m) {
    const int id = ids[m].get<int>();
    ASSERT_TRUE(found.count(id)) << image_path.filename() << ": marker " << id << " not found";
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d expected(corners[m][2 * k].get<double>(),
                                     corners[m][2 * k + 1].get<double>());
      EXPECT_LE((found[id][k] - expected).cwiseAbs().maxCoeff(), 1.0)
          << image_path.filename() << ": marker " << id << " corner " << k;
    }
  }
  EXPECT_GE(found.size(), ids.size());
  // Every chessboard corner between two found markers is found; each lies on a saddle.
  EXPECT_GE(detection.size(), 6) << image_path.filename();
  std::printf("%s: %zu markers, %d corners\n", image_path.filename().c_str(), found.size(),
              detection.size());
}

TEST(CharucoDetector, MatchesOpenCvGoldMarkersOnRealPhotos) {
  HAMILTON_REQUIRE_SHARED(dir, "images/charuco-opencv");
  std::ifstream in(dir / "gold_marker_corners.json");
  const nlohmann::json gold = nlohmann::json::parse(in);
  ExpectGoldMarkers(dir / "img_01.jpg", gold["img_01.jpg (== tutorial choriginal.jpg)"]);
  ExpectGoldMarkers(dir / "chocclusion_original.jpg", gold["chocclusion_original.jpg"]);
}

TEST(CharucoDetector, AllCornersOfTheUnoccludedPhotosAgreeWithOpenCvUpToItsBias) {
  HAMILTON_REQUIRE_SHARED(dir, "images/charuco-opencv/img_00.jpg");
  const BoardConfig board = testing::OpenCvCharucoTutorialBoard();
  const auto dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250);
  const auto charuco = cv::aruco::CharucoBoard::create(5, 7, 0.04f, 0.02f, dictionary);
  for (const char* name : {"img_00.jpg", "img_01.jpg", "img_02.jpg", "img_03.jpg"}) {
    const cv::Mat image = cv::imread((dir.parent_path() / name).string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(image.empty()) << name;
    const BoardDetection detection = BoardDetector(board).Detect(image);
    EXPECT_EQ(detection.size(), board.NumCorners()) << name;
    std::vector<std::vector<cv::Point2f>> markers;
    std::vector<int> ids, corner_ids;
    std::vector<cv::Point2f> interpolated;
    cv::aruco::detectMarkers(image, dictionary, markers, ids);
    cv::aruco::interpolateCornersCharuco(markers, ids, image, charuco, interpolated, corner_ids);
    std::map<int, Eigen::Vector2d> opencv;
    for (size_t i = 0; i < corner_ids.size(); ++i)
      opencv[corner_ids[i]] = Eigen::Vector2d(interpolated[i].x, interpolated[i].y);
    ErrorStats diff;
    for (int i = 0; i < detection.size(); ++i)
      if (opencv.count(detection.corner_ids[i]))
        diff.Add(detection.pixels[i] - opencv[detection.corner_ids[i]]);
    std::printf("%s: %d corners, ours - OpenCV mean (%+.3f, %+.3f), max %.3f px\n", name, diff.n,
                diff.mean().x(), diff.mean().y(), diff.max);
    EXPECT_LT(diff.max, 1.5) << name;  // no corner jumped to another saddle
  }
}

}  // namespace
}  // namespace hamilton
