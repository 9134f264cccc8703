#pragma once
// SCoRE, the symmetrical centre of rotation estimation (Ehrig et al. 2006, J Biomech 39:2798): the
// joint centre between two segments from their rigid motion over a functional trial. Each frame f
// gives the transforms world_from_parent_f and world_from_child_f (fitted to the segments' markers,
// core/rigid_fit.h); the centre sits at a fixed point c_p of the parent and c_c of the child, so
//   R_p,f c_p + t_p,f = R_c,f c_c + t_c,f  for every f,
// one linear least-squares problem [R_p,f  -R_c,f] [c_p; c_c] = t_c,f - t_p,f in six unknowns.
//
// Conditioning: rotation of the child relative to the parent about one axis only (a hinge, or a
// gait trial's hip, which mostly flexes) leaves the centre free along that axis; no rotation leaves
// it free altogether. What fixes the centre along the main axis of motion is rotation about a
// second axis, so the motion is measured by the principal ranges of the relative rotation (below)
// and the estimate refused when the second range is under ScoreOptions::min_second_range_deg.
//
// A hinge (a knee: ScoreHingeCentre) is the case where that second range is small by anatomy:
// the least-squares system is then (nearly) singular along one direction, the flexion axis (its
// null vector is the axis in both segments' frames, as SARA finds it, Ehrig et al. 2007, J Biomech
// 40:2150), and the motion fixes the centre only across the axis. Where along the axis is the
// model's to say: the point of the axis nearest a given point (the model's fallback centre).

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/rigid3.h"

namespace hamilton {

struct ScoreOptions {
  // Refuse when the relative rotation's second principal range (degrees, peak to peak) is below
  // this. Ehrig et al. (2006) and Camomilla et al. (2006, J Biomech 39:1096) found functional hip
  // centres within about a centimetre only with motion ranges of 20-30 degrees or more; below
  // 20 degrees soft-tissue artefact, which does not average out, moves the centre along the main
  // axis by several centimetres. (Measured on BTKData's FunctionalWalk, a walk: 21.1 and 17.7
  // degrees for the left and right hip; a walk is at the margin and no substitute for a star-arc.)
  double min_second_range_deg = 20.0;
  // Fewer frames (with both segments fitted) than this: refused.
  int min_frames = 20;
  // A hinge (ScoreHingeCentre): refused when the first principal range (degrees, peak to peak,
  // the flexion) is below this. With markers 5-20 cm from the axis and ~1 mm of noise, 30 degrees
  // of flexion fixes the axis's position within a millimetre or two over a few hundred frames.
  double min_hinge_range_deg = 30.0;

  std::string Check() const;  // empty when usable
};

struct ScoreSummary {
  bool ok = false;
  std::string message;                                         // why not, when !ok
  Eigen::Vector3d centre_in_parent = Eigen::Vector3d::Zero();  // metres, parent frame
  Eigen::Vector3d centre_in_child = Eigen::Vector3d::Zero();   // metres, child frame
  // RMS over the frames of |world_from_parent c_p - world_from_child c_c| (the two segments'
  // estimates of the centre disagree by this), millimetres.
  double residual_rms_mm = 0.0;
  // Principal ranges of the child's rotation relative to the parent, largest first: the peak to
  // peak extent, degrees, of the rotation vectors log(R_mean^T R_p,f^T R_c,f) along each principal
  // axis of their scatter.
  std::array<double, 3> range_deg{0.0, 0.0, 0.0};
  int frames = 0;
};

// world_from_parent[f] and world_from_child[f] are one frame's fitted transforms (same length).
// Returns !ok with a message when there are too few frames or the motion is too small (options).
// Throws std::invalid_argument when the sizes differ or options.Check() fails.
ScoreSummary ScoreJointCentre(const std::vector<Rigid3d>& world_from_parent,
                              const std::vector<Rigid3d>& world_from_child,
                              const ScoreOptions& options = {});

// A hinge's centre: SCoRE's system solved across the axis (the direction of its smallest singular
// value dropped) and the centre slid along the axis to the point nearest `near_in_parent`
// (parent frame, metres; the model's fallback centre). `axis_in_parent` gets the unit axis.
// Refused (!ok) with fewer than options.min_frames frames or a first range below
// options.min_hinge_range_deg; the second range is not asked for. Throws as ScoreJointCentre.
ScoreSummary ScoreHingeCentre(const std::vector<Rigid3d>& world_from_parent,
                              const std::vector<Rigid3d>& world_from_child,
                              const Eigen::Vector3d& near_in_parent,
                              const ScoreOptions& options = {},
                              Eigen::Vector3d* axis_in_parent = nullptr);

// The principal ranges (ScoreSummary::range_deg) of a set of rotations, degrees.
std::array<double, 3> PrincipalRotationRanges(const std::vector<Eigen::Quaterniond>& rotations);

}  // namespace hamilton
