#pragma once
// Motions for synthetic sessions: a T-pose, then procedural walking with arm swing and trunk
// rotation. Every motion is a vector of SkeletonPose, one per frame of the capture take, for the
// humanoid of synthetic/humanoid.h; the first frames are exactly the rest pose (as real sessions
// start with the subject in a T-pose). BVH-driven motions: synthetic/bvh_motion.h.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/skeleton.h"
#include "synthetic/humanoid.h"

namespace hamilton {

struct WalkOptions {
  double tpose_s = 0.25;         // seconds of exact rest pose at the start
  double blend_s = 0.5;          // seconds of smooth transition from the T-pose into walking
  double stride_hz = 0.9;        // strides (two steps) per second
  double stride_length_m = 1.3;  // metres per stride at full speed
  // The walk follows a circle of this radius (metres) about `path_center_xy`, counter-clockwise,
  // starting at path_center_xy + (radius, 0) facing +Y. Zero: a straight line along +Y starting at
  // path_center_xy - (0, line_back_m).
  double path_radius_m = 1.0;
  double line_back_m = 1.0;
  Eigen::Vector2d path_center_xy = Eigen::Vector2d::Zero();
  double arm_down_deg = 78.0;        // shoulder adduction from the T-pose into walking
  double arm_swing_deg = 18.0;       // amplitude of shoulder flexion/extension
  double elbow_flexion_deg = 20.0;   // mean elbow flexion (+-10 degrees with the swing)
  double pelvis_rotation_deg = 5.0;  // amplitude of pelvis yaw
  double trunk_rotation_deg = 8.0;   // amplitude of thorax counter-rotation relative to the pelvis
  // Keeps the lowest sole point on the floor (soft minimum, so that the root moves smoothly).
  bool floor_contact = true;

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

// The root's horizontal rest position (metres) where the walk starts.
Eigen::Vector2d WalkStartXy(const WalkOptions& options);

// num_frames poses at rate_hz (Hz) for `humanoid` (made by MakeHumanoid, whose root should stand at
// WalkStartXy(options)). Frames with time < tpose_s are exactly SkeletonPose::Rest. Throws
// std::invalid_argument for invalid options or a skeleton without the humanoid's segments.
std::vector<SkeletonPose> GenerateWalk(const Humanoid& humanoid, const WalkOptions& options,
                                       double rate_hz, int num_frames);

// Frames [first_frame, first_frame + num_frames) of the same walk (GenerateWalk is first_frame
// 0), so that a long take is generated a piece at a time. Each piece keeps its quaternions
// continuous within itself; across pieces the caller flips them (EnforceHemisphereContinuity).
std::vector<SkeletonPose> GenerateWalkFrames(const Humanoid& humanoid, const WalkOptions& options,
                                             double rate_hz, int first_frame, int num_frames);

// Flips quaternions so that each stays in the hemisphere of its predecessor (q_t . q_{t-1} >= 0).
void EnforceHemisphereContinuity(std::vector<SkeletonPose>* poses);

// A softened minimum (2 mm soft-min) of the heights of the humanoid's sole points in `pose`
// (metres): the floor-contact rule keeps it at its rest value, so the root moves smoothly.
double SoleHeight(const Humanoid& humanoid, const SkeletonPose& pose);

// Smoothstep 3x^2 - 2x^3 of x clamped to [0, 1].
double Smoothstep(double x);

}  // namespace hamilton
