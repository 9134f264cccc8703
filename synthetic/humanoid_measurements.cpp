#include "synthetic/humanoid_measurements.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"

namespace hamilton {

namespace {

double TenthMm(double metres) { return std::round(metres * 1e4) / 10.0; }

}  // namespace

SubjectMeasurements HumanoidMeasurements(const Humanoid& humanoid, double marker_diameter_m) {
  const Skeleton& skeleton = humanoid.skeleton;
  const SkeletonPose rest = SkeletonPose::Rest(skeleton);
  const std::vector<Rigid3d> frames = ForwardKinematics(skeleton, rest);
  const std::vector<Eigen::Vector3d> positions = MarkerPositions(skeleton, rest);
  std::map<std::string, Eigen::Vector3d> marker;
  for (size_t m = 0; m < positions.size(); ++m) marker[skeleton.markers[m].name] = positions[m];
  CheckArgument(marker.count("LKNM") && marker.count("RMED"),
                "HumanoidMeasurements: the humanoid needs its medial markers");
  auto joint = [&](const std::string& segment) {
    return frames[*skeleton.FindSegment(segment)].translation;
  };
  const double d = marker_diameter_m;
  const std::string source = "lab measurement (synthetic)";
  SubjectMeasurements out;
  double top = 0.0;
  for (const WorldCapsule& c : CapsulesInWorld(humanoid, frames))
    top = std::max(top, std::max(c.a.z(), c.b.z()) + c.radius_m);
  out.Set("Height", TenthMm(top), source);
  out.Set("MarkerDiameter", TenthMm(d), source);
  for (const char side : {'L', 'R'}) {
    const std::string s(1, side), name = side == 'L' ? "Left" : "Right";
    const std::string seg = side == 'L' ? "_l" : "_r";
    const Eigen::Vector3d knee = joint("shank" + seg);
    out.Set(name + "LegLength",
            TenthMm((marker[s + "ASI"] - knee).norm() + (knee - marker[s + "MED"]).norm()), source);
    out.Set(name + "KneeWidth", TenthMm((marker[s + "KNE"] - marker[s + "KNM"]).norm() - d),
            source);
    out.Set(name + "AnkleWidth", TenthMm((marker[s + "ANK"] - marker[s + "MED"]).norm() - d),
            source);
    out.Set(name + "ShoulderOffset",
            TenthMm((marker[s + "SHO"] - joint("upperarm" + seg)).norm() - d / 2.0), source);
    out.Set(name + "ElbowWidth",
            TenthMm(2.0 * (marker[s + "ELB"] - joint("forearm" + seg)).norm() - d), source);
  }
  return out;
}

}  // namespace hamilton
