#include "synthetic/motion.h"

#include <cmath>

#include "core/error.h"
#include "core/rotation/interpolation.h"

namespace hamilton {

namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Quaterniond Rx(double a) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()));
}
Eigen::Quaterniond Ry(double a) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()));
}
Eigen::Quaterniond Rz(double a) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
}

// A periodic Gaussian bump of width w centred at c, on the gait cycle p in [0, 1).
double Bump(double p, double c, double w) {
  double d = p - c;
  d -= std::round(d);
  return std::exp(-0.5 * d * d / (w * w));
}

// Sagittal joint angles of one leg over the gait cycle (p = 0 at heel strike), radians; shapes
// after the normal gait curves of Perry & Burnfield (hip 30..-10 degrees, knee 5..60, ankle
// +10..-15, toes up to 20 at push-off).
struct LegAngles {
  double hip_flexion, hip_adduction, hip_rotation, knee_flexion, ankle_dorsiflexion, toe_extension;
};

LegAngles LegAt(double p) {
  LegAngles a;
  a.hip_flexion = (10.0 + 20.0 * std::cos(2.0 * M_PI * (p - 0.05))) * kDeg;
  a.hip_adduction = (5.0 * Bump(p, 0.15, 0.12) - 2.0) * kDeg;
  a.hip_rotation = 3.0 * std::sin(2.0 * M_PI * p) * kDeg;
  a.knee_flexion = (4.0 + 15.0 * Bump(p, 0.15, 0.07) + 56.0 * Bump(p, 0.72, 0.11)) * kDeg;
  a.ankle_dorsiflexion = (-5.0 * Bump(p, 0.05, 0.04) + 10.0 * Bump(p, 0.42, 0.12) -
                          20.0 * Bump(p, 0.62, 0.06) + 3.0 * Bump(p, 0.85, 0.1)) *
                         kDeg;
  a.toe_extension = 20.0 * Bump(p, 0.55, 0.06) * kDeg;
  return a;
}

// The integral of Smoothstep from 0 to x (x >= 0).
double SmoothstepIntegral(double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 0.5 + (x - 1.0);
  return x * x * x - 0.5 * x * x * x * x;
}

int SegmentIndex(const Skeleton& skeleton, const std::string& name) {
  const std::optional<int> index = skeleton.FindSegment(name);
  CheckArgument(index.has_value(), "GenerateWalk: the skeleton has no segment '" + name + "'");
  return *index;
}

}  // namespace

// -tau log sum exp(-z / tau), computed about the minimum for stability.
double SoleHeight(const Humanoid& humanoid, const SkeletonPose& pose) {
  const std::vector<Rigid3d> world_from_segment = ForwardKinematics(humanoid.skeleton, pose);
  constexpr double kTau = 0.002;
  double min_z = 1e9;
  std::vector<double> z;
  for (const auto& [segment, point] : humanoid.contact_points) {
    z.push_back((world_from_segment[segment] * point).z());
    min_z = std::min(min_z, z.back());
  }
  double sum = 0.0;
  for (double zi : z) sum += std::exp(-(zi - min_z) / kTau);
  return min_z - kTau * std::log(sum);
}

double Smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

std::string WalkOptions::Check() const {
  if (!(tpose_s >= 0.0)) return "tpose_s must not be negative";
  if (!(blend_s > 0.0)) return "blend_s must be positive";
  if (!(stride_hz > 0.0 && stride_hz < 3.0)) return "stride_hz must be in (0, 3)";
  if (!(stride_length_m >= 0.0 && stride_length_m < 3.0))
    return "stride_length_m must be in [0, 3)";
  if (!(path_radius_m >= 0.0)) return "path_radius_m must not be negative";
  if (!path_center_xy.allFinite()) return "path_center_xy must be finite";
  if (!(arm_down_deg >= 0.0 && arm_down_deg <= 90.0)) return "arm_down_deg must be in [0, 90]";
  if (!(std::abs(arm_swing_deg) <= 60.0)) return "arm_swing_deg must be within +-60";
  if (!(elbow_flexion_deg >= 10.0 && elbow_flexion_deg <= 120.0))
    return "elbow_flexion_deg must be in [10, 120]";
  if (!(std::abs(pelvis_rotation_deg) <= 20.0 && std::abs(trunk_rotation_deg) <= 30.0))
    return "pelvis_rotation_deg must be within +-20 and trunk_rotation_deg within +-30";
  return "";
}

