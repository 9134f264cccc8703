#pragma once
// The synthetic functional take: the range-of-motion trial a lab records after the static trial
// so that calibration finds the hip and knee centres where the bones turn (SCoRE,
// solve/functional_centres.h). The usual clinical protocol, one leg after the other, standing on
// the other: a star-arc of the hip (out along five directions from flexion through abduction to
// extension and back, `hip_arc_deg` each), a circumduction (the leg around a cone of
// `circumduction_deg`), then the knee flexed and extended (`knee_flexion_deg`, twice, with a
// little tibial rotation as a real knee has). The arms stay in the T-pose; the body sways as in
// the static take (synthetic/static_take.h), so the pelvis is never still.
//
// Joint conventions are the humanoid's (synthetic/humanoid.h): hip flexion +x, left abduction +y
// (the right's -y), knee flexion -x.

#include <string>
#include <vector>

#include "core/skeleton.h"

namespace hamilton {

struct FunctionalTakeOptions {
  bool enabled = false;             // `hamilton synth --functional`
  std::string take = "functional";  // the take's folder (session.toml [subject].functional)
  double still_s = 0.25;            // standing in the T-pose at the start and between the legs
  double hip_arc_deg = 30.0;        // each star-arc's amplitude
  double arc_s = 0.4;               // one arc, out and back
  double circumduction_deg = 25.0;  // the cone's half-angle
  double circumduction_s = 1.0;
  double knee_flexion_deg = 70.0;
  double knee_rotation_deg = 5.0;  // tibial internal rotation at full flexion
  double knee_s = 0.6;             // one flexion, down and up
  int knee_repeats = 2;
  double sway_m = 0.004;  // the body's sway (as the static take's)
  double sway_deg = 0.4;

  // Seconds of the take: still_s + per leg (5 arcs, a circumduction, the knee) + still_s.
  double DurationS() const;
  // Empty when valid, else what is wrong.
  std::string Check() const;
};

// One pose per frame (round(DurationS() * rate_hz) frames) about SkeletonPose::Rest(skeleton),
// left leg first. Throws std::invalid_argument for invalid options or a skeleton without the
// humanoid's thigh_l, shank_l, thigh_r, shank_r.
std::vector<SkeletonPose> FunctionalPoses(const Skeleton& skeleton,
                                          const FunctionalTakeOptions& options, double rate_hz);

}  // namespace hamilton
