#include "synthetic/humanoid.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"
#include "synthetic/humanoid_anatomy.h"

namespace hamilton {

namespace {

// Rest positions below are in the world (metres) for a subject of scale 1 whose pelvis origin
// stands at (0, 0, 0.98), facing +Y; left is -X. Entries named with "_l" or starting with 'L' are
// mirrored (x -> -x) to the right side.
struct SegmentSpec {
  const char* name;
  const char* parent;  // "" for the root
  Eigen::Vector3d origin;
  bool sided;
};

const SegmentSpec kSegments[] = {
    {"pelvis", "", {0.0, 0.0, 0.98}, false},
    {"spine_lower", "pelvis", {0.0, -0.02, 1.08}, false},
    {"spine_upper", "spine_lower", {0.0, -0.02, 1.20}, false},
    {"thorax", "spine_upper", {0.0, -0.02, 1.32}, false},
    {"neck", "thorax", {0.0, -0.02, 1.50}, false},
    {"head", "neck", {0.0, -0.01, 1.60}, false},
    {"clavicle_l", "thorax", {-0.02, 0.0, 1.46}, true},
    {"upperarm_l", "clavicle_l", {-0.19, -0.03, 1.47}, true},  // shoulder joint centre
    {"forearm_l", "upperarm_l", {-0.48, -0.03, 1.47}, true},   // elbow
    {"hand_l", "forearm_l", {-0.73, -0.03, 1.47}, true},       // wrist
    {"thigh_l", "pelvis", {-0.09, 0.01, 0.90}, true},          // hip joint centre
    {"shank_l", "thigh_l", {-0.09, 0.01, 0.48}, true},         // knee
    {"foot_l", "shank_l", {-0.09, 0.0, 0.08}, true},           // ankle
    {"toes_l", "foot_l", {-0.09, 0.15, 0.02}, true},           // metatarsophalangeal joint
};

struct MarkerSpec {
  const char* name;
  const char* segment;
  Eigen::Vector3d position;
  bool sided;   // mirrored to the right side ('L' -> 'R', "_l" -> "_r")
  bool medial;  // one of the optional medial / forefoot markers
};

// Plug-in Gait marker placements (Vicon's Plug-in Gait reference guide), on the skin a few
// centimetres off the bones. Thorax markers: C7, T10, CLAV, STRN and RBAK (right scapula only, the
// asymmetry that tells left from right).
const MarkerSpec kMarkers[] = {
    {"LFHD", "head", {-0.055, 0.08, 1.73}, true, false},
    {"LBHD", "head", {-0.055, -0.10, 1.71}, true, false},
    {"C7", "thorax", {0.0, -0.10, 1.49}, false, false},
    {"T10", "thorax", {0.0, -0.13, 1.24}, false, false},
    {"CLAV", "thorax", {0.0, 0.07, 1.43}, false, false},
    {"STRN", "thorax", {0.0, 0.11, 1.27}, false, false},
    {"RBAK", "thorax", {0.08, -0.13, 1.36}, false, false},
    {"LSHO", "clavicle_l", {-0.19, -0.03, 1.54}, true, false},
    {"LUPA", "upperarm_l", {-0.34, -0.07, 1.515}, true, false},
    {"LELB", "upperarm_l", {-0.48, -0.02, 1.515}, true, false},
    {"LFRM", "forearm_l", {-0.60, -0.065, 1.50}, true, false},
    {"LWRA", "forearm_l", {-0.72, 0.0, 1.47}, true, false},
    {"LWRB", "forearm_l", {-0.72, -0.06, 1.47}, true, false},
    {"LFIN", "hand_l", {-0.80, -0.03, 1.495}, true, false},
    {"LASI", "pelvis", {-0.12, 0.09, 1.00}, true, false},
    {"LPSI", "pelvis", {-0.05, -0.11, 1.03}, true, false},
    {"LTHI", "thigh_l", {-0.17, 0.0, 0.68}, true, false},
    {"LKNE", "thigh_l", {-0.145, 0.01, 0.48}, true, false},
    {"LKNM", "thigh_l", {-0.04, 0.01, 0.48}, true, true},
    {"LTIB", "shank_l", {-0.15, 0.02, 0.27}, true, false},
    {"LANK", "shank_l", {-0.13, 0.0, 0.08}, true, false},
    {"LMED", "shank_l", {-0.05, 0.01, 0.09}, true, true},
    {"LHEE", "foot_l", {-0.09, -0.07, 0.04}, true, false},
    {"LTOE", "foot_l", {-0.085, 0.15, 0.06}, true, false},
    {"LMT5", "foot_l", {-0.135, 0.10, 0.03}, true, true},
};

struct CapsuleSpec {
  const char* segment;
  Eigen::Vector3d a, b;  // world rest positions
  double radius;
  bool sided;
};

const CapsuleSpec kCapsules[] = {
    {"pelvis", {-0.07, 0.0, 0.96}, {0.07, 0.0, 0.96}, 0.09, false},
    {"spine_lower", {0.0, -0.02, 1.05}, {0.0, -0.02, 1.20}, 0.10, false},
    {"thorax", {-0.06, -0.02, 1.28}, {-0.06, -0.02, 1.40}, 0.09, false},
    {"thorax", {0.06, -0.02, 1.28}, {0.06, -0.02, 1.40}, 0.09, false},
    {"neck", {0.0, -0.02, 1.48}, {0.0, -0.01, 1.60}, 0.05, false},
    {"head", {0.0, 0.0, 1.68}, {0.0, 0.0, 1.68}, 0.085, false},
    {"upperarm_l", {-0.21, -0.03, 1.47}, {-0.46, -0.03, 1.47}, 0.04, true},
    {"forearm_l", {-0.50, -0.03, 1.47}, {-0.68, -0.03, 1.47}, 0.03, true},
    {"hand_l", {-0.75, -0.03, 1.465}, {-0.85, -0.03, 1.465}, 0.02, true},
    {"thigh_l", {-0.09, 0.01, 0.86}, {-0.09, 0.01, 0.55}, 0.065, true},
    {"shank_l", {-0.09, 0.01, 0.44}, {-0.09, 0.0, 0.14}, 0.05, true},
    {"foot_l", {-0.09, -0.03, 0.05}, {-0.09, 0.11, 0.03}, 0.028, true},
    {"toes_l", {-0.09, 0.16, 0.02}, {-0.09, 0.21, 0.015}, 0.02, true},
};

// Offsets are rounded to the micrometre so that skeleton.toml reads cleanly.
Eigen::Vector3d Rounded(const Eigen::Vector3d& v) {
  return (v * 1e6).array().round().matrix() / 1e6;
}

Eigen::Vector3d Mirror(const Eigen::Vector3d& p) { return Eigen::Vector3d(-p.x(), p.y(), p.z()); }

std::string RightName(const std::string& left) {
  if (left.size() > 2 && left.compare(left.size() - 2, 2, "_l") == 0)
    return left.substr(0, left.size() - 2) + "_r";
  if (!left.empty() && left[0] == 'L') return "R" + left.substr(1);
  return left;
}

bool IsArm(const std::string& segment) {
  return segment.find("arm") != std::string::npos || segment.find("hand") == 0;
}

bool IsLeg(const std::string& segment) {
  for (const char* part : {"thigh", "shank", "foot", "toes"})
    if (segment.find(part) == 0) return true;
  return false;
}

// A table position (scale 1, root at (0, 0)) of a point on `segment` in the subject's rest pose:
// the arms lengthened by arm_factor outwards from the shoulders (along X, the T-pose's arm axis),
// the legs by leg_factor upwards from the floor (the trunk, head and arms lifted with them), then
// everything scaled by `scale` about the floor point below the root and moved to root_xy.
Eigen::Vector3d PlaceRestPoint(const HumanoidOptions& o, const Eigen::Vector3d& table,
                               const std::string& segment) {
  constexpr double kShoulderX = 0.19, kHipZ = 0.90;
  Eigen::Vector3d p = table;
  if (IsArm(segment)) {
    const double shoulder_x = p.x() < 0.0 ? -kShoulderX : kShoulderX;
    p.x() = shoulder_x + o.arm_factor * (p.x() - shoulder_x);
  }
  p.z() = IsLeg(segment) ? o.leg_factor * p.z() : p.z() + (o.leg_factor - 1.0) * kHipZ;
  const Eigen::Vector3d root_rest = kSegments[0].origin;
  return Eigen::Vector3d(o.root_xy.x() + o.scale * (p.x() - root_rest.x()),
                         o.root_xy.y() + o.scale * (p.y() - root_rest.y()), o.scale * p.z());
}

}  // namespace

std::string HumanoidOptions::Check() const {
  if (!(scale > 0.3 && scale < 3.0)) return "scale must be in (0.3, 3)";
  if (!(arm_factor >= 0.8 && arm_factor <= 1.2)) return "arm_factor must be in [0.8, 1.2]";
  if (!(leg_factor >= 0.8 && leg_factor <= 1.2)) return "leg_factor must be in [0.8, 1.2]";
  if (!root_xy.allFinite()) return "root_xy must be finite";
  if (name.empty()) return "name must not be empty";
  return "";
}

Humanoid MakeHumanoid(const HumanoidOptions& options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "HumanoidOptions: " + problem);
  const auto place = [&options](const Eigen::Vector3d& p, const std::string& segment) {
    return PlaceRestPoint(options, p, segment);
  };
  // World rest positions: the table's segment origins and markers, then the joint centres and
  // medial markers that the anatomical rules (synthetic/humanoid_anatomy.h) give.
  NamedPoints joint, marker;
  std::map<std::string, std::string> marker_segment;
  for (const SegmentSpec& spec : kSegments) {
    joint[spec.name] = place(spec.origin, spec.name);
    if (spec.sided) joint[RightName(spec.name)] = place(Mirror(spec.origin), RightName(spec.name));
  }
  for (const MarkerSpec& spec : kMarkers) {
    marker_segment[spec.name] = spec.segment;
    marker[spec.name] = place(spec.position, spec.segment);
    if (!spec.sided) continue;
    marker_segment[RightName(spec.name)] = RightName(spec.segment);
    marker[RightName(spec.name)] = place(Mirror(spec.position), RightName(spec.segment));
  }
  PlaceJointsFromMarkers(marker, options.scale, &joint);
  PlaceMedialMarkers(joint, &marker);