Eigen::Vector2d WalkStartXy(const WalkOptions& options) {
  if (options.path_radius_m > 0.0)
    return options.path_center_xy + Eigen::Vector2d(options.path_radius_m, 0.0);
  return options.path_center_xy - Eigen::Vector2d(0.0, options.line_back_m);
}

std::vector<SkeletonPose> GenerateWalk(const Humanoid& humanoid, const WalkOptions& options,
                                       double rate_hz, int num_frames) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "WalkOptions: " + problem);
  CheckArgument(rate_hz > 0.0 && num_frames >= 0,
                "GenerateWalk: need rate_hz > 0, num_frames >= 0");
  const Skeleton& skeleton = humanoid.skeleton;
  const int pelvis = SegmentIndex(skeleton, "pelvis");
  const int spine_lower = SegmentIndex(skeleton, "spine_lower");
  const int spine_upper = SegmentIndex(skeleton, "spine_upper");
  const int thorax = SegmentIndex(skeleton, "thorax");
  const int neck = SegmentIndex(skeleton, "neck");
  const int head = SegmentIndex(skeleton, "head");
  const SkeletonPose rest = SkeletonPose::Rest(skeleton);
  const double rest_sole = SoleHeight(humanoid, rest);
  const Eigen::Vector2d start = WalkStartXy(options);
  const double root_height = rest.root_translation.z();

  std::vector<SkeletonPose> poses;
  poses.reserve(num_frames);
  for (int frame = 0; frame < num_frames; ++frame) {
    const double t = frame / rate_hz;
    const double x = (t - options.tpose_s) / options.blend_s;
    const double w = Smoothstep(x);
    SkeletonPose pose = rest;
    pose.root_translation = Eigen::Vector3d(start.x(), start.y(), root_height);
    if (w <= 0.0) {
      pose.root_translation = rest.root_translation;
      poses.push_back(pose);
      continue;
    }
    // Gait progress: the cadence ramps up with w, so phase and distance are its integral.
    const double walk_time = options.blend_s * SmoothstepIntegral(x);
    const double phase = options.stride_hz * walk_time;       // strides
    const double distance = options.stride_length_m * phase;  // metres along the path
    const double cycle = 2.0 * M_PI * phase;
    double heading = 0.0;  // yaw of the walking direction from +Y, radians
    Eigen::Vector2d xy;
    if (options.path_radius_m > 0.0) {
      heading = distance / options.path_radius_m;
      xy = options.path_center_xy +
           options.path_radius_m * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    } else {
      xy = start + Eigen::Vector2d(0.0, distance);
    }
    // The gait itself, in the body frame, scaled in by w (slerp from the identity).
    auto blend = [w](const Eigen::Quaterniond& q) {
      return Slerp(Eigen::Quaterniond::Identity(), q, w);
    };
    const double pelvis_yaw = options.pelvis_rotation_deg * kDeg * std::sin(cycle);
    const Eigen::Quaterniond pelvis_local = Rz(pelvis_yaw) *
                                            Ry(3.0 * kDeg * std::sin(2.0 * cycle)) *
                                            Rx(-2.0 * kDeg + 1.5 * kDeg * std::sin(2.0 * cycle));
    pose.rotations[pelvis] = (Rz(heading) * blend(pelvis_local)).normalized();
    // Thorax counter-rotation, shared by the three spine joints; the neck keeps the head facing
    // the walking direction. Small forward lean in the lumbar spine.
    const double trunk_yaw =
        -(options.pelvis_rotation_deg + options.trunk_rotation_deg) * kDeg * std::sin(cycle) / 3.0;
    const double bend = 1.5 * kDeg * std::sin(2.0 * cycle + 0.5);
    pose.rotations[spine_lower] = blend(Rz(trunk_yaw) * Ry(-bend) * Rx(4.0 * kDeg));
    pose.rotations[spine_upper] = blend(Rz(trunk_yaw) * Ry(-bend));
    pose.rotations[thorax] = blend(Rz(trunk_yaw) * Rx(-1.0 * kDeg));
    pose.rotations[neck] = blend(Rz(options.trunk_rotation_deg * kDeg * std::sin(cycle) * 0.5) *
                                 Rx(-3.0 * kDeg + 2.0 * kDeg * std::sin(2.0 * cycle)));
    pose.rotations[head] = blend(Rz(options.trunk_rotation_deg * kDeg * std::sin(cycle) * 0.3) *
                                 Rx(2.0 * kDeg * std::sin(cycle)));

    for (int side = 0; side < 2; ++side) {
      const std::string suffix = side == 0 ? "_l" : "_r";
      const double sign = side == 0 ? 1.0 : -1.0;  // mirrors y and z rotations to the right side
      const double leg_phase = phase + (side == 0 ? 0.0 : 0.5);
      const double p = leg_phase - std::floor(leg_phase);
      const LegAngles leg = LegAt(p);
      pose.rotations[SegmentIndex(skeleton, "thigh" + suffix)] =
          blend(Rz(sign * -leg.hip_rotation) * Rx(leg.hip_flexion) * Ry(sign * -leg.hip_adduction));
      pose.rotations[SegmentIndex(skeleton, "shank" + suffix)] = blend(Rx(-leg.knee_flexion));
      pose.rotations[SegmentIndex(skeleton, "foot" + suffix)] = blend(Rx(leg.ankle_dorsiflexion));
      pose.rotations[SegmentIndex(skeleton, "toes" + suffix)] = blend(Rx(leg.toe_extension));
      // The arm swings with the opposite leg: forward when that leg's hip flexes.
      const double opposite = 2.0 * M_PI * (leg_phase + 0.5);
      const double swing = options.arm_swing_deg * kDeg * std::cos(opposite - 0.3) + 3.0 * kDeg;
      const double elbow = (options.elbow_flexion_deg + 10.0 * std::cos(opposite - 0.6)) * kDeg;
      pose.rotations[SegmentIndex(skeleton, "clavicle" + suffix)] =
          blend(Rz(sign * 3.0 * kDeg * std::cos(opposite)) * Ry(sign * 2.0 * kDeg));
      pose.rotations[SegmentIndex(skeleton, "upperarm" + suffix)] =
          blend(Rx(swing) * Ry(-sign * options.arm_down_deg * kDeg) * Rx(-sign * 5.0 * kDeg));
      pose.rotations[SegmentIndex(skeleton, "forearm" + suffix)] = blend(Rz(-sign * elbow));
      pose.rotations[SegmentIndex(skeleton, "hand" + suffix)] =
          blend(Rz(-sign * 5.0 * kDeg * std::cos(opposite)) * Ry(-sign * 10.0 * kDeg));
    }
    // The root: along the path, blended in with w (the path starts at the rest position).
    pose.root_translation = Eigen::Vector3d(xy.x(), xy.y(), root_height);
    if (options.floor_contact) pose.root_translation.z() -= SoleHeight(humanoid, pose) - rest_sole;
    poses.push_back(pose);
  }
  EnforceHemisphereContinuity(&poses);
  return poses;
}

void EnforceHemisphereContinuity(std::vector<SkeletonPose>* poses) {
  for (size_t f = 1; f < poses->size(); ++f) {
    std::vector<Eigen::Quaterniond>& now = (*poses)[f].rotations;
    const std::vector<Eigen::Quaterniond>& before = (*poses)[f - 1].rotations;
    for (size_t j = 0; j < now.size() && j < before.size(); ++j)
      if (now[j].dot(before[j]) < 0.0) now[j].coeffs() = -now[j].coeffs();
  }
}

}  // namespace hamilton
