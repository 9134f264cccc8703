// The parts of the rig calibration: board views, robust pose averaging, the camera graph and its
// spanning tree, the reprojection cost functor (gradient-checked), bad input.

#include <cmath>
#include <random>

#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <ceres/product_manifold.h>
#include <gtest/gtest.h>

#include "calib/board_views.h"
#include "calib/calibrate_rig.h"
#include "calib/camera_graph.h"
#include "calib/pose_averaging.h"
#include "calib/reprojection_error.h"
#include "core/error.h"
#include "core/rotation/conversions.h"
#include "tests/calib/rig_fixture.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

Eigen::Quaterniond RandomRotation(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  return Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
}

Eigen::Quaterniond SmallRotation(std::mt19937& rng, double sigma_rad) {
  std::normal_distribution<double> normal(0.0, sigma_rad);
  const Eigen::Vector3d v(normal(rng), normal(rng), normal(rng));
  return Eigen::Quaterniond(Eigen::AngleAxisd(v.norm(), v.normalized()));
}

TEST(CameraGraph, SpanningTreeTakesTheEdgesWithTheMostSharedViews) {
  // 0-1: 10, 0-2: 3, 1-2: 8, 2-3: 1, 1-3: 2, 4 isolated.
  CameraGraph graph;
  graph.shared_views.assign(5, std::vector<int>(5, 0));
  auto edge = [&](int a, int b, int n) { graph.shared_views[a][b] = graph.shared_views[b][a] = n; };
  edge(0, 1, 10);
  edge(0, 2, 3);
  edge(1, 2, 8);
  edge(2, 3, 1);
  edge(1, 3, 2);
  EXPECT_EQ(ChooseRootCamera(graph), 1);  // 10 + 8 + 2
  const SpanningTree tree = MaxSpanningTree(graph, 0);
  EXPECT_EQ(tree.parent, (std::vector<int>{-1, 0, 1, 1, -1}));
  EXPECT_EQ(tree.order, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_TRUE(tree.Reaches(3));
  EXPECT_FALSE(tree.Reaches(4));
}

TEST(CameraGraph, CountsSharedFramesIncludingTheFloor) {
  BoardPosesPerCamera poses(3);
  for (int f : {0, 1, 2, 5, kFloorFrame}) poses[0][f] = Rigid3d();
  for (int f : {1, 2, 3, kFloorFrame}) poses[1][f] = Rigid3d();
  for (int f : {7}) poses[2][f] = Rigid3d();
  const CameraGraph graph = BuildCameraGraph(poses);
  EXPECT_EQ(graph.shared_views[0][1], 3);
  EXPECT_EQ(graph.shared_views[1][0], 3);
  EXPECT_EQ(graph.shared_views[0][2], 0);
  EXPECT_EQ(graph.shared_views[0][0], 0);
}

TEST(PoseAveraging, RelativePoseIgnoresAFlippedView) {
  std::mt19937 rng(7);
  const Rigid3d b_from_a(RandomRotation(rng), Eigen::Vector3d(0.5, -1.0, 2.0));
  std::map<int, Rigid3d> a_from_board, b_from_board;
  for (int f = 0; f < 21; ++f) {
    const Rigid3d a(RandomRotation(rng), Eigen::Vector3d(0.1 * f, 0.2, 3.0));
    a_from_board[f] = a;
    Rigid3d b = b_from_a * a;
    b.rotation = SmallRotation(rng, 1e-3) * b.rotation;
    b.translation += Eigen::Vector3d(1e-3, -1e-3, 2e-3) * std::sin(f);
    if (f % 7 == 3)
      b.rotation =
          Eigen::Quaterniond(Eigen::AngleAxisd(2.5, Eigen::Vector3d::UnitX())) * b.rotation;
    b_from_board[f] = b;
  }
  const Rigid3d estimate = RelativePose(a_from_board, b_from_board, PoseAveragingOptions());
  EXPECT_LT(AngularDistance(estimate.rotation, b_from_a.rotation), 1e-3);
  EXPECT_LT((estimate.translation - b_from_a.translation).norm(), 0.02);
}

TEST(PoseAveraging, MeanOfAgreeingRotationsIsExact) {
  std::mt19937 rng(2);
  const Eigen::Quaterniond q = RandomRotation(rng);
  std::vector<Eigen::Quaterniond> samples = {q, Eigen::Quaterniond(-q.coeffs()), q};
  EXPECT_LT(AngularDistance(RobustMeanRotation(samples, PoseAveragingOptions()), q), 1e-12);
  EXPECT_NEAR(AngularDistance(Eigen::Quaterniond::Identity(), Eigen::Quaterniond(Eigen::AngleAxisd(
                                                                  1e-9, Eigen::Vector3d::UnitY()))),
              1e-9, 1e-18);
}

TEST(ReprojectionError, AutomaticDerivativesMatchNumericOnes) {
  std::mt19937 rng(4);
  const Camera camera = testing::RingCameras(testing::RigSceneOptions())[1];
  std::array<double, kNumIntrinsics> intrinsics = camera.intrinsics;
  const Rigid3d world_from_board(RandomRotation(rng), Eigen::Vector3d(0.1, 0.2, 1.0));
  // A corner that lands in front of the camera: put the board 3 m in front of it.
  const Rigid3d cam_from_board(world_from_board.rotation, Eigen::Vector3d(0.05, -0.1, 3.0));
  const Rigid3d cam_from_world = cam_from_board * world_from_board.Inverse();
  std::array<double, kPoseBlockSize> cam_block = PoseBlockFromRigid(cam_from_world);
  std::array<double, kPoseBlockSize> board_block = PoseBlockFromRigid(world_from_board);
  std::unique_ptr<ceres::CostFunction> cost(BoardCornerReprojectionError::Create(
      Eigen::Vector3d(0.12, 0.06, 0.0), Eigen::Vector2d(600.0, 500.0)));

  ceres::ProductManifold<ceres::EigenQuaternionManifold, ceres::EuclideanManifold<3>> pose_manifold;
  const std::vector<const ceres::Manifold*> manifolds = {nullptr, &pose_manifold, &pose_manifold};
  ceres::NumericDiffOptions numeric;
  ceres::GradientChecker checker(cost.get(), &manifolds, numeric);
  ceres::GradientChecker::ProbeResults results;
  const double* parameters[] = {intrinsics.data(), cam_block.data(), board_block.data()};
  EXPECT_TRUE(checker.Probe(parameters, 1e-6, &results)) << results.error_log;

  // The residual is the projection minus the pixel.
  double residuals[2];
  cost->Evaluate(parameters, residuals, nullptr);
  Camera moved = camera;
  moved.cam_from_world = cam_from_world;
  const Eigen::Vector2d pixel = *moved.Project(world_from_board * Eigen::Vector3d(0.12, 0.06, 0.0));
  EXPECT_NEAR(residuals[0], pixel.x() - 600.0, 1e-9);
  EXPECT_NEAR(residuals[1], pixel.y() - 500.0, 1e-9);
}

TEST(BoardViews, UsableViewsNeedSpreadCorners) {
  BoardConfig board;  // 7 x 5 charuco: 6 x 4 inner corners
  CameraCorners corners;
  corners.frames.resize(3);
  for (int id = 0; id < 6; ++id)  // one row: collinear
    corners.frames[0].push_back({id, Eigen::Vector2d(100.0 + 30 * id, 100.0)});
  for (int id = 0; id < 24; ++id)
    corners.frames[2].push_back(
        {id, Eigen::Vector2d(100.0 + 30 * (id % 6), 100.0 + 30 * (id / 6))});
  const std::vector<BoardView> views = MakeBoardViews(corners, board, "cam.corners.csv");
  ASSERT_EQ(views.size(), 2u);
  EXPECT_EQ(views[0].frame, 0);
  EXPECT_EQ(views[1].frame, 2);
  BoardViewOptions options;
  options.min_corners = 6;
  EXPECT_FALSE(IsUsableView(views[0], options));
  EXPECT_TRUE(IsUsableView(views[1], options));
  options.min_corners = 25;
  EXPECT_FALSE(IsUsableView(views[1], options));
}

TEST(BoardViews, BadCornersNameTheFileAndFrame) {
  BoardConfig board;
  CameraCorners corners;
  corners.frames.resize(2);
  corners.frames[1].push_back({99, Eigen::Vector2d(1.0, 2.0)});
  try {
    MakeBoardViews(corners, board, "cam_07.corners.csv");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "cam_07.corners.csv");
    EXPECT_EQ(e.place(), "frame 1");
  }
  corners.frames[1] = {{3, Eigen::Vector2d(NAN, 2.0)}};
  EXPECT_THROW(MakeBoardViews(corners, board, "f"), InputError);
  corners.frames[1] = {{3, Eigen::Vector2d(1.0, 2.0)}, {3, Eigen::Vector2d(1.0, 2.0)}};
  EXPECT_THROW(MakeBoardViews(corners, board, "f"), InputError);
}