  Humanoid humanoid;
  Skeleton& skeleton = humanoid.skeleton;
  skeleton.name = options.name;
  std::vector<Eigen::Vector3d> origin_in_world;
  auto add_segment = [&](const std::string& name, const std::string& parent) {
    Segment segment;
    segment.name = name;
    const Eigen::Vector3d& origin = joint.at(name);
    if (parent.empty()) {
      segment.parent = -1;
      segment.offset_in_parent = origin;
    } else {
      segment.parent = *skeleton.FindSegment(parent);
      segment.offset_in_parent = Rounded(origin - origin_in_world[segment.parent]);
    }
    skeleton.segments.push_back(segment);
    origin_in_world.push_back(origin);
  };
  // Left-side segments first in table order, then their right-side mirrors, so that each side's
  // chain stays contiguous: pelvis, spine..., clavicle_l..hand_l, clavicle_r..hand_r, thigh_l..,
  // thigh_r...
  std::vector<const SegmentSpec*> arm, leg;
  for (const SegmentSpec& spec : kSegments) {
    const std::string name = spec.name;
    if (!spec.sided) {
      add_segment(name, spec.parent);
      continue;
    }
    (IsArm(name) || name.find("clavicle") == 0 ? arm : leg).push_back(&spec);
  }
  for (const auto* group : {&arm, &leg}) {
    for (const SegmentSpec* spec : *group) add_segment(spec->name, spec->parent);
    for (const SegmentSpec* spec : *group)
      add_segment(RightName(spec->name), RightName(spec->parent));
  }

