// Joint limits in IK mode (issue 8): both markers of the left forearm (LWRA, LWRB, which fix it)
// hidden for one second of the Plug-in Gait walk; the elbow stays within the model's limits (which
// it leaves without them) and, when the markers come back, returns to the solve that saw them,
// without a flip.

#include "solve/cgm1_ik.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "solve/marker_frame.h"
#include "solve/model_reader.h"
#include "tests/solve/pig_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

constexpr int kHideFrom = 100, kHideTo = 200;  // one second at 100 Hz
// After the markers return: frames allowed to settle, and the agreement asked after them. The
// IK's warm start and temporal prior carry the hidden frames' pose for a few frames.
constexpr int kSettleFrames = 20;
constexpr double kReturnDeg = 0.5;
// The soft limit gives way by a fraction of a degree under the pull of the hand's marker.
constexpr double kLimitSlackDeg = 1.0;

MarkerTrajectories Hide(MarkerTrajectories t, const std::vector<std::string>& names) {
  for (int m = 0; m < t.num_markers(); ++m)
    for (const std::string& name : names)
      if (BareMarkerLabel(t.labels[m]) == name)
        for (int f = kHideFrom; f < kHideTo; ++f)
          t.Set(f, m, Eigen::Vector3d::Constant(std::nan("")), -1.0f);
  return t;
}

// The elbow's limited angles (upper arm's anatomical frame to the forearm's), degrees.
Eigen::Vector3d LimitAnglesDeg(const IkJointLimit& limit, const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r =
      limit.parent_axes.transpose() * q.normalized().toRotationMatrix() * limit.axes;
  return TaitBryanAngles<double>(r, EulerSequence::Parse(limit.sequence).axes) * 180.0 / M_PI;
}

TEST(Cgm1JointLimits, HiddenForearmStaysWithinItsLimitsAndReturnsWithoutAFlip) {
  HAMILTON_REQUIRE_SHARED(static_path, testing::kPigStatic);
  HAMILTON_REQUIRE_SHARED(motion_path, testing::kPigMotion);
  const Model model = LoadModel("cgm1");
  const Cgm1Calibration calibration = testing::CalibratePig(model, static_path);
  const Cgm1RigidSkeleton& rigid = calibration.rigid;
  const std::vector<IkJointLimit> limits = Cgm1JointLimits(model, rigid);
  const int forearm = *rigid.skeleton.FindSegment("LeftForeArm");
  const IkJointLimit* elbow = nullptr;
  for (const IkJointLimit& l : limits)
    if (l.segment == forearm) elbow = &l;
  ASSERT_NE(elbow, nullptr) << "cgm1 gives the left elbow no limits";

  MarkerTrajectories walk = C3dToTrajectories(ReadC3d(motion_path));
  for (std::string& label : walk.labels) label = std::string(BareMarkerLabel(label));
  SolveOptions options = Cgm1IkSolveOptions();
  options.ik.joint_limits = limits;
  const TakeSolution seen = SolveTake(rigid.skeleton, walk, options);
  const MarkerTrajectories without_forearm = Hide(walk, {"LWRA", "LWRB"});
  const TakeSolution hidden = SolveTake(rigid.skeleton, without_forearm, options);
  SolveOptions unlimited = options;
  unlimited.ik.joint_limits.clear();
  const TakeSolution free = SolveTake(rigid.skeleton, without_forearm, unlimited);
  double free_excess_deg = 0.0;  // the farthest the unlimited elbow goes beyond a limit
  for (int f = kHideFrom; f < kHideTo; ++f) {
    const Eigen::Vector3d a = LimitAnglesDeg(*elbow, free.poses[f].rotations[forearm]);
    for (int c = 0; c < 3; ++c)
      free_excess_deg = std::max({free_excess_deg, a[c] - elbow->max_rad[c] * 180.0 / M_PI,
                                  elbow->min_rad[c] * 180.0 / M_PI - a[c]});
  }
  std::printf("  without limits the hidden elbow goes %.1f deg beyond them\n", free_excess_deg);
  EXPECT_GT(free_excess_deg, kLimitSlackDeg) << "the limits were not needed: a weak test";
  for (int f = 0; f < walk.num_frames; ++f) {
    const Eigen::Vector3d a = LimitAnglesDeg(*elbow, hidden.poses[f].rotations[forearm]);
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(a[c], elbow->min_rad[c] * 180.0 / M_PI - kLimitSlackDeg) << "frame " << f;
      EXPECT_LE(a[c], elbow->max_rad[c] * 180.0 / M_PI + kLimitSlackDeg) << "frame " << f;
    }
    if (f < kHideTo + kSettleFrames && f >= kHideFrom) continue;
    const Eigen::Quaterniond& q = hidden.poses[f].rotations[forearm];
    const Eigen::Quaterniond& p = seen.poses[f].rotations[forearm];
    EXPECT_LT(q.angularDistance(p) * 180.0 / M_PI, kReturnDeg) << "frame " << f;
  }
  std::printf("  marker residual %.3f mm RMS (seen), %.3f (hidden)\n", seen.summary.marker_rmse_mm,
              hidden.summary.marker_rmse_mm);
  for (int f = kHideFrom - 5; f < kHideTo + 20; f += 5) {
    const Eigen::Vector3d a = LimitAnglesDeg(*elbow, hidden.poses[f].rotations[forearm]);
    const Eigen::Vector3d b = LimitAnglesDeg(*elbow, seen.poses[f].rotations[forearm]);
    std::printf("  frame %3d elbow hidden %6.1f %6.1f %6.1f seen %6.1f %6.1f %6.1f deg\n", f, a[0],
                a[1], a[2], b[0], b[1], b[2]);
  }
}

}  // namespace
}  // namespace hamilton
