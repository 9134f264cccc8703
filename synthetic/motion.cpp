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

namespace {

// The joint rotation `q` faded in by w in [0, 1] (slerp from the identity).
Eigen::Quaterniond Blend(double w, const Eigen::Quaterniond& q) {
  return Slerp(Eigen::Quaterniond::Identity(), q, w);
}

// Pelvis (body frame, before the heading), spine, neck and head at gait cycle angle `cycle`
// (radians, 2 pi per stride), faded in by w.
void SetTrunk(const Skeleton& skeleton, const WalkOptions& options, double cycle, double w,
              SkeletonPose* pose) {
  const double pelvis_yaw = options.pelvis_rotation_deg * kDeg * std::sin(cycle);
  pose->rotations[SegmentIndex(skeleton, "pelvis")] =
      Blend(w, Rz(pelvis_yaw) * Ry(3.0 * kDeg * std::sin(2.0 * cycle)) *
                   Rx(-2.0 * kDeg + 1.5 * kDeg * std::sin(2.0 * cycle)));
  // Thorax counter-rotation, shared by the three spine joints; the neck keeps the head facing
  // the walking direction. Small forward lean in the lumbar spine.
  const double trunk_yaw =
      -(options.pelvis_rotation_deg + options.trunk_rotation_deg) * kDeg * std::sin(cycle) / 3.0;
  const double bend = 1.5 * kDeg * std::sin(2.0 * cycle + 0.5);
  pose->rotations[SegmentIndex(skeleton, "spine_lower")] =
      Blend(w, Rz(trunk_yaw) * Ry(-bend) * Rx(4.0 * kDeg));
  pose->rotations[SegmentIndex(skeleton, "spine_upper")] = Blend(w, Rz(trunk_yaw) * Ry(-bend));
  pose->rotations[SegmentIndex(skeleton, "thorax")] = Blend(w, Rz(trunk_yaw) * Rx(-1.0 * kDeg));
  pose->rotations[SegmentIndex(skeleton, "neck")] =
      Blend(w, Rz(options.trunk_rotation_deg * kDeg * std::sin(cycle) * 0.5) *
                   Rx(-3.0 * kDeg + 2.0 * kDeg * std::sin(2.0 * cycle)));
  pose->rotations[SegmentIndex(skeleton, "head")] =
      Blend(w, Rz(options.trunk_rotation_deg * kDeg * std::sin(cycle) * 0.3) *
                   Rx(2.0 * kDeg * std::sin(cycle)));
}

// Legs and arms of both sides at gait phase `phase` (strides; the left heel strikes at whole
// numbers), faded in by w.
void SetLimbs(const Skeleton& skeleton, const WalkOptions& options, double phase, double w,
              SkeletonPose* pose) {
  for (int side = 0; side < 2; ++side) {
    const std::string suffix = side == 0 ? "_l" : "_r";
    const double sign = side == 0 ? 1.0 : -1.0;  // mirrors y and z rotations to the right side
    const double leg_phase = phase + (side == 0 ? 0.0 : 0.5);
    const LegAngles leg = LegAt(leg_phase - std::floor(leg_phase));
    auto set = [&](const std::string& segment, const Eigen::Quaterniond& q) {
      pose->rotations[SegmentIndex(skeleton, segment + suffix)] = Blend(w, q);
    };
    set("thigh",
        Rz(sign * -leg.hip_rotation) * Rx(leg.hip_flexion) * Ry(sign * -leg.hip_adduction));
    set("shank", Rx(-leg.knee_flexion));
    set("foot", Rx(leg.ankle_dorsiflexion));
    set("toes", Rx(leg.toe_extension));
    // The arm swings with the opposite leg: forward when that leg's hip flexes.
    const double opposite = 2.0 * M_PI * (leg_phase + 0.5);
    const double swing = options.arm_swing_deg * kDeg * std::cos(opposite - 0.3) + 3.0 * kDeg;
    const double elbow = (options.elbow_flexion_deg + 10.0 * std::cos(opposite - 0.6)) * kDeg;
    set("clavicle", Rz(sign * 3.0 * kDeg * std::cos(opposite)) * Ry(sign * 2.0 * kDeg));
    set("upperarm", Rx(swing) * Ry(-sign * options.arm_down_deg * kDeg) * Rx(-sign * 5.0 * kDeg));
    set("forearm", Rz(-sign * elbow));
    set("hand", Rz(-sign * 5.0 * kDeg * std::cos(opposite)) * Ry(-sign * 10.0 * kDeg));
  }
}

}  // namespace

std::vector<SkeletonPose> GenerateWalk(const Humanoid& humanoid, const WalkOptions& options,
                                       double rate_hz, int num_frames) {
  return GenerateWalkFrames(humanoid, options, rate_hz, 0, num_frames);
}

std::vector<SkeletonPose> GenerateWalkFrames(const Humanoid& humanoid, const WalkOptions& options,
                                             double rate_hz, int first_frame, int num_frames) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "WalkOptions: " + problem);
  CheckArgument(rate_hz > 0.0 && num_frames >= 0 && first_frame >= 0,
                "GenerateWalk: need rate_hz > 0, num_frames >= 0, first_frame >= 0");
  const Skeleton& skeleton = humanoid.skeleton;
  const int pelvis = SegmentIndex(skeleton, "pelvis");
  const SkeletonPose rest = SkeletonPose::Rest(skeleton);
  const double rest_sole = SoleHeight(humanoid, rest);
  const Eigen::Vector2d start = WalkStartXy(options);

  std::vector<SkeletonPose> poses;
  poses.reserve(num_frames);
  for (int frame = first_frame; frame < first_frame + num_frames; ++frame) {
    const double x = (frame / rate_hz - options.tpose_s) / options.blend_s;
    const double w = Smoothstep(x);
    SkeletonPose pose = rest;
    if (w <= 0.0) {
      poses.push_back(pose);
      continue;
    }
    // Gait progress: the cadence ramps up with w, so phase and distance are its integral.
    const double phase = options.stride_hz * options.blend_s * SmoothstepIntegral(x);  // strides
    const double distance = options.stride_length_m * phase;  // metres along the path
    double heading = 0.0;  // yaw of the walking direction from +Y, radians
    Eigen::Vector2d xy = start + Eigen::Vector2d(0.0, distance);
    if (options.path_radius_m > 0.0) {
      heading = distance / options.path_radius_m;
      xy = options.path_center_xy +
           options.path_radius_m * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    }
    SetTrunk(skeleton, options, 2.0 * M_PI * phase, w, &pose);
    SetLimbs(skeleton, options, phase, w, &pose);
    pose.rotations[pelvis] = (Rz(heading) * pose.rotations[pelvis]).normalized();
    pose.root_translation = Eigen::Vector3d(xy.x(), xy.y(), rest.root_translation.z());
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