  auto add_marker = [&](const std::string& name) {
    MarkerAttachment m;
    m.name = name;
    m.segment = *skeleton.FindSegment(marker_segment.at(name));
    m.offset_in_segment = Rounded(marker.at(name) - origin_in_world[m.segment]);
    skeleton.markers.push_back(m);
  };
  for (const MarkerSpec& spec : kMarkers) {
    if (spec.medial && !options.medial_markers) continue;
    add_marker(spec.name);
    if (spec.sided) add_marker(RightName(spec.name));
  }

  for (const CapsuleSpec& spec : kCapsules) {
    for (int side = 0; side < (spec.sided ? 2 : 1); ++side) {
      const std::string segment_name = side == 0 ? spec.segment : RightName(spec.segment);
      BodyCapsule capsule;
      capsule.segment = *skeleton.FindSegment(segment_name);
      const Eigen::Vector3d a = side == 0 ? spec.a : Mirror(spec.a);
      const Eigen::Vector3d b = side == 0 ? spec.b : Mirror(spec.b);
      capsule.a_in_segment = Rounded(place(a, segment_name) - origin_in_world[capsule.segment]);
      capsule.b_in_segment = Rounded(place(b, segment_name) - origin_in_world[capsule.segment]);
      capsule.radius_m = spec.radius * options.scale;
      humanoid.capsules.push_back(capsule);
    }
  }

