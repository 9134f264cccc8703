#pragma once
// IK mode of a calibrated model: the rigid skeleton of the static pose
// (solve/cgm1_rigid_skeleton.h) fitted to every frame by the quaternion IK (solve/solve_take.h),
// then the model's angles from the fitted segments' anatomical frames and the joint centres from
// their origins. Unlike direct kinematics, segment shapes are those of the static trial:
// soft-tissue motion of the markers becomes marker residual instead of frame motion.

#include "core/trajectories.h"
#include "solve/cgm1_direct.h"
#include "solve/cgm1_rigid_skeleton.h"
#include "solve/solve_take.h"
#include "solve/take_solver.h"

namespace hamilton {

struct Cgm1IkResult {
  Cgm1Kinematics kinematics;
  SolveSummary ik;  // marker residuals, iterations, timing
};

// The IK's options for a calibrated rigid skeleton. Every rigid segment of such a skeleton carries
// two or more markers besides its joint, so nothing is left to the rest prior (IkOptions), whose
// pull toward the static pose only biases what the markers determine: noise free, it held the feet
// of random poses up to 1 degree off. The frames that start from a guess rather than a prediction
// (the first, the first after a gap) are refined until the prior toward their warm start has
// moved onto the solution: each refinement shrinks that bias by a factor of s^2 / (s^2 + n L^2),
// which for the feet (heel a few centimetres off the ankle-toe line) is near one, so it takes
// about a hundred (measured on random poses: 0.13 degrees left after 30, 1e-6 after 100), each
// of one or two iterations once converged.
SolveOptions Cgm1IkSolveOptions();

// The model's joint limits ([segment.limits]) on the rigid skeleton's segments: on the rotation
// from the parent's anatomical frame to the segment's, as they are fixed in their rigid segments.
std::vector<IkJointLimit> Cgm1JointLimits(const Model& model, const Cgm1RigidSkeleton& rigid);

// Labels are matched without their subject prefix. Frames the model builds from a direction and
// another segment's axis (Plug-in Gait's foot and forearm) are rebuilt the model's way from the
// fitted points: their twist about that direction, which no marker fixes, follows the other
// segment as in Plug-in Gait (a two-degree-of-freedom ankle), instead of the IK's priors.
// The model's joint limits are applied unless options.ik.joint_limits already holds some.
Cgm1IkResult SolveCgm1Ik(const Model& model, const Cgm1Subject& subject,
                         const Cgm1RigidSkeleton& rigid, const MarkerTrajectories& trajectories,
                         const SolveOptions& options = Cgm1IkSolveOptions());

// IK mode fed a take a chunk of frames at a time (docs/streaming.md): TakeSolver (the warm start
// carried across chunks) and the angles' wrapping toward the previous solved frame's. Fed a take
// in any chunks, it gives SolveCgm1Ik's angles and points, bit for bit. A chunk's kinematics
// come out once their poses are final: the frames before the first solvable one are held until
// it comes, so Solve() may return fewer frames than it was given (and Finish() the rest). The
// model, subject and rigid skeleton must outlive it.
class Cgm1IkStream {
 public:
  // `labels`: the take's columns; `progression`: the take's (ProgressionFinder over a first pass).
  Cgm1IkStream(const Model& model, const Cgm1Subject& subject, const Cgm1RigidSkeleton& rigid,
               const std::vector<std::string>& labels, const ProgressionFrame& progression,
               const SolveOptions& options = Cgm1IkSolveOptions());
  // The kinematics of the take's next frames whose poses are final (numbered from 0 in the
  // result, in take order after those returned before); summary.frames: their count.
  Cgm1Kinematics Solve(const MarkerTrajectories& chunk);
  // The frames still held, and the IK's summary (SolveSummary::iterations left empty).
  Cgm1Kinematics Finish(SolveSummary* summary);

 private:
  Cgm1Kinematics Kinematics(const std::vector<SkeletonPose>& poses,
                            const std::vector<IkFrameSummary>& frames);

  const Model& model_;
  const Cgm1Subject& subject_;
  const Cgm1RigidSkeleton& rigid_;
  ProgressionFrame progression_;
  std::vector<int> centres_;
  TakeSolver solver_;
  std::vector<Eigen::Vector3d> previous_;
};

}  // namespace hamilton
