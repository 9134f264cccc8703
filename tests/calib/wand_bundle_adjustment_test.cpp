// WandBundleAdjust: from a perturbed start on noise-free centroids it returns the truth (the wand's
// length fixes the scale, the fixed camera the gauge), with each wand direction kept unit; a
// one-marker wand with the L-frame's markers as control points likewise (they fix the gauge and
// the scale, no camera held).
#include <cmath>

#include <gtest/gtest.h>

#include "calib/wand/wand_bundle_adjustment.h"
#include "core/rotation/conversions.h"
#include "synthetic/random.h"
#include "synthetic/rig_generator.h"

namespace hamilton {
namespace {

const std::vector<double> kMarkers = {0.0, 0.12, 0.50};

TEST(WandBundleAdjustment, ConvergesToTheTruthOnExactCentroids) {
  const Rig truth = GenerateSyntheticRig({}, 21);
  Rng rng(21);
  WandAdjustmentState state;
  std::vector<WandPose> true_wands;
  std::vector<WandObservation> observations;
  for (int w = 0; w < 150; ++w) {
    const WandPose wand{
        Eigen::Vector3d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(0.5, 1.8)),
        rng.UnitVector()};
    true_wands.push_back(wand);
    for (size_t c = 0; c < truth.cameras.size(); ++c)
      for (int m = 0; m < 3; ++m) {
        const std::optional<Eigen::Vector2d> pixel =
            truth.cameras[c].Project(wand.Marker(kMarkers[m]));
        if (pixel && truth.cameras[c].InImage(*pixel))
          observations.push_back({static_cast<int>(c), w, m, *pixel});
      }
  }
  state.cameras = truth.cameras;
  state.fixed_camera = 0;
  for (size_t c = 0; c < state.cameras.size(); ++c) {
    Camera& camera = state.cameras[c];
    camera.num_distortion = 4;
    camera.intrinsics[kFx] *= 1.03;
    camera.intrinsics[kFy] *= 0.98;
    camera.intrinsics[kK1] = 0.0;
    if (c == 0) continue;
    camera.cam_from_world.translation += Eigen::Vector3d(0.02, -0.03, 0.01);
    camera.cam_from_world.rotation =
        (camera.cam_from_world.rotation *
         Eigen::Quaterniond(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitY())))
            .normalized();
  }
  for (const WandPose& wand : true_wands)
    state.wands.push_back({wand.origin + Eigen::Vector3d(0.01, 0.0, -0.01),
                           (wand.direction + Eigen::Vector3d(0.03, -0.02, 0.0)).normalized()});
  const BundleAdjustmentSummary summary =
      WandBundleAdjust(observations, kMarkers, BundleAdjustmentOptions(), &state);
  ASSERT_TRUE(summary.usable) << summary.message;
  for (size_t c = 0; c < truth.cameras.size(); ++c) {
    EXPECT_LT((state.cameras[c].CenterInWorld() - truth.cameras[c].CenterInWorld()).norm(), 1e-6);
    EXPECT_NEAR(state.cameras[c].fx() / truth.cameras[c].fx(), 1.0, 1e-8);
    EXPECT_NEAR(state.cameras[c].intrinsics[kK1], truth.cameras[c].intrinsics[kK1], 1e-6);
  }
  for (size_t w = 0; w < true_wands.size(); ++w) {
    EXPECT_NEAR(state.wands[w].direction.norm(), 1.0, 1e-12);
    EXPECT_LT((state.wands[w].origin - true_wands[w].origin).norm(), 1e-6);
  }
  for (double e : WandReprojectionErrors(observations, kMarkers, state)) EXPECT_LT(e, 1e-6);
}

