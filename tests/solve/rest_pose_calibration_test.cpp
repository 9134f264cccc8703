// Rest-pose calibration with the humanoid's model (solve/models/humanoid.toml) on a noise-free
// static trial of the synthetic humanoid standing in its rest pose: the model's rules are the
// rules the humanoid is built to, so the calibrated skeleton is the true one to the rounding of
// the lab measurements (0.1 mm, halved by the widths) and of the true offsets (1 micrometre).
#include "solve/rest_pose_calibration.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "solve/model_reader.h"
#include "synthetic/humanoid.h"
#include "synthetic/humanoid_measurements.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

MarkerTrajectories StaticTrial(const Skeleton& skeleton, int frames) {
  MarkerTrajectories trial;
  trial.rate_hz = 100.0;
  for (const MarkerAttachment& m : skeleton.markers) trial.labels.push_back(m.name);
  trial.Resize(frames);
  const std::vector<Eigen::Vector3d> p = MarkerPositions(skeleton, SkeletonPose::Rest(skeleton));
  for (int f = 0; f < frames; ++f)
    for (size_t m = 0; m < p.size(); ++m) trial.Set(f, static_cast<int>(m), p[m], 0.0f, 1);
  return trial;
}

TEST(RestPoseCalibration, TheHumanoidsModelFindsItsSkeleton) {
  HumanoidOptions options;
  options.scale = 1.07;
  options.arm_factor = 0.96;
  options.leg_factor = 1.04;
  options.root_xy = Eigen::Vector2d(0.3, -1.2);
  const Humanoid humanoid = MakeHumanoid(options);
  const Skeleton& truth = humanoid.skeleton;
  const Model model = LoadModel("humanoid");
  ASSERT_TRUE(IsRestPoseModel(model));
  const RestPoseCalibration calibrated = CalibrateRestPoseModel(
      model, StaticTrial(truth, 5), "static.trc", HumanoidMeasurements(humanoid, 0.014));
  const Skeleton& skeleton = calibrated.skeleton;
  ASSERT_EQ(skeleton.Check(), "");
  ASSERT_EQ(skeleton.segments.size(), truth.segments.size());
  ASSERT_EQ(skeleton.markers.size(), truth.markers.size());
  constexpr double kTol = 1e-4;  // 0.1 mm
  for (size_t s = 0; s < truth.segments.size(); ++s) {
    EXPECT_EQ(skeleton.segments[s].name, truth.segments[s].name);
    EXPECT_EQ(skeleton.segments[s].parent, truth.segments[s].parent);
    EXPECT_MATRIX_NEAR(skeleton.segments[s].offset_in_parent, truth.segments[s].offset_in_parent,
                       kTol)
        << truth.segments[s].name;
  }
  for (const MarkerAttachment& m : truth.markers) {
    const MarkerAttachment& c = skeleton.markers[*skeleton.FindMarker(m.name)];
    EXPECT_EQ(skeleton.segments[c.segment].name, truth.segments[m.segment].name) << m.name;
    EXPECT_MATRIX_NEAR(c.offset_in_segment, m.offset_in_segment, kTol) << m.name;
  }
  EXPECT_EQ(calibrated.summary.frames_used, 5);
  EXPECT_EQ(calibrated.summary.computed.size(), truth.segments.size() - 1);  // one per joint
  for (const MarkerResidual& r : calibrated.summary.residuals) EXPECT_LT(r.rms_mm, 1e-9);
}

TEST(RestPoseCalibration, AMissingMarkerNamesTheMarkerAndTheFile) {
  const Humanoid humanoid = MakeHumanoid();
  Skeleton without = humanoid.skeleton;
  without.markers.erase(without.markers.begin() + *without.FindMarker("LKNM"));
  try {
    CalibrateRestPoseModel(LoadModel("humanoid"), StaticTrial(without, 2), "static.trc",
                           HumanoidMeasurements(humanoid, 0.014));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("static.trc"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("LKNM"), std::string::npos) << e.what();
  }
}

TEST(RestPoseCalibration, OnlyWorldFramedModelsAreRestPoseModels) {
  EXPECT_FALSE(IsRestPoseModel(LoadModel("cgm1-lower")));
}

}  // namespace
}  // namespace hamilton