TEST(CalibrateRigInput, ACameraWithoutUsableViewsIsNamed) {
  testing::RigScene scene =
      testing::MakeRigScene(testing::RigSceneOptions{.num_cameras = 3, .num_frames = 20});
  for (auto& frame : scene.inputs[1].calibration.frames)
    frame.resize(std::min<size_t>(frame.size(), 3));
  scene.inputs[1].floor.frames.clear();
  try {
    CalibrateRig(scene.board, scene.inputs, RigCalibrationOptions(), nullptr);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "cam_02.corners.csv");
    EXPECT_NE(std::string(e.what()).find("camera cam_02"), std::string::npos) << e.what();
  }
}

TEST(CalibrateRigInput, NeedsTwoCamerasAndFiniteCorners) {
  testing::RigScene scene =
      testing::MakeRigScene(testing::RigSceneOptions{.num_cameras = 3, .num_frames = 20});
  std::vector<RigCalibrationInput> one = {scene.inputs[0]};
  EXPECT_THROW(CalibrateRig(scene.board, one, RigCalibrationOptions(), nullptr), InputError);
  scene.inputs[2].calibration.frames[4].push_back({0, Eigen::Vector2d(NAN, 1.0)});
  // Corner 0 may be there already: either way the frame is bad input.
  EXPECT_THROW(CalibrateRig(scene.board, scene.inputs, RigCalibrationOptions(), nullptr),
               InputError);
}

