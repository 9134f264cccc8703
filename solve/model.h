#pragma once
// A model: a marker set and its skeleton as data (docs/models.md). Segments form a tree, each with
// its markers and the construction of its anatomical frame; points (virtual markers and joint
// centres) are built from markers, other points and segment frames by a few methods (midpoint,
// Kadaba's chord with a measured width plus the marker radius, the Davis hip regression, ...);
// angles say which two frames, which Euler sequence, and the order, signs and offsets of the
// reported components. Evaluated in dependency order, frame by frame (solve/model_evaluate.h).

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "solve/clinical_angles.h"
#include "solve/pig_geometry.h"

namespace hamilton {

// A length a construction uses: a subject measurement (`width`: (W + marker diameter) / 2,
// `distance`: D + marker radius), a fixed length, or the marker radius alone; times `sign`.
struct ModelLength {
  enum class Kind { kWidth, kDistance, kFixed, kMarkerRadius };
  Kind kind = Kind::kFixed;
  std::string parameter;  // Vicon's subject-parameter name for kWidth and kDistance
  double metres = 0.0;    // kFixed
  double sign = 1.0;
};

enum class PointMethod {
  kMidpoint,     // mean of `of`
  kChord,        // inputs: marker, proximal, wand; length
  kDavis,        // the side's Davis hip centre in `segment` (the pelvis)
  kAlongAxis,    // inputs: from; from + length * axis of `segment`
  kWandNormal,   // inputs: marker, from; (marker - from) x axis of `segment` + marker
  kPlaneNormal,  // inputs: origin, a, b, c, d; origin + length * unit((b - a) x (d - c))
  kInterpolate,  // inputs: from, to; from + fraction * (to - from)
  kHarrington,   // inputs: LASI, RASI, LPSI, RPSI; the side's Harrington (2007) hip centre
  kScore,        // `segment` (the parent), `child`: SCoRE from functional trials, else `fallback`
};

struct ModelPoint {
  std::string name;
  PointMethod method = PointMethod::kMidpoint;
  std::vector<std::string> inputs;  // points or markers, as the method lists them
  std::string segment;              // kDavis, kAlongAxis, kWandNormal
  int axis = 0;                     // 0 = x, 1 = y, 2 = z of `segment`
  bool left = true;                 // kDavis, kHarrington
  double fraction = 0.5;            // kInterpolate
  ModelLength length;
  // kChord: the rotation offset (a measurement, radians, times rotate_sign), or "" for none.
  std::string rotate_parameter;
  double rotate_sign = 1.0;
  // kChord: the ankle ab/adduction offset turning the centre about the marker (a computed
  // measurement, radians, times abadd_sign; solve/pig_geometry.h AbAddRotatedCentre), or "".
  std::string abadd_parameter;
  double abadd_sign = 1.0;
  // kMidpoint: a marker that is the point itself when a trial has it (Plug-in Gait's single
  // sacral marker SACR for the midpoint of LPSI and RPSI); it may stand in for the `inputs`
  // markers, which a trial with it may lack (solve/model_alternatives.h). "" when none.
  std::string or_marker;
  // kScore: the child segment, the markers that give each segment's motion in a functional trial
  // (empty: the segment's own markers; a cluster worn for the functional trial may be named), and
  // the construction used when calibration has no functional centre for this point (one point).
  std::string child;
  std::vector<std::string> parent_markers, child_markers;
  std::vector<ModelPoint> fallback;
  // kScore `hinge = true` (a knee): the functional axis, the centre on it nearest the fallback's
  // (solve/score_joint_centre.h ScoreHingeCentre); trials that do not flex it leave the fallback.
  bool hinge = false;
  int line = 0;
};

// A marker that may replace others on their segment: `marker` stands in for `replaces` (all
// markers of `segment`) when a trial has it and lacks them. From a point's `or_marker`.
struct MarkerAlternative {
  std::string marker;
  std::vector<std::string> replaces;
  std::string segment;
};

enum class FrameMethod {
  kPoints,     // axes from three points (p1 -> p2, plane of p3), an origin point
  kDirection,  // axes from from -> to and an axis of another segment, an origin point
  kLike,       // another segment's axes, turned about z by a measurement, its own origin or theirs
  kWorld,      // the world's axes (at the static pose: the skeleton's rest pose), an origin point
};

struct ModelFrame {
  FrameMethod method = FrameMethod::kPoints;
  AxesOrder axes;
  std::vector<std::string> points;  // kPoints: p1, p2, p3; kDirection: from, to
  std::string along;                // kDirection: segment whose axis gives the second direction
  int along_axis = 1;
  std::string like;              // kLike
  std::string rotate_parameter;  // kLike: angle about z (a measurement, radians), or ""
  double rotate_sign = 1.0;
  std::string origin;  // a point; "" with kLike: the other segment's
  // "foot" or "head": the static offset calibration computed is applied to the axes.
  std::string static_offset;
  bool left = true;  // which side's static offset
  std::string heel;  // "foot": the heel marker of the static calibration
};

// A joint's range (IK mode's soft limits, solve/joint_limit_cost.h) on the segment's rotation
// relative to its parent from the static pose, in their anatomical axes; degrees. Either the
// Euler angles in an intrinsic Tait-Bryan sequence, or (swing_twist) a cone of half-angle
// swing_deg about the segment's twist_axis and a range of the twist about it.
struct ModelJointLimit {
  bool swing_twist = false;
  std::string sequence = "YXZ";
  std::array<double, 3> min_deg{-180.0, -180.0, -180.0};
  std::array<double, 3> max_deg{180.0, 180.0, 180.0};
  double swing_deg = 180.0;
  std::array<double, 2> twist_deg{-180.0, 180.0};
  int twist_axis = 2;  // 0 = x, 1 = y, 2 = z
};

struct ModelSegment {
  std::string name;
  std::string parent;  // "" for the root
  std::vector<std::string> markers;
  ModelFrame frame;
  std::optional<ModelJointLimit> limits;  // [segment.limits]
  int line = 0;
};

struct Model {
  std::string name;
  std::string description;
  std::string file;  // where it was read from
  std::vector<ModelSegment> segments;
  std::vector<ModelPoint> points;
  std::vector<AngleDefinition> angles;
  std::vector<std::string> joint_centres;       // points written as virtual points (solved.c3d)
  std::vector<std::string> markers;             // every segment's markers, in file order
  std::vector<MarkerAlternative> alternatives;  // set by the reader from points' or_marker
  // [template]: where the markers sit on a nominal subject of template_height_m standing in the
  // static pose (a T-pose facing +Y, left towards -X, on the floor about the origin), metres; what
  // labels an unlabelled static take (solve/model_template.h). Empty when the file has none.
  double template_height_m = 0.0;
  std::vector<std::pair<std::string, Eigen::Vector3d>> template_markers;

  // Evaluation order: points (index >= 0) and segments (encoded as -1 - index), each after what
  // it uses. Set by the reader.
  std::vector<int> order;

  int FindSegment(const std::string& name) const;  // -1 when absent
  int FindPoint(const std::string& name) const;
  bool HasMarker(const std::string& name) const;
};

}  // namespace hamilton
