#include "reconstruct/undistort_table.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/io/text_io.h"
#include "reconstruct/undistort.h"
#include "synthetic/rig_generator.h"
#include "synthetic/synthetic_session.h"
#include "tests/reconstruct/reconstruct_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

// The table's result against the camera's own inversion over the image and beyond, in pixels of
// normalised difference (fx times the difference): to 1e-9 px, NaN where UndistortCentroids gives
// NaN.
void ExpectAgreesWithCamera(const Camera& camera) {
  const UndistortTable table(camera);
  double worst_px = 0.0;
  int compared = 0;
  for (double y = -80.0; y < camera.height + 80.0; y += 7.3)
    for (double x = -80.0; x < camera.width + 80.0; x += 7.3) {
      const Eigen::Vector2d pixel(x, y);
      const Eigen::Vector2d fast = table.Undistort(pixel);
      const ViewCentroids exact = UndistortCentroids(camera, {{pixel, 3.0}});
      const Eigen::Vector2d& reference = exact.normalized[0];
      ASSERT_EQ(fast.allFinite(), reference.allFinite()) << x << ", " << y;
      if (!fast.allFinite()) continue;
      worst_px = std::max(worst_px, camera.fx() * (fast - reference).cwiseAbs().maxCoeff());
      ++compared;
    }
  EXPECT_GT(compared, 20000);
  EXPECT_LT(worst_px, 1e-9);
}

TEST(UndistortTable, AgreesWithTheCameraForAMildLens) {
  ExpectAgreesWithCamera(testing::RingRig(1).cameras[0]);
}

TEST(UndistortTable, AgreesWithTheCameraForAStrongLens) {
  Rig rig = testing::RingRig(1);
  Camera camera = testing::LookAtCamera("webcam", Eigen::Vector3d(3, 0, 1), Eigen::Vector3d::Zero(),
                                        900.0, {-0.32, 0.12, 0.001, -0.0015, -0.02});
  ExpectAgreesWithCamera(camera);
}

TEST(UndistortTable, NonFinitePixelsGiveNaN) {
  const UndistortTable table(testing::RingRig(1).cameras[0]);
  EXPECT_FALSE(table.Undistort(Eigen::Vector2d(NAN, 3.0)).allFinite());
}

// RigUndistorter is UndistortFrame with the tables: the same pixels, normalised coordinates (to
// 1e-9 px) and rays, into a reused frame.
TEST(UndistortTable, RigUndistorterAgreesWithUndistortFrame) {
  const Rig rig = testing::RingRig(4);
  std::mt19937 rng(2);
  std::vector<Eigen::Vector3d> points;
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  for (int i = 0; i < 30; ++i) points.emplace_back(u(rng), u(rng), 1.0 + u(rng));
  const std::vector<std::vector<Centroid>> centroids =
      testing::ProjectPoints(rig, points, 0.2, 0.1, &rng, nullptr);
  std::vector<const std::vector<Centroid>*> lists;
  for (const auto& c : centroids) lists.push_back(&c);
  lists[2] = nullptr;  // a camera without centroids
  const FrameViews reference = UndistortFrame(rig, lists);
  const RigUndistorter undistorter(rig);
  FrameViews frame;
  for (int pass = 0; pass < 2; ++pass) {  // the second pass reuses the buffers
    undistorter.Undistort(lists, &frame);
    ASSERT_EQ(frame.views.size(), reference.views.size());
    for (size_t c = 0; c < frame.views.size(); ++c) {
      ASSERT_EQ(frame.views[c].size(), reference.views[c].size());
      for (int k = 0; k < frame.views[c].size(); ++k) {
        EXPECT_EQ(frame.views[c].pixels[k], reference.views[c].pixels[k]);
        EXPECT_LT(rig.cameras[c].fx() *
                      (frame.views[c].normalized[k] - reference.views[c].normalized[k]).norm(),
                  1e-9);
        EXPECT_LT((frame.views[c].rays_in_world[k] - reference.views[c].rays_in_world[k]).norm(),
                  1e-12);
      }
    }
  }
}

// How far apart two solutions of distort(x) = t may lie when both meet t to rounding, in pixels:
// the camera's inversion stops at a residual of 1e-16 or where no step improves it, the table's
// Newton one step after its residual fell below 1e-9 (quadratic convergence takes that to
// rounding), so each residual is within a few ulp of the target's size plus the rounding of the
// distortion's evaluation (about ten terms): 8 eps max(1, |t|) each, 16 for the two. The solutions
// then differ by at most |J^-1| (infinity norm, at the solution) times that, times the focal
// length in pixels.
double AgreementBoundPx(const Camera& camera, const Eigen::Vector2d& x, const Eigen::Vector2d& t) {
  Eigen::Matrix2d J;
  DistortWithJacobian(camera.intrinsics.data(), x, &J);
  const double inverse_norm = J.inverse().cwiseAbs().rowwise().sum().maxCoeff();
  const double eps = std::numeric_limits<double>::epsilon();
  return std::max(camera.fx(), camera.fy()) * inverse_norm * 16.0 * eps *
         std::max(1.0, t.cwiseAbs().maxCoeff());
}