TEST(CalibrateRigInput, ACameraSharingNoViewIsNamed) {
  testing::RigScene scene =
      testing::MakeRigScene(testing::RigSceneOptions{.num_cameras = 3, .num_frames = 30});
  // Camera 3 keeps its views but they move to frames no other camera has, and no floor.
  CameraCorners& corners = scene.inputs[2].calibration;
  std::vector<std::vector<CornerObservation>> moved(corners.frames.size());
  moved.insert(moved.end(), corners.frames.begin(), corners.frames.end());
  corners.frames = moved;
  scene.inputs[2].floor.frames.clear();
  try {
    CalibrateRig(scene.board, scene.inputs, RigCalibrationOptions(), nullptr);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cam_03"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("shares no board view"), std::string::npos) << e.what();
  }
}

TEST(RigCalibrationOptions, CheckNamesTheProblem) {
  RigCalibrationOptions options;
  EXPECT_EQ(options.Check(), "");
  options.intrinsics.num_distortion = 3;
  EXPECT_NE(options.Check().find("num_distortion"), std::string::npos);
  options = RigCalibrationOptions();
  options.bundle_adjustment.huber_px = -1.0;
  EXPECT_NE(options.Check().find("huber_px"), std::string::npos);
  testing::RigScene scene = testing::MakeRigScene(testing::RigSceneOptions{.num_frames = 5});
  EXPECT_THROW(CalibrateRig(scene.board, scene.inputs, options, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
