#include "solve/bvh_export.h"

#include <random>

#include <gtest/gtest.h>

#include "core/io/bvh.h"
#include "tests/solve/solve_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

TEST(BvhFromWorld, MapsZUpToYUp) {
  const Eigen::Quaterniond r = BvhFromWorld();
  EXPECT_MATRIX_NEAR(r * Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 0, 0), 1e-15);
  EXPECT_MATRIX_NEAR(r * Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 1, 0), 1e-15);   // up
  EXPECT_MATRIX_NEAR(r * Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, -1), 1e-15);  // -Z
}

TEST(MakeBvhMotion, HierarchyHasChannelsAndEndSites) {
  const Skeleton skeleton = testing::TestSkeleton();
  const BvhMotion motion = MakeBvhMotion(skeleton, {SkeletonPose::Rest(skeleton)}, 120.0);
  EXPECT_DOUBLE_EQ(motion.frame_time_s, 1.0 / 120.0);
  const std::vector<int> joint_of = BvhJointOfSegment(skeleton);
  int end_sites = 0;
  for (size_t j = 0; j < motion.joints.size(); ++j) {
    const BvhJoint& joint = motion.joints[j];
    EXPECT_LT(joint.parent, static_cast<int>(j));
    if (joint.end_site) {
      ++end_sites;
      EXPECT_TRUE(joint.channels.empty());
      continue;
    }
    const int s = *skeleton.FindSegment(joint.name);
    EXPECT_EQ(joint_of[s], static_cast<int>(j));
    using C = BvhChannel;
    if (s == 0) {
      EXPECT_EQ(joint.channels, (std::vector<C>{C::kXposition, C::kYposition, C::kZposition,
                                                C::kZrotation, C::kYrotation, C::kXrotation}));
    } else {
      EXPECT_EQ(joint.channels, (std::vector<C>{C::kZrotation, C::kYrotation, C::kXrotation}));
      EXPECT_EQ(motion.joints[joint.parent].name,
                skeleton.segments[skeleton.segments[s].parent].name);
    }
  }
  EXPECT_EQ(end_sites, 5);  // head_top, hand_l, hand_r_fingers, foot_l, foot_r
}

// BVH forward kinematics equals Hamilton's, in centimetres and Y up, before and after the file.
TEST(MakeBvhMotion, JointPositionsMatchTheSkeletonThroughTheFile) {
  const Skeleton skeleton = testing::TestSkeleton();
  std::mt19937 rng(51);
  std::vector<SkeletonPose> poses;
  for (int f = 0; f < 5; ++f) poses.push_back(testing::RandomPose(skeleton, rng, 1.5));
  const BvhMotion motion = MakeBvhMotion(skeleton, poses, 240.0);
  const std::filesystem::path path = testing::TempDir() / "motion.bvh";
  WriteBvh(path, motion, 9);
  const BvhMotion read = ReadBvh(path);
  ASSERT_EQ(read.joints.size(), motion.joints.size());
  ASSERT_EQ(read.num_frames(), 5);
  EXPECT_NEAR(read.frame_time_s, 1.0 / 240.0, 1e-9);
  const std::vector<int> joint_of = BvhJointOfSegment(skeleton);
  const Eigen::Quaterniond world_from_bvh = BvhFromWorld().conjugate();
  for (int f = 0; f < 5; ++f) {
    const std::vector<Rigid3d> fk = ForwardKinematics(skeleton, poses[f]);
    for (const BvhMotion* m : {&motion, &read}) {
      const std::vector<Eigen::Vector3d> bvh = BvhJointPositions(*m, f);
      for (size_t s = 0; s < skeleton.segments.size(); ++s) {
        const Eigen::Vector3d in_world = world_from_bvh * (bvh[joint_of[s]] / 100.0);
        const double size = std::max(1.0, fk[s].translation.norm());
        EXPECT_LT((in_world - fk[s].translation).norm() / size, 1e-6)
            << skeleton.segments[s].name << " frame " << f;
      }
    }
  }
}

TEST(MakeBvhMotion, RejectsBadArguments) {
  const Skeleton skeleton = testing::TestSkeleton();
  EXPECT_THROW(MakeBvhMotion(skeleton, {}, 0.0), std::invalid_argument);
  BvhExportOptions options;
  options.units_per_metre = -1.0;
  EXPECT_THROW(MakeBvhMotion(skeleton, {}, 100.0, options), std::invalid_argument);
  SkeletonPose bad;
  EXPECT_THROW(MakeBvhMotion(skeleton, {bad}, 100.0), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