// UndistortBatch over `count` random pixels of the whole image and 80 px beyond it (past the
// table's margin, where the camera's own inversion answers), in one call (many blocks), against
// the exact iterative inversion of UndistortCentroids: within AgreementBoundPx, NaN where it gives
// NaN; and against the table's one-pixel Undistort within the same bound.
void ExpectBatchAgreesWithExact(const Camera& camera, int count, uint32_t seed) {
  const UndistortTable table(camera);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-80.0, camera.width + 80.0);
  std::uniform_real_distribution<double> y(-80.0, camera.height + 80.0);
  std::vector<Centroid> centroids(count);
  for (Centroid& c : centroids) c.pixel = Eigen::Vector2d(x(rng), y(rng));
  std::vector<Eigen::Vector2d> batch(count);
  table.UndistortBatch(centroids.data(), count, batch.data());
  const ViewCentroids exact = UndistortCentroids(camera, centroids);
  double worst_ratio = 0.0;  // largest difference over its bound
  int finite = 0;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2d& reference = exact.normalized[i];
    ASSERT_EQ(batch[i].allFinite(), reference.allFinite()) << camera.name << " " << i;
    if (!reference.allFinite()) continue;
    ++finite;
    const Eigen::Vector2d& pixel = centroids[i].pixel;
    const Eigen::Vector2d t((pixel.x() - camera.cx()) / camera.fx(),
                            (pixel.y() - camera.cy()) / camera.fy());
    const double bound = AgreementBoundPx(camera, reference, t);
    const double to_exact = camera.fx() * (batch[i] - reference).cwiseAbs().maxCoeff();
    const double to_single =
        camera.fx() * (batch[i] - table.Undistort(pixel)).cwiseAbs().maxCoeff();
    worst_ratio = std::max({worst_ratio, to_exact / bound, to_single / bound});
  }
  EXPECT_GT(finite, count * 9 / 10) << camera.name;
  EXPECT_LE(worst_ratio, 1.0) << camera.name;
}

TEST(UndistortTable, BatchAgreesWithTheExactInversionOnModelLenses) {
  ExpectBatchAgreesWithExact(testing::RingRig(1).cameras[0], 20000, 1);
  ExpectBatchAgreesWithExact(
      testing::LookAtCamera("webcam", Eigen::Vector3d(3, 0, 1), Eigen::Vector3d::Zero(), 900.0,
                            {-0.32, 0.12, 0.001, -0.0015, -0.02}),
      20000, 2);
  // The rational model (k4, k5, k6): the batch loop's quotient.
  const Camera rational = MakeCamera(
      "rational", 1280, 1024, (Eigen::Matrix3d() << 1100, 0, 640, 0, 1100, 512, 0, 0, 1).finished(),
      {-0.1, 0.05, 0.0005, -0.0003, 0.01, 0.02, 0.01, 0.003}, Rigid3d());
  ExpectBatchAgreesWithExact(rational, 20000, 3);
}

TEST(UndistortTable, BatchAgreesWithTheExactInversionOnSyntheticRigs) {
  const Rig rig = GenerateSyntheticRig(SyntheticPreset("small").rig, 1);
  for (size_t c = 0; c < rig.cameras.size(); ++c)
    ExpectBatchAgreesWithExact(rig.cameras[c], 5000, 10 + c);
}

TEST(UndistortTable, BatchAgreesWithTheExactInversionOnRealRigs) {
  HAMILTON_REQUIRE_SHARED(ballet, "sessions/ballet-8cam/rig.toml");
  const Rig rig = ReadRigToml(ballet);
  for (size_t c = 0; c < rig.cameras.size(); ++c)
    ExpectBatchAgreesWithExact(rig.cameras[c], 5000, 20 + c);
  // OpenCV's strongly distorted webcam of the test vectors.
  HAMILTON_REQUIRE_SHARED(vectors, "vectors/opencv460_camera_vectors.json");
  std::ifstream in(vectors);
  const nlohmann::json v = nlohmann::json::parse(in).at("project_undistort");
  Eigen::Matrix3d K;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) K(r, c) = v.at("K")[r][c].get<double>();
  ExpectBatchAgreesWithExact(
      MakeCamera("opencv_webcam", 1280, 720, K, v.at("dist").get<std::vector<double>>(), {}), 20000,
      30);
}

// With fewer Newton steps allowed than a block takes, the batch is Undistort pixel by pixel.
TEST(UndistortTable, BatchWithOneStepIsUndistort) {
  UndistortTableOptions options;
  options.max_newton_steps = 1;
  const Camera camera = testing::RingRig(1).cameras[0];
  const UndistortTable table(camera, options);
  std::vector<Centroid> centroids;
  for (double x = 0.0; x < camera.width; x += 97.0)
    for (double y = 0.0; y < camera.height; y += 89.0) centroids.push_back({{x, y}, 2.0});
  std::vector<Eigen::Vector2d> batch(centroids.size());
  table.UndistortBatch(centroids.data(), static_cast<int>(centroids.size()), batch.data());
  for (size_t i = 0; i < centroids.size(); ++i) {
    const Eigen::Vector2d single = table.Undistort(centroids[i].pixel);
    ASSERT_EQ(batch[i].allFinite(), single.allFinite());
    if (single.allFinite()) {
      EXPECT_EQ(batch[i], single);
    }
  }
}

TEST(UndistortTable, OptionsAreChecked) {
  UndistortTableOptions options;
  EXPECT_EQ(options.Check(), "");
  options.cell_px = 0.0;
  EXPECT_NE(options.Check(), "");
  options = {};
  options.max_newton_steps = 0;
  EXPECT_NE(options.Check(), "");
}

}  // namespace
}  // namespace hamilton
