#include "solve/model_evaluate.h"

#include <cmath>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "solve/harrington_hip.h"

namespace hamilton {

namespace {

double Length(const ModelLength& l, const Cgm1Subject& subject) {
  switch (l.kind) {
    case ModelLength::Kind::kWidth:
      return l.sign * (*Cgm1Parameter(subject, l.parameter) + subject.marker_diameter_m) / 2.0;
    case ModelLength::Kind::kDistance:
      return l.sign * (*Cgm1Parameter(subject, l.parameter) + subject.marker_radius_m());
    case ModelLength::Kind::kMarkerRadius:
      return l.sign * subject.marker_radius_m();
    case ModelLength::Kind::kFixed:
      break;
  }
  return l.sign * l.metres;
}

std::optional<Eigen::Vector3d> EvaluatePoint(const ModelPoint& p, const Cgm1Subject& subject,
                                             const PointSet& points,
                                             const SegmentFrames& segments) {
  if (!p.or_marker.empty())
    if (const std::optional<Eigen::Vector3d> m = points.Find(p.or_marker)) return *m;
  std::vector<Eigen::Vector3d> in;
  for (const std::string& name : p.inputs) {
    const std::optional<Eigen::Vector3d> v = points.Find(name);
    if (!v) return std::nullopt;
    in.push_back(*v);
  }
  const SegmentFrame* frame = nullptr;
  if (!p.segment.empty()) {
    const auto it = segments.find(p.segment);
    if (it == segments.end()) return std::nullopt;
    frame = &it->second;
  }
  switch (p.method) {
    case PointMethod::kMidpoint: {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (const Eigen::Vector3d& v : in) sum += v;
      return sum / static_cast<double>(in.size());
    }
    case PointMethod::kChord: {
      const double rotation =
          p.rotate_parameter.empty() ? 0.0 : *Cgm1Parameter(subject, p.rotate_parameter);
      const Eigen::Vector3d centre = ChordJointCentre(Length(p.length, subject), in[0], in[1],
                                                      in[2], p.rotate_sign * rotation);
      if (p.abadd_parameter.empty()) return centre;
      return AbAddRotatedCentre(centre, in[1], in[0],
                                p.abadd_sign * *Cgm1Parameter(subject, p.abadd_parameter));
    }
    case PointMethod::kDavis:
      return frame->axes * subject.side(p.left).hip_centre_in_pelvis + frame->origin;
    case PointMethod::kAlongAxis:
      return in[0] + Length(p.length, subject) * frame->axes.col(p.axis);
    case PointMethod::kWandNormal:
      return (in[0] - in[1]).cross(frame->axes.col(p.axis)) + in[0];
    case PointMethod::kPlaneNormal:
      return in[0] + Length(p.length, subject) * (in[2] - in[1]).cross(in[4] - in[3]).normalized();
    case PointMethod::kInterpolate:
      return in[0] + p.fraction * (in[1] - in[0]);
    case PointMethod::kHarrington:
      return HarringtonHipCentre(PelvisMarkers{in[0], in[1], in[2], in[3]}, p.left);
    case PointMethod::kScore: {
      const auto c = subject.functional_centres.find(p.name);
      if (c != subject.functional_centres.end()) return frame->axes * c->second + frame->origin;
      return EvaluatePoint(p.fallback.front(), subject, points, segments);
    }
  }
  return std::nullopt;
}

Eigen::Matrix3d StaticOffset(const ModelFrame& f, const Cgm1Subject& subject) {
  if (f.static_offset == "foot") return subject.side(f.left).foot_offset;
  if (f.static_offset == "head")
    return Eigen::AngleAxisd(subject.head_offset_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return Eigen::Matrix3d::Identity();
}

}  // namespace

std::optional<SegmentFrame> EvaluateModelFrame(const ModelFrame& f, const Cgm1Subject& subject,
                                               const PointSet& points,
                                               const SegmentFrames& segments) {
  SegmentFrame out;
  std::vector<Eigen::Vector3d> in;
  for (const std::string& name : f.points) {
    const std::optional<Eigen::Vector3d> v = points.Find(name);
    if (!v) return std::nullopt;
    in.push_back(*v);
  }
  if (!f.origin.empty()) {
    const std::optional<Eigen::Vector3d> o = points.Find(f.origin);
    if (!o) return std::nullopt;
    out.origin = *o;
  }
  const std::string& other = f.method == FrameMethod::kLike ? f.like : f.along;
  const auto it = other.empty() ? segments.end() : segments.find(other);
  if (!other.empty() && it == segments.end()) return std::nullopt;
  switch (f.method) {
    case FrameMethod::kPoints:
      out.axes = AxesFromPoints(in[0], in[1], in[2], f.axes);
      break;
    case FrameMethod::kDirection:
      out.axes = AxesFromDirections(in[1] - in[0], it->second.axes.col(f.along_axis), f.axes);
      break;
    case FrameMethod::kLike: {
      const double angle =
          f.rotate_parameter.empty() ? 0.0 : *Cgm1Parameter(subject, f.rotate_parameter);
      out.axes = it->second.axes * TorsionRotation(f.rotate_sign * angle);
      if (f.origin.empty()) out.origin = it->second.origin;
      break;
    }
    case FrameMethod::kWorld:
      out.axes = Eigen::Matrix3d::Identity();
      break;
  }
  out.axes = out.axes * StaticOffset(f, subject);
  return out;
}

Eigen::Matrix3d TorsionRotation(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), std::sin(a), 0.0, -std::sin(a), std::cos(a), 0.0, 0.0, 0.0, 1.0;
  return r;
}

SegmentFrames EvaluateModel(const Model& model, const Cgm1Subject& subject, PointSet* points) {
  SegmentFrames segments;
  for (int node : model.order) {
    if (node >= 0) {
      const ModelPoint& p = model.points[node];
      if (const std::optional<Eigen::Vector3d> v = EvaluatePoint(p, subject, *points, segments))
        points->Set(p.name, *v);
    } else {
      const ModelSegment& s = model.segments[-1 - node];
      if (const std::optional<SegmentFrame> f =
              EvaluateModelFrame(s.frame, subject, *points, segments))
        segments[s.name] = *f;
    }
  }
  return segments;
}

}  // namespace hamilton
