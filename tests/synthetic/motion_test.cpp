#include "synthetic/motion.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/bvh.h"
#include "synthetic/bvh_motion.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

double AngleDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return 2.0 * std::acos(std::min(1.0, std::abs(a.dot(b)))) * 180.0 / M_PI;
}

// Checks that hold for every motion of the humanoid; prints what it measured.
void ExpectPlausible(const Humanoid& humanoid, const std::vector<SkeletonPose>& poses,
                     double rate_hz, double tpose_s, double max_speed_m_s = 8.0) {
  const Skeleton& skeleton = humanoid.skeleton;
  const SkeletonPose rest = SkeletonPose::Rest(skeleton);
  double min_sole = 1e9, max_sole = -1e9, min_head = 1e9, max_speed = 0.0, min_apart = 1e9;
  double max_step_deg = 0.0;
  std::string closest, fastest;
  std::vector<Eigen::Vector3d> previous;
  for (size_t f = 0; f < poses.size(); ++f) {
    const SkeletonPose& pose = poses[f];
    ASSERT_EQ(pose.rotations.size(), skeleton.segments.size());
    for (size_t s = 0; s < pose.rotations.size(); ++s) {
      EXPECT_NEAR(pose.rotations[s].norm(), 1.0, 1e-9);
      if (f > 0) {
        EXPECT_GE(pose.rotations[s].dot(poses[f - 1].rotations[s]), 0.0) << "hemisphere";
        max_step_deg =
            std::max(max_step_deg, AngleDeg(pose.rotations[s], poses[f - 1].rotations[s]));
      }
    }
    if (f / rate_hz < tpose_s - 1e-9) {
      // T-pose frames are exactly the rest pose.
      EXPECT_EQ(pose.root_translation, rest.root_translation) << "frame " << f;
      for (size_t s = 0; s < pose.rotations.size(); ++s)
        EXPECT_EQ(pose.rotations[s].coeffs(), Eigen::Quaterniond::Identity().coeffs());
    }
    const std::vector<Rigid3d> frames = ForwardKinematics(skeleton, pose);
    double sole = 1e9;
    for (const auto& [segment, point] : humanoid.contact_points)
      sole = std::min(sole, (frames[segment] * point).z());
    min_sole = std::min(min_sole, sole);
    max_sole = std::max(max_sole, sole);
    const std::vector<Eigen::Vector3d> markers = MarkerPositions(skeleton, pose);
    min_head = std::min(min_head, markers[*skeleton.FindMarker("LFHD")].z());
    for (size_t i = 0; i < markers.size(); ++i) {
      if (!previous.empty() && (markers[i] - previous[i]).norm() * rate_hz > max_speed) {
        max_speed = (markers[i] - previous[i]).norm() * rate_hz;
        fastest = skeleton.markers[i].name + " at frame " + std::to_string(f);
      }
      for (size_t j = i + 1; j < markers.size(); ++j) {
        if (skeleton.markers[i].segment == skeleton.markers[j].segment) continue;
        const double d = (markers[i] - markers[j]).norm();
        if (d < min_apart) {
          min_apart = d;
          closest = skeleton.markers[i].name + "-" + skeleton.markers[j].name + " at frame " +
                    std::to_string(f);
        }
      }
    }
    previous = markers;
  }
  std::printf(
      "soles %.3f..%.3f m, head marker >= %.3f m, max marker speed %.2f m/s (%s), max "
      "joint step %.2f deg/frame, closest markers of different segments %.3f m (%s)\n",
      min_sole, max_sole, min_head, max_speed, fastest.c_str(), max_step_deg, min_apart,
      closest.c_str());
  EXPECT_GT(min_sole, -0.02);  // feet do not sink into the floor
  EXPECT_LT(max_sole, 0.03);   // and one of them is always near it (no flying)
  EXPECT_GT(min_head, 1.5);
  EXPECT_LT(max_speed, max_speed_m_s);  // hands and feet of a walk stay below ~8 m/s
  EXPECT_GT(min_apart, 0.03);
}

TEST(SyntheticMotion, WalkStartsInTheRestPoseAndStaysPlausible) {
  const WalkOptions options;
  HumanoidOptions humanoid_options;
  humanoid_options.root_xy = WalkStartXy(options);
  const Humanoid humanoid = MakeHumanoid(humanoid_options);
  const double rate = 240.0;
  const std::vector<SkeletonPose> poses = GenerateWalk(humanoid, options, rate, 960);
  ASSERT_EQ(poses.size(), 960u);
  ExpectPlausible(humanoid, poses, rate, options.tpose_s);
  // The subject walks along the circle: after 4 s it has covered ~4 m at ~1.2 m/s, and stays
  // within the circle's radius + 0.2 m of the centre.
  double travelled = 0.0, max_r = 0.0;
  for (size_t f = 1; f < poses.size(); ++f) {
    travelled += (poses[f].root_translation - poses[f - 1].root_translation).head<2>().norm();
    max_r = std::max(max_r, poses[f].root_translation.head<2>().norm());
  }
  std::printf("walked %.2f m, max distance from the centre %.2f m\n", travelled, max_r);
  EXPECT_GT(travelled, 3.0);
  EXPECT_LT(max_r, options.path_radius_m + 0.2);
  // Knees flex up to ~60 degrees while walking and never hyperextend.
  const int knee = *humanoid.skeleton.FindSegment("shank_l");
  double max_knee = 0.0;
  for (const SkeletonPose& pose : poses) {
    const Eigen::AngleAxisd aa(pose.rotations[knee]);
    max_knee = std::max(max_knee, aa.angle() * 180.0 / M_PI);
    EXPECT_LE((pose.rotations[knee] * -Eigen::Vector3d::UnitZ()).y(), 1e-9);  // shank swings back
  }
  EXPECT_GT(max_knee, 50.0);
  EXPECT_LT(max_knee, 70.0);
}

