#pragma once
// A synthetic humanoid: 22 segments (pelvis root, lower and upper spine, thorax, neck, head, and
// per side clavicle, upper arm, forearm, hand, thigh, shank, foot, toes) carrying the 39 markers of
// Vicon's full-body Plug-in Gait (plus, optionally, 6 medial and forefoot markers so that thighs,
// shanks and feet carry three markers each), and a body made of capsules that hides markers from
// cameras.
//
// The joint centres follow from the markers by the anatomical rules of synthetic/humanoid_anatomy.h
// (the rules of its model, solve/models/humanoid.toml).
//
// Rest pose (core/skeleton.h): a T-pose with the palms down, facing world +Y, left towards -X, Z
// up, every segment frame parallel to the world. Segment names: pelvis, spine_lower, spine_upper,
// thorax, neck, head, clavicle_l, upperarm_l, forearm_l, hand_l, thigh_l, shank_l, foot_l, toes_l
// and the same with _r. Joint axes at rest: x flexion (positive: hip flexion, knee extension,
// ankle dorsiflexion), y ab/adduction, z axial rotation.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/skeleton.h"

namespace hamilton {

struct HumanoidOptions {
  std::string name = "synthetic_subject";
  double scale = 1.0;  // scales every length; 1.0 is a subject about 1.78 m tall
  // Proportions: the arms' length from the shoulders and the legs' length from the floor, times
  // these (before `scale`); 1 is the nominal body of the model's template.
  double arm_factor = 1.0;
  double leg_factor = 1.0;
  // Adds LKNM/RKNM (medial knee, on the thigh), LMED/RMED (medial malleolus, on the shank) and
  // LMT5/RMT5 (fifth metatarsal head, on the foot) to Plug-in Gait's 39 markers.
  bool medial_markers = true;
  // The horizontal rest position of the body's centre line (the pelvis origin, the mean of the four
  // pelvis markers, lies 1 cm x scale behind it and 1.015 m x scale above the floor), metres.
  Eigen::Vector2d root_xy = Eigen::Vector2d::Zero();

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

// A capsule of the body: the points within radius_m of the segment from a to b (segment frame,
// metres). Markers sit outside every capsule at rest.
struct BodyCapsule {
  int segment = 0;
  Eigen::Vector3d a_in_segment = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_in_segment = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};

struct Humanoid {
  Skeleton skeleton;
  std::vector<BodyCapsule> capsules;
  // Points on the soles (segment index, point in segment frame): the lowest of them touches the
  // floor in procedural motions.
  std::vector<std::pair<int, Eigen::Vector3d>> contact_points;
};

// Throws std::invalid_argument when the options are invalid.
Humanoid MakeHumanoid(const HumanoidOptions& options = {});

// Distance (metres) from point p to the segment [a, b].
double PointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b);
// Smallest distance (metres) between the segments [p0, p1] and [q0, q1].
double SegmentSegmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

// The body's occlusion rule, the one of the capture take (synthetic/capture.cpp) and of its
// images (synthetic/render/capture_render.cpp): a marker is hidden from a camera when the line of
// sight from the camera centre to the marker centre passes within a capsule's radius of its axis.
// Markers sit outside every capsule (their own segment's included: they are mounted on the skin),
// so a marker's own capsule hides it only when the line of sight crosses that segment's body
// first, as for a marker on the far side of a limb.

// A body capsule in the world frame: the points within radius_m of the segment [a, b], metres.
struct WorldCapsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};

// humanoid.capsules in the world frame, in their order, given every segment's pose
// (ForwardKinematics(humanoid.skeleton, pose)).
std::vector<WorldCapsule> CapsulesInWorld(const Humanoid& humanoid,
                                          const std::vector<Rigid3d>& world_from_segment);

// True when the line of sight from `eye` to `point` (world frame) passes through a capsule of
// `body` (from CapsulesInWorld).
bool Occluded(const Eigen::Vector3d& eye, const Eigen::Vector3d& point,
              const std::vector<WorldCapsule>& body);

}  // namespace hamilton