// A one-marker wand (free points) and an L-frame's four markers, every camera's view of each the
// mean of 600 frames: no camera is held, the control points are the world.
TEST(WandBundleAdjustment, OneMarkerWithControlPointsConvergesToTheTruth) {
  const Rig truth = GenerateSyntheticRig({}, 22);
  const std::vector<double> point = {0.0};
  const std::vector<Eigen::Vector3d> layout = {
      {0.0, 0.0, 0.012}, {0.20, 0.0, 0.012}, {0.45, 0.0, 0.012}, {0.0, 0.30, 0.012}};
  Rng rng(22);
  WandAdjustmentState state;
  std::vector<Eigen::Vector3d> true_points;
  std::vector<WandObservation> observations;
  for (int w = 0; w < 300; ++w) {
    true_points.emplace_back(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(0.3, 1.8));
    for (size_t c = 0; c < truth.cameras.size(); ++c) {
      const std::optional<Eigen::Vector2d> pixel = truth.cameras[c].Project(true_points.back());
      if (pixel && truth.cameras[c].InImage(*pixel))
        observations.push_back({static_cast<int>(c), w, 0, *pixel});
    }
  }
  std::vector<ControlPointObservation> controls;
  for (size_t c = 0; c < truth.cameras.size(); ++c)
    for (const Eigen::Vector3d& marker : layout)
      controls.push_back({static_cast<int>(c), marker, *truth.cameras[c].Project(marker), 600});
  state.cameras = truth.cameras;
  state.fixed_camera = -1;
  for (Camera& camera : state.cameras) {
    camera.num_distortion = 4;
    // The aspect ratio is held at its start (free points leave it undetermined): kept true.
    camera.intrinsics[kFx] *= 1.01;
    camera.intrinsics[kFy] *= 1.01;
    camera.intrinsics[kK1] *= 0.5;
    camera.cam_from_world.translation += Eigen::Vector3d(0.01, -0.02, 0.01);
    camera.cam_from_world.rotation =
        (camera.cam_from_world.rotation *
         Eigen::Quaterniond(Eigen::AngleAxisd(0.005, Eigen::Vector3d::UnitY())))
            .normalized();
  }
  for (const Eigen::Vector3d& p : true_points)
    state.wands.push_back({p + Eigen::Vector3d(0.01, 0.0, -0.01), Eigen::Vector3d::UnitX()});
  const BundleAdjustmentSummary summary =
      WandBundleAdjust(observations, point, BundleAdjustmentOptions(), &state, controls);
  ASSERT_TRUE(summary.usable) << summary.message;
  for (size_t c = 0; c < truth.cameras.size(); ++c) {
    EXPECT_LT((state.cameras[c].CenterInWorld() - truth.cameras[c].CenterInWorld()).norm(), 1e-6);
    EXPECT_NEAR(state.cameras[c].fx() / truth.cameras[c].fx(), 1.0, 1e-8);
  }
  for (size_t w = 0; w < true_points.size(); ++w)
    EXPECT_LT((state.wands[w].origin - true_points[w]).norm(), 1e-6);
}

TEST(WandBundleAdjustment, BadIndicesAreRefused) {
  WandAdjustmentState state;
  state.cameras.resize(1);
  state.wands.resize(1);
  EXPECT_THROW(WandBundleAdjust({{0, 0, 3, Eigen::Vector2d::Zero()}}, kMarkers, {}, &state),
               std::invalid_argument);
  EXPECT_THROW(WandBundleAdjust({{1, 0, 0, Eigen::Vector2d::Zero()}}, kMarkers, {}, &state),
               std::invalid_argument);
  // No camera held needs control points (the gauge); their camera must exist.
  state.fixed_camera = -1;
  EXPECT_THROW(WandBundleAdjust({{0, 0, 0, Eigen::Vector2d::Zero()}}, kMarkers, {}, &state),
               std::invalid_argument);
  EXPECT_THROW(WandBundleAdjust({{0, 0, 0, Eigen::Vector2d::Zero()}}, kMarkers, {}, &state,
                                {{1, Eigen::Vector3d::Zero(), Eigen::Vector2d::Zero(), 1}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
