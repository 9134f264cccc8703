// IK reaches its minimum (issue 8): markers generated from a calibrated cgm1 skeleton in random
// poses, noise free, given to the IK with IK mode's options (Cgm1IkSolveOptions), give back the
// poses within 0.01 degrees at every joint. Each pose is its own
// one-frame take, so each starts from the rigid-fit initial pose (solve/initial_pose.h), as the
// first frame of a take or the first after a gap does.

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/rotation/swing_twist.h"
#include "solve/cgm1_calibration.h"
#include "solve/cgm1_ik.h"
#include "solve/model_reader.h"
#include "solve/solve_take.h"
#include "tests/solve/pig_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// The bar: noise-free markers, so the only error left is the solver's.
constexpr double kBarDeg = 0.01;
constexpr int kPoses = 40;

Eigen::Quaterniond AxisAngle(const Eigen::Vector3d& axis, double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

// A random rotation of at most `max_deg` about a random axis.
Eigen::Quaterniond RandomRotation(std::mt19937& rng, double max_deg) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> angle(0.0, max_deg * kDeg);
  return AxisAngle(Eigen::Vector3d(normal(rng), normal(rng), normal(rng)), angle(rng));
}

// The anatomical axes of a model segment in its rigid segment's frame.
Eigen::Matrix3d AxesOf(const Cgm1RigidSkeleton& rigid, const std::string& segment) {
  for (const AnatomicalAttachment& a : rigid.anatomical)
    if (a.segment == segment) return a.axes;
  return Eigen::Matrix3d::Identity();
}

// Anatomical ranges by segment name: knees and elbows flex 0..100 degrees about their segment's
// flexion (y) axis with 10 degrees of play; the other joints turn up to the given angle about a
// random axis; the pelvis has any heading and tilts up to 20 degrees.
Eigen::Quaterniond RandomJoint(std::mt19937& rng, const Cgm1RigidSkeleton& rigid,
                               const std::string& name) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (name == "Pelvis")
    return AxisAngle(Eigen::Vector3d::UnitZ(), (2.0 * unit(rng) - 1.0) * kPi) *
           RandomRotation(rng, 20.0);
  if (name.find("Shank") != std::string::npos || name.find("ForeArm") != std::string::npos) {
    const Eigen::Vector3d flexion = AxesOf(rigid, name).col(1);
    return AxisAngle(flexion, 100.0 * kDeg * unit(rng)) * RandomRotation(rng, 10.0);
  }
  const double max_deg = name.find("Thigh") != std::string::npos      ? 45.0
                         : name.find("UpperArm") != std::string::npos ? 60.0
                         : name == "Thorax" || name == "Head"         ? 25.0
                                                                      : 30.0;  // feet, hands
  return RandomRotation(rng, max_deg);
}

SkeletonPose RandomPose(std::mt19937& rng, const Cgm1RigidSkeleton& rigid) {
  SkeletonPose pose = SkeletonPose::Rest(rigid.skeleton);
  std::uniform_real_distribution<double> metres(-1.0, 1.0);
  pose.root_translation += Eigen::Vector3d(metres(rng), metres(rng), 0.1 * metres(rng));
  for (size_t s = 0; s < pose.rotations.size(); ++s)
    pose.rotations[s] = RandomJoint(rng, rigid, rigid.skeleton.segments[s].name);
  return pose;
}

MarkerTrajectories OneFrame(const Skeleton& skeleton, const SkeletonPose& pose) {
  MarkerTrajectories out;
  out.rate_hz = 100.0;
  for (const MarkerAttachment& m : skeleton.markers) out.labels.push_back(m.name);
  out.Resize(1);
  const std::vector<Eigen::Vector3d> markers = MarkerPositions(skeleton, pose);
  for (size_t m = 0; m < markers.size(); ++m) out.Set(0, static_cast<int>(m), markers[m], 0.001f);
  return out;
}

// The segment's only marker when it has one (its rotation about the joint-marker line is then
// unobservable: Plug-in Gait's hand with FIN alone), else nullptr.
const MarkerAttachment* SoleMarker(const Skeleton& skeleton, int segment) {
  const MarkerAttachment* sole = nullptr;
  for (const MarkerAttachment& m : skeleton.markers) {
    if (m.segment != segment) continue;
    if (sole) return nullptr;
    sole = &m;
  }
  return sole;
}

// Angle of the joint's rotation error, degrees; for a segment with one marker, of the error's
// swing off the joint-marker line only.
double JointErrorDeg(const Skeleton& skeleton, int segment, const Eigen::Quaterniond& truth,
                     const Eigen::Quaterniond& solved) {
  Eigen::Quaterniond error = truth.conjugate() * solved.normalized();
  if (const MarkerAttachment* m = SoleMarker(skeleton, segment))
    error = DecomposeSwingTwist(error, m->offset_in_segment).swing;
  return 2.0 * std::atan2(error.vec().norm(), std::abs(error.w())) / kDeg;
}

void ExpectPosesComeBack(const char* model_name) {
  HAMILTON_REQUIRE_SHARED(static_path, testing::kPigStatic);
  const Model model = LoadModel(model_name);
  const Cgm1Calibration calibration = testing::CalibratePig(model, static_path);
  const Skeleton& skeleton = calibration.rigid.skeleton;
  std::mt19937 rng(8);
  std::vector<double> worst(skeleton.segments.size(), 0.0);
  for (int p = 0; p < kPoses; ++p) {
    const SkeletonPose truth = RandomPose(rng, calibration.rigid);
    const TakeSolution solution =
        SolveTake(skeleton, OneFrame(skeleton, truth), Cgm1IkSolveOptions());
    ASSERT_TRUE(solution.frames[0].solved);
    for (size_t s = 0; s < skeleton.segments.size(); ++s) {
      const double e = JointErrorDeg(skeleton, static_cast<int>(s), truth.rotations[s],
                                     solution.poses[0].rotations[s]);
      worst[s] = std::max(worst[s], e);
      EXPECT_LT(e, kBarDeg) << skeleton.segments[s].name << " in pose " << p;
    }
  }
  for (size_t s = 0; s < skeleton.segments.size(); ++s)
    std::printf("  %-16s worst %.2e deg\n", skeleton.segments[s].name.c_str(), worst[s]);
}

TEST(Cgm1IkMinimum, FullBodyPosesComeBackWithinAHundredthOfADegree) { ExpectPosesComeBack("cgm1"); }

TEST(Cgm1IkMinimum, LowerBodyPosesComeBackWithinAHundredthOfADegree) {
  ExpectPosesComeBack("cgm1-lower");
}

}  // namespace
}  // namespace hamilton