  // Sole points: heel, fifth and first metatarsal heads, toe tip, on the floor (z = 0) at rest.
  for (const char* side : {"_l", "_r"}) {
    const double sign = side[1] == 'l' ? 1.0 : -1.0;
    const int foot = *skeleton.FindSegment(std::string("foot") + side);
    const int toes = *skeleton.FindSegment(std::string("toes") + side);
    auto add_contact = [&](int segment, const Eigen::Vector3d& p) {
      const Eigen::Vector3d q(sign * p.x(), p.y(), p.z());
      humanoid.contact_points.emplace_back(
          segment, Rounded(place(q, skeleton.segments[segment].name) - origin_in_world[segment]));
    };
    add_contact(foot, {-0.09, -0.06, 0.0});
    add_contact(foot, {-0.13, 0.11, 0.0});
    add_contact(foot, {-0.06, 0.12, 0.0});
    add_contact(toes, {-0.09, 0.22, 0.0});
  }
  return humanoid;
}

double PointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double SegmentSegmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  // Closest points of two segments (Ericson, Real-Time Collision Detection, 5.1.9).
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kEps = 1e-18;
  double s = 0.0, t = 0.0;
  if (a <= kEps && e <= kEps) return r.norm();
  if (a <= kEps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kEps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      s = denom > kEps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p0 + s * d1) - (q0 + t * d2)).norm();
}

std::vector<WorldCapsule> CapsulesInWorld(const Humanoid& humanoid,
                                          const std::vector<Rigid3d>& world_from_segment) {
  CheckArgument(world_from_segment.size() == humanoid.skeleton.segments.size(),
                "CapsulesInWorld: one pose per segment expected");
  std::vector<WorldCapsule> body;
  body.reserve(humanoid.capsules.size());
  for (const BodyCapsule& capsule : humanoid.capsules) {
    const Rigid3d& pose = world_from_segment[capsule.segment];
    body.push_back({pose * capsule.a_in_segment, pose * capsule.b_in_segment, capsule.radius_m});
  }
  return body;
}

bool Occluded(const Eigen::Vector3d& eye, const Eigen::Vector3d& point,
              const std::vector<WorldCapsule>& body) {
  for (const WorldCapsule& capsule : body)
    if (SegmentSegmentDistance(eye, point, capsule.a, capsule.b) < capsule.radius_m) return true;
  return false;
}

}  // namespace hamilton
