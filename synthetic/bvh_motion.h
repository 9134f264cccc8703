#pragma once
// Motions for the synthetic humanoid from BVH files with CMU-style joint names (Hips, LeftUpLeg or
// LeftHip, LeftLeg or LeftKnee, ...; see synthetic/bvh_motion.cpp for the full map), Y up.
//
// Axes: BVH files of this kind are Y up with the character facing +Z and its left towards +X. The
// humanoid faces +Y with its left towards -X, Z up, so a BVH vector (x, y, z) becomes (-x, z, y) in
// the world: a proper rotation (determinant +1), chosen so that facing and handedness both match.
//
// Rotations: the BVH rest pose (all channels zero) is not a T-pose. Each humanoid segment takes the
// world orientation of its BVH joint, corrected by the smallest rotation that turns the humanoid's
// rest bone direction onto the BVH's rest bone direction (e.g. the arms: from sideways to down), so
// that the BVH's own rest pose maps onto a pose with the same bone directions. Segments without a
// BVH joint keep their parent's orientation (identity local rotation).
//
// Time: the file is resampled to the session rate (slerp of the world orientations, linear root
// translation). The motion starts with tpose_s of exact rest pose and blends (slerp) into the
// file's first frame over blend_s; the root translation is the file's (scaled from its units to
// metres by unit_m, by default the ratio of the humanoid's hip height to the file's), moved so that
// the file's mean horizontal position lies at volume_center_xy; its height keeps the soles on the
// floor (floor_contact).

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/io/bvh.h"
#include "core/skeleton.h"
#include "synthetic/humanoid.h"

namespace hamilton {

struct BvhMotionOptions {
  double tpose_s = 0.25;  // seconds of rest pose before the file's motion
  double blend_s = 0.5;   // seconds of transition from the rest pose into the file's first frame
  Eigen::Vector2d volume_center_xy = Eigen::Vector2d::Zero();  // where the walk is centred, metres
  double start_s = 0.0;  // seconds of the file skipped at its start
  // Metres per file unit for the root translation; 0: the humanoid's hip height over the file's
  // (keeps the stride in proportion to the humanoid's legs; CMU files are 1/17.72 m per unit).
  double unit_m = 0.0;
  // Keeps the lowest sole point on the floor (as the procedural walk does); false: the root height
  // is the file's, scaled.
  bool floor_contact = true;

  std::string Check() const;
};

// num_frames poses at rate_hz for the humanoid of MakeHumanoid. Frames past the end of the file
// hold its last frame. Throws InputError when the file lacks the joints the map needs.
std::vector<SkeletonPose> MotionFromBvh(const BvhMotion& bvh, const std::string& file_name,
                                        const Humanoid& humanoid, const BvhMotionOptions& options,
                                        double rate_hz, int num_frames);

// ReadBvh, then MotionFromBvh.
std::vector<SkeletonPose> MotionFromBvhFile(const std::filesystem::path& path,
                                            const Humanoid& humanoid,
                                            const BvhMotionOptions& options, double rate_hz,
                                            int num_frames);

}  // namespace hamilton
