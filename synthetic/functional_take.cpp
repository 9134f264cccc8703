#include "synthetic/functional_take.h"

#include <cmath>

#include <Eigen/Geometry>

#include "core/error.h"
#include "synthetic/motion.h"
#include "synthetic/static_take.h"

namespace hamilton {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr int kArcs = 5;  // flexion, flexion-abduction, abduction, extension-abduction, extension

double LegS(const FunctionalTakeOptions& o) {
  return kArcs * o.arc_s + o.circumduction_s + o.knee_repeats * o.knee_s;
}

// 0 at both ends of [0, length], 1 in between: an arc out and back.
double Arc(double t, double length) { return std::sin(M_PI * t / length); }

struct LegPose {
  Eigen::Quaterniond hip = Eigen::Quaterniond::Identity();   // thigh relative to the pelvis
  Eigen::Quaterniond knee = Eigen::Quaterniond::Identity();  // shank relative to the thigh
};

// The leg at `t` seconds into its part of the protocol; side +1 left, -1 right (abduction is +y
// for the left hip, -y for the right).
LegPose LegAt(const FunctionalTakeOptions& o, double t, double side) {
  LegPose pose;
  if (t < kArcs * o.arc_s) {
    const int d = static_cast<int>(t / o.arc_s);
    const double phi = d * 45.0 * kDeg;
    const Eigen::Vector3d axis(std::cos(phi), side * std::sin(phi), 0.0);
    const double a = o.hip_arc_deg * kDeg * Arc(t - d * o.arc_s, o.arc_s);
    pose.hip = Eigen::AngleAxisd(a, axis);
    return pose;
  }
  t -= kArcs * o.arc_s;
  if (t < o.circumduction_s) {
    // The cone's axis turns once from flexion through abduction, extension and adduction; the
    // amplitude eases in and out over the first and last fifth.
    const double psi = 2.0 * M_PI * t / o.circumduction_s;
    const double ease = 0.2 * o.circumduction_s;
    const double a = o.circumduction_deg * kDeg * Smoothstep(t / ease) *
                     Smoothstep((o.circumduction_s - t) / ease);
    pose.hip = Eigen::AngleAxisd(a, Eigen::Vector3d(std::cos(psi), side * std::sin(psi), 0.0));
    return pose;
  }
  t -= o.circumduction_s;
  const double k = std::fmod(t, o.knee_s);
  const double flexion = o.knee_flexion_deg * kDeg * Arc(k, o.knee_s);
  const double rotation = o.knee_rotation_deg * kDeg * Arc(k, o.knee_s);
  pose.knee = Eigen::AngleAxisd(-flexion, Eigen::Vector3d::UnitX()) *
              Eigen::AngleAxisd(-side * rotation, Eigen::Vector3d::UnitZ());
  return pose;
}

int SegmentIndex(const Skeleton& skeleton, const std::string& name) {
  const std::optional<int> index = skeleton.FindSegment(name);
  CheckArgument(index.has_value(), "FunctionalPoses: the skeleton has no segment " + name);
  return *index;
}

}  // namespace

double FunctionalTakeOptions::DurationS() const { return 3.0 * still_s + 2.0 * LegS(*this); }

std::string FunctionalTakeOptions::Check() const {
  if (take.empty() || take.find('/') != std::string::npos)
    return "take must be a folder name without '/'";
  if (!(still_s >= 0.0 && still_s <= 10.0)) return "still_s must be in [0, 10]";
  if (!(hip_arc_deg >= 0.0 && hip_arc_deg <= 60.0)) return "hip_arc_deg must be in [0, 60]";
  if (!(circumduction_deg >= 0.0 && circumduction_deg <= 45.0))
    return "circumduction_deg must be in [0, 45]";
  if (!(knee_flexion_deg >= 0.0 && knee_flexion_deg <= 120.0))
    return "knee_flexion_deg must be in [0, 120]";
  if (!(knee_rotation_deg >= 0.0 && knee_rotation_deg <= 20.0))
    return "knee_rotation_deg must be in [0, 20]";
  if (!(arc_s > 0.05 && arc_s <= 10.0 && circumduction_s > 0.05 && circumduction_s <= 20.0 &&
        knee_s > 0.05 && knee_s <= 10.0))
    return "arc_s, circumduction_s and knee_s must be in (0.05, 10] seconds (20 for a circle)";
  if (knee_repeats < 0 || knee_repeats > 10) return "knee_repeats must be in [0, 10]";
  if (!(sway_m >= 0.0 && sway_m <= 0.05)) return "sway_m must be in [0, 0.05]";
  if (!(sway_deg >= 0.0 && sway_deg <= 5.0)) return "sway_deg must be in [0, 5]";
  return "";
}

std::vector<SkeletonPose> FunctionalPoses(const Skeleton& skeleton,
                                          const FunctionalTakeOptions& options, double rate_hz) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "FunctionalTakeOptions: " + problem);
  StaticTakeOptions sway;
  sway.duration_s = options.DurationS();
  sway.sway_m = options.sway_m;
  sway.sway_deg = options.sway_deg;
  std::vector<SkeletonPose> poses = StaticPoses(skeleton, sway, rate_hz);
  const int thigh[2] = {SegmentIndex(skeleton, "thigh_l"), SegmentIndex(skeleton, "thigh_r")};
  const int shank[2] = {SegmentIndex(skeleton, "shank_l"), SegmentIndex(skeleton, "shank_r")};
  const double leg_s = LegS(options);
  for (size_t f = 0; f < poses.size(); ++f) {
    const double t = static_cast<double>(f) / rate_hz;
    for (int leg = 0; leg < 2; ++leg) {
      const double start = options.still_s + leg * (leg_s + options.still_s);
      if (t < start || t >= start + leg_s) continue;
      const LegPose pose = LegAt(options, t - start, leg == 0 ? 1.0 : -1.0);
      poses[f].rotations[thigh[leg]] = pose.hip;
      poses[f].rotations[shank[leg]] = pose.knee;
    }
  }
  return poses;
}

}  // namespace hamilton
