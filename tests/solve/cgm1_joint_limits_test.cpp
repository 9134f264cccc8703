// Joint limits in IK mode (issue 8): both markers of the left forearm (LWRA, LWRB, which fix it)
// hidden for one second of the Plug-in Gait walk; the elbow stays within the model's limits (which
// it leaves without them) and, when the markers come back, returns to the solve that saw them,
// without a flip.

#include "solve/cgm1_ik.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/rotation/swing_twist.h"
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

// The cgm1 subject calibrated on the Plug-in Gait static trial, and the walk with bare labels.
struct PigWalk {
  Model model;
  Cgm1Calibration calibration;
  MarkerTrajectories walk;
};
PigWalk LoadPigWalk(const std::filesystem::path& static_path,
                    const std::filesystem::path& motion_path) {
  PigWalk pig;
  pig.model = LoadModel("cgm1");
  pig.calibration = testing::CalibratePig(pig.model, static_path);
  pig.walk = C3dToTrajectories(ReadC3d(motion_path));
  for (std::string& label : pig.walk.labels) label = std::string(BareMarkerLabel(label));
  return pig;
}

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
  const PigWalk pig = LoadPigWalk(static_path, motion_path);
  const Cgm1RigidSkeleton& rigid = pig.calibration.rigid;
  const std::vector<IkJointLimit> limits = Cgm1JointLimits(pig.model, rigid);
  const int forearm = *rigid.skeleton.FindSegment("LeftForeArm");
  const IkJointLimit* elbow = nullptr;
  for (const IkJointLimit& l : limits)
    if (l.segment == forearm) elbow = &l;
  ASSERT_NE(elbow, nullptr) << "cgm1 gives the left elbow no limits";

  const MarkerTrajectories& walk = pig.walk;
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

// Swing and twist of a joint (solve/joint_limit_cost.h), degrees.
Eigen::Vector2d SwingTwistDeg(const IkJointLimit& limit, const Eigen::Quaterniond& q) {
  const Eigen::Quaterniond axes(limit.axes);
  double swing = 0.0, twist = 0.0;
  SwingTwistAngles(Eigen::Quaterniond(axes.conjugate() * q.normalized() * axes), limit.twist_axis,
                   &swing, &twist);
  return Eigen::Vector2d(swing, twist) * 180.0 / M_PI;
}

// How far, in degrees, a joint is beyond a swing-twist limit (negative inside).
double ExcessDeg(const IkJointLimit& limit, const Eigen::Quaterniond& q) {
  const Eigen::Vector2d a = SwingTwistDeg(limit, q);
  constexpr double kDegPerRad = 180.0 / M_PI;
  return std::max({a[0] - limit.swing_max_rad * kDegPerRad, a[1] - limit.twist_max_rad * kDegPerRad,
                   limit.twist_min_rad * kDegPerRad - a[1]});
}

// A swing-twist limit where it is the natural description, the hip: the left thigh relative to
// the pelvis, with the thigh's and the shank's markers (LTHI, LKNE, LTIB, LANK) hidden for the same
// second, so that only the foot's markers hold the leg and the knee may swing about the
// hip-ankle line. The cone about the thigh's long axis (z) is 3 degrees wider than the hip swings
// in the hidden second with every marker seen, the twist's range that of the whole walk widened
// by 5 degrees each way. The unlimited hidden hip leaves them; the limited one stays within them.
TEST(Cgm1JointLimits, HiddenLegStaysWithinTheHipsSwingConeAndTwistRange) {
  HAMILTON_REQUIRE_SHARED(static_path, testing::kPigStatic);
  HAMILTON_REQUIRE_SHARED(motion_path, testing::kPigMotion);
  const PigWalk pig = LoadPigWalk(static_path, motion_path);
  const Cgm1RigidSkeleton& rigid = pig.calibration.rigid;
  const int thigh = *rigid.skeleton.FindSegment("LeftThigh");
  IkJointLimit limit;
  limit.kind = IkJointLimit::Kind::kSwingTwist;
  limit.segment = thigh;
  limit.twist_axis = 2;  // full ranges until measured: no limit at all
  for (const AnatomicalAttachment& a : rigid.anatomical)
    if (a.segment == "LeftThigh") limit.axes = a.axes;
  const MarkerTrajectories& walk = pig.walk;
  SolveOptions free = Cgm1IkSolveOptions();
  free.ik.joint_limits = {limit};
  const TakeSolution seen = SolveTake(rigid.skeleton, walk, free);
  double swing_deg = 0.0, twist_min_deg = 180.0, twist_max_deg = -180.0;
  for (int f = 0; f < walk.num_frames; ++f) {
    const Eigen::Vector2d a = SwingTwistDeg(limit, seen.poses[f].rotations[thigh]);
    if (f >= kHideFrom && f < kHideTo) swing_deg = std::max(swing_deg, a[0]);
    twist_min_deg = std::min(twist_min_deg, a[1]);
    twist_max_deg = std::max(twist_max_deg, a[1]);
  }
  ASSERT_LT(twist_max_deg - twist_min_deg, 170.0) << "the twist wraps: a range would not do";
  limit.swing_max_rad = (swing_deg + 3.0) * M_PI / 180.0;
  limit.twist_min_rad = (twist_min_deg - 5.0) * M_PI / 180.0;
  limit.twist_max_rad = (twist_max_deg + 5.0) * M_PI / 180.0;
  ASSERT_EQ(limit.Check(), "");
  SolveOptions limited = free;
  limited.ik.joint_limits = {limit};
  const MarkerTrajectories without_leg = Hide(walk, {"LTHI", "LKNE", "LTIB", "LANK"});
  const TakeSolution hidden = SolveTake(rigid.skeleton, without_leg, limited);
  const TakeSolution unlimited = SolveTake(rigid.skeleton, without_leg, free);
  double free_excess_deg = -180.0, excess_deg = -180.0;
  for (int f = kHideFrom; f < kHideTo; ++f) {
    free_excess_deg =
        std::max(free_excess_deg, ExcessDeg(limit, unlimited.poses[f].rotations[thigh]));
    excess_deg = std::max(excess_deg, ExcessDeg(limit, hidden.poses[f].rotations[thigh]));
  }
  std::printf(
      "  hip limit: swing %.1f deg, twist [%.1f, %.1f]; hidden, it goes %.1f deg beyond without "
      "it, %.1f with it\n",
      swing_deg + 3.0, twist_min_deg - 5.0, twist_max_deg + 5.0, free_excess_deg, excess_deg);
  EXPECT_GT(free_excess_deg, kLimitSlackDeg) << "the limit was not needed: a weak test";
  EXPECT_LE(excess_deg, kLimitSlackDeg);
  for (int f = kHideTo + kSettleFrames; f < walk.num_frames; ++f)
    EXPECT_LT(hidden.poses[f].rotations[thigh].angularDistance(seen.poses[f].rotations[thigh]) *
                  180.0 / M_PI,
              kReturnDeg)
        << "frame " << f;
}

}  // namespace
}  // namespace hamilton