TEST(SyntheticMotion, StraightLine) {
  WalkOptions options;
  options.path_radius_m = 0.0;
  HumanoidOptions humanoid_options;
  humanoid_options.root_xy = WalkStartXy(options);
  const Humanoid humanoid = MakeHumanoid(humanoid_options);
  const std::vector<SkeletonPose> poses = GenerateWalk(humanoid, options, 120.0, 240);
  EXPECT_NEAR(poses.back().root_translation.x(), 0.0, 0.05);
  EXPECT_GT(poses.back().root_translation.y(), poses.front().root_translation.y() + 1.0);
}

// A piece of the walk is the same frames of the whole walk (up to the quaternions' sign, which
// each piece keeps continuous within itself), so a long take can be generated piece by piece.
TEST(SyntheticMotion, WalkFramesArePiecesOfTheWalk) {
  const WalkOptions options;
  HumanoidOptions humanoid_options;
  humanoid_options.root_xy = WalkStartXy(options);
  const Humanoid humanoid = MakeHumanoid(humanoid_options);
  const std::vector<SkeletonPose> whole = GenerateWalk(humanoid, options, 120.0, 300);
  const std::vector<SkeletonPose> piece = GenerateWalkFrames(humanoid, options, 120.0, 170, 130);
  ASSERT_EQ(piece.size(), 130u);
  for (size_t f = 0; f < piece.size(); ++f) {
    EXPECT_EQ(piece[f].root_translation, whole[170 + f].root_translation) << f;
    for (size_t s = 0; s < piece[f].rotations.size(); ++s)
      EXPECT_NEAR(std::abs(piece[f].rotations[s].dot(whole[170 + f].rotations[s])), 1.0, 1e-12);
  }
}

TEST(SyntheticMotion, OptionsAreChecked) {
  WalkOptions options;
  EXPECT_EQ(options.Check(), "");
  options.stride_hz = -1.0;
  EXPECT_NE(options.Check(), "");
  EXPECT_THROW(GenerateWalk(MakeHumanoid(), options, 120.0, 10), std::invalid_argument);
}

TEST(SyntheticMotion, BvhDrivesTheHumanoid) {
  HAMILTON_REQUIRE_SHARED(path, "bvh/131_01.bvh");
  const Humanoid humanoid = MakeHumanoid();
  BvhMotionOptions options;
  options.start_s = 4.3;  // 131_01 "start walk stop": the walk is at about 4.2 - 6.7 s
  const double rate = 240.0;
  const std::vector<SkeletonPose> poses = MotionFromBvhFile(path, humanoid, options, rate, 600);
  ASSERT_EQ(poses.size(), 600u);
  Humanoid placed = humanoid;
  placed.skeleton.segments[0].offset_in_parent = poses.front().root_translation;
  // 131_01 is "Michael Jackson styled": its walk ends in a kick with the foot at ~10 m/s.
  ExpectPlausible(placed, poses, rate, options.tpose_s, 12.0);
  // Walking forwards: the feet point where the subject goes (the axis conversion keeps the
  // facing), and the walk is centred on the volume.
  const Skeleton& skeleton = placed.skeleton;
  const int toe = *skeleton.FindMarker("LTOE"), heel = *skeleton.FindMarker("LHEE");
  const Eigen::Vector2d travel =
      (poses.back().root_translation - poses[poses.size() / 2].root_translation).head<2>();
  std::printf("BVH: travelled %.2f m in the last %.1f s\n", travel.norm(), poses.size() / 2 / rate);
  EXPECT_GT(travel.norm(), 0.8);
  double forward = 0.0;
  for (size_t f = poses.size() / 2; f < poses.size(); ++f) {
    const std::vector<Eigen::Vector3d> m = MarkerPositions(skeleton, poses[f]);
    forward += (m[toe] - m[heel]).head<2>().normalized().dot(travel.normalized());
  }
  EXPECT_GT(forward / (poses.size() / 2), 0.8);
  double mean_x = 0.0, mean_y = 0.0;
  for (const SkeletonPose& pose : poses) {
    mean_x += pose.root_translation.x() / poses.size();
    mean_y += pose.root_translation.y() / poses.size();
  }
  EXPECT_LT(std::hypot(mean_x, mean_y), 0.6);
}

TEST(SyntheticMotion, BvhWithoutHipsIsAnInputError) {
  BvhMotion bvh;
  BvhJoint joint;
  joint.name = "Root";
  bvh.joints.push_back(joint);
  bvh.frame_time_s = 1.0 / 120;
  bvh.rotations.assign(2, {Eigen::Quaterniond::Identity()});
  bvh.translations.assign(2, {Eigen::Vector3d::Zero()});
  EXPECT_THROW(MotionFromBvh(bvh, "x.bvh", MakeHumanoid(), {}, 120.0, 10), InputError);
}

}  // namespace
}  // namespace hamilton
