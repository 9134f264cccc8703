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

namespace hamilton {

struct Cgm1IkResult {
  Cgm1Kinematics kinematics;
  SolveSummary ik;  // marker residuals, iterations, timing
};

// Labels are matched without their subject prefix. Frames the model builds from a direction and
// another segment's axis (Plug-in Gait's foot and forearm) are rebuilt the model's way from the
// fitted points: their twist about that direction, which no marker fixes, follows the other
// segment as in Plug-in Gait (a two-degree-of-freedom ankle), instead of the IK's priors.
Cgm1IkResult SolveCgm1Ik(const Model& model, const Cgm1Subject& subject,
                         const Cgm1RigidSkeleton& rigid, const MarkerTrajectories& trajectories,
                         const SolveOptions& options = {});

}  // namespace hamilton
