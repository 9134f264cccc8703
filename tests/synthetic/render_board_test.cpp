// Rendered calibration images: the ChArUco board through the full camera model. OpenCV's aruco
// finds the markers and the corners where the truth projects them (OpenCV 4.6's +0.5 px bias of
// interpolateCornersCharuco aside, see DESIGN.md), and cornerSubPix converges onto the true
// projections: the texture, the board frame and the pixel-centre convention agree.
#include <cmath>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "synthetic/render/board_render.h"
#include "synthetic/rig_generator.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

BoardConfig TestBoard() {
  BoardConfig board;
  board.cols = 6;
  board.rows = 5;
  board.square_m = 0.05;
  board.marker_m = 0.037;
  board.dictionary = "DICT_6X6_250";
  return board;
}

// A 480 x 400 camera with distortion looking at the board from 0.75 m, tilted.
struct View {
  Camera camera;
  Rigid3d world_from_board;
};
View TestView() {
  Eigen::Matrix3d k;
  k << 520, 0, 241.2, 0, 515, 197.6, 0, 0, 1;
  View view;
  view.camera = MakeCamera("cam", 480, 400, k, {-0.15, 0.04, 3e-4, -2e-4, 0.0}, Rigid3d());
  const BoardConfig board = TestBoard();
  const Eigen::Vector3d centre(board.cols * board.square_m / 2, board.rows * board.square_m / 2, 0);
  // Board face (-z) towards the camera: rotate the board so its -z looks at the origin, then tilt.
  const Eigen::Quaterniond q = Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(-0.25, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ());
  view.world_from_board = Rigid3d(q, Eigen::Vector3d(0.02, -0.01, 0.75) - q * centre);
  return view;
}

TEST(RenderBoard, OpenCvFindsTheCornersWhereTheTruthProjectsThem) {
  const BoardConfig board = TestBoard();
  BoardRenderOptions options;
  options.read_noise = 0.5;
  const BoardTexture texture(board, options);
  const View view = TestView();
  const cv::Mat image = RenderBoardView(view.camera, UndistortionMap(view.camera), texture,
                                        view.world_from_board, 0.8, 12.0, options, 3);
  const auto dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250);
  const auto charuco =
      cv::aruco::CharucoBoard::create(board.cols, board.rows, static_cast<float>(board.square_m),
                                      static_cast<float>(board.marker_m), dictionary);
  std::vector<std::vector<cv::Point2f>> marker_corners;
  std::vector<int> marker_ids;
  cv::aruco::detectMarkers(image, dictionary, marker_corners, marker_ids);
  EXPECT_EQ(marker_ids.size(), static_cast<size_t>(board.cols * board.rows / 2));
  std::vector<cv::Point2f> corners;
  std::vector<int> ids;
  cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, image, charuco, corners, ids);
  ASSERT_EQ(ids.size(), static_cast<size_t>(board.NumCorners()));
  const std::vector<Eigen::Vector3d> truth = board.CornersInBoard();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < ids.size(); ++i) {
    const Eigen::Vector2d expected = *view.camera.Project(view.world_from_board * truth[ids[i]]);
    const Eigen::Vector2d found(corners[i].x, corners[i].y);
    EXPECT_LT((found - expected).norm(), 1.0) << "corner " << ids[i];  // ids map right
    mean += found - expected;
  }
  mean /= static_cast<double>(ids.size());
  std::printf("interpolateCornersCharuco mean offset (%.3f, %.3f) px\n", mean.x(), mean.y());

  // cornerSubPix from 0.6 px off converges onto the truth.
  std::vector<cv::Point2f> start;
  std::vector<Eigen::Vector2d> expected;
  for (int id = 0; id < board.NumCorners(); ++id) {
    expected.push_back(*view.camera.Project(view.world_from_board * truth[id]));
    start.emplace_back(static_cast<float>(expected.back().x() + 0.6),
                       static_cast<float>(expected.back().y() - 0.6));
  }
  cv::cornerSubPix(image, start, cv::Size(3, 3), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-4));
  double sum_sq = 0.0;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < start.size(); ++i) {
    const Eigen::Vector2d e = Eigen::Vector2d(start[i].x, start[i].y) - expected[i];
    sum_sq += e.squaredNorm();
    offset += e / static_cast<double>(start.size());
  }
  const double rms = std::sqrt(sum_sq / start.size());
  std::printf("cornerSubPix vs true projections: RMS %.3f px, mean (%.3f, %.3f) over %zu\n", rms,
              offset.x(), offset.y(), start.size());
  EXPECT_LT(rms, 0.08);
}

TEST(RenderBoard, UndistortionMapInvertsTheLens) {
  const Camera camera = TestView().camera;
  const cv::Mat map = UndistortionMap(camera);
  double worst = 0.0;
  for (int v = 0; v < camera.height; v += 7)
    for (int u = 0; u < camera.width; u += 5) {
      const cv::Vec2f n = map.at<cv::Vec2f>(v, u);
      const Eigen::Vector2d p = *camera.Project(Eigen::Vector3d(n[0], n[1], 1.0));
      worst = std::max(worst, (p - Eigen::Vector2d(u, v)).norm());
    }
  EXPECT_LT(worst, 2e-4);  // float storage: ~1e-7 normalised
}

TEST(RenderBoard, BackFaceAndBackground) {
  const BoardConfig board = TestBoard();
  BoardRenderOptions options;
  options.read_noise = 0.0;
  options.shot_noise_gain = 0.0;
  const BoardTexture texture(board, options);
  View view = TestView();
  const cv::Mat map = UndistortionMap(view.camera);
  // Turned around: the camera sees the plain back.
  view.world_from_board.rotation =
      view.world_from_board.rotation *
      Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()));
  const cv::Mat back =
      RenderBoardView(view.camera, map, texture, view.world_from_board, 1.0, 10.0, options, 1);
  EXPECT_EQ(back.at<uint8_t>(0, 0), 35);  // the room
  double lo, hi;
  cv::minMaxLoc(back, &lo, &hi);
  EXPECT_EQ(hi, 90.0);  // the back, no texture
  EXPECT_EQ(lo, 35.0);
}

TEST(RenderBoard, WritesTheCalibrationAndFloorImages) {
  SyntheticSessionOptions preset = SyntheticPreset("tiny");
  SyntheticSession session = GenerateSyntheticSession(preset);
  session.calibration.world_from_board.resize(2);  // keep the test fast
  session.rig.cameras.resize(3);
  const std::filesystem::path dir = testing::TempDir();
  BoardRenderOptions options;
  const ImageWriteSummary summary = WriteCalibrationImages(session, dir, options);
  int floor_cameras = 0;
  for (size_t c = 0; c < session.rig.cameras.size(); ++c) {
    const std::string& name = session.rig.cameras[c].name;
    for (int f = 0; f < 2; ++f) {
      const cv::Mat image = cv::imread((dir / "calibration" / name / FrameFileName(f)).string(),
                                       cv::IMREAD_UNCHANGED);
      ASSERT_FALSE(image.empty());
      EXPECT_EQ(image.type(), CV_8UC1);
      EXPECT_EQ(image.cols, session.rig.cameras[c].width);
    }
    const bool floor = !session.floor.corners[c].frames[0].empty();
    floor_cameras += floor;
    EXPECT_EQ(std::filesystem::exists(dir / "calibration" / "floor" / (name + ".png")), floor);
  }
  EXPECT_GT(floor_cameras, 0);
  EXPECT_EQ(summary.files, session.rig.cameras.size() * 2 + floor_cameras);
}

}  // namespace
}  // namespace hamilton
