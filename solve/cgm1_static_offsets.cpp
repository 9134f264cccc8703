#include "solve/cgm1_static_offsets.h"

#include <cmath>
#include <utility>

#include <Eigen/Geometry>

#include "core/error.h"
#include "core/rotation/conversions.h"
#include "core/rotation/euler.h"
#include "solve/model_evaluate.h"

namespace hamilton {

namespace {

const EulerSequence& Yxz() {
  static const EulerSequence seq = EulerSequence::Parse("YXZ");
  return seq;
}

Eigen::Vector3d YxzAngles(const Eigen::Matrix3d& r) {
  return EulerFromQuaternion(QuaternionFromRotationMatrix(r), Yxz());
}

void FootOffset(const ModelSegment& segment, const SegmentFrames& segments, const PointSet& points,
                const std::string& file, Cgm1Subject* subject, Cgm1CalibrationSummary* summary) {
  const ModelFrame& f = segment.frame;
  const auto uncorrected = segments.find(segment.name);
  const auto shank = segments.find(f.along);
  const std::optional<Eigen::Vector3d> toe = points.Find(f.points[0]);
  std::optional<Eigen::Vector3d> heel = points.Find(f.heel);
  CheckInput(uncorrected != segments.end() && shank != segments.end() && toe && heel, file,
             segment.name, "the static trial does not give this segment's frame and heel");
  Cgm1Side& side = subject->side(f.left);
  if (side.flat_foot) heel->z() = toe->z() + side.sole_delta_m;
  const Eigen::Matrix3d anatomical =
      AxesFromDirections(*heel - *toe, shank->second.axes.col(f.along_axis), f.axes);
  const Eigen::Vector3d a = YxzAngles(uncorrected->second.axes.transpose() * anatomical);
  side.foot_offset = (Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitY()) *
                      Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitX()))
                         .toRotationMatrix();
  side.static_plantar_flexion_rad = -a[0];
  side.static_rotation_offset_rad = f.left ? -a[1] : a[1];
  const std::string name = f.left ? "Left" : "Right";
  summary->computed.push_back(
      {name + "StaticPlantFlex", side.static_plantar_flexion_rad, "rad", "static trial"});
  summary->computed.push_back(
      {name + "StaticRotOff", side.static_rotation_offset_rad, "rad", "static trial"});
}

// The ankle's ab/adduction offset of a foot frame's side (pyCGM2 cgm.py getAbdAddAnkleJointOffset,
// getViconAnkleAbAddOffset): the foot's `to` point is the ankle centre, a chord from the ankle
// marker; the shank is the segment the foot's flexion axis comes from (or the one that segment is
// `like`). A = ANK - AJC in the shank's axes: left atan2(-z.A, y.A), right atan2(-z.A, -y.A);
// Vicon's sign turns the left one. Not computed (0) for a model without that construction.
void AnkleAbAddOffset(const Model& model, const ModelSegment& foot, const SegmentFrames& segments,
                      const PointSet& points, Cgm1Subject* subject,
                      Cgm1CalibrationSummary* summary) {
  const ModelFrame& f = foot.frame;
  const int ajc = f.points.size() == 2 ? model.FindPoint(f.points[1]) : -1;
  const int along = model.FindSegment(f.along);
  if (ajc < 0 || along < 0 || model.points[ajc].method != PointMethod::kChord) return;
  const ModelFrame& shank_frame = model.segments[along].frame;
  const std::string shank = shank_frame.method == FrameMethod::kLike ? shank_frame.like : f.along;
  const auto axes = segments.find(shank);
  const std::optional<Eigen::Vector3d> centre = points.Find(f.points[1]);
  const std::optional<Eigen::Vector3d> marker = points.Find(model.points[ajc].inputs[0]);
  if (axes == segments.end() || !centre || !marker) return;
  const Eigen::Vector3d a = *marker - *centre;
  const Eigen::Matrix3d& r = axes->second.axes;
  const double angle = std::atan2(-r.col(2).dot(a), (f.left ? 1.0 : -1.0) * r.col(1).dot(a));
  Cgm1Side& side = subject->side(f.left);
  side.ankle_abadd_rad = f.left ? -angle : angle;
  summary->computed.push_back({std::string(f.left ? "Left" : "Right") + "AnkleAbAdd",
                               side.ankle_abadd_rad, "rad", "static trial"});
}

// Plug-in Gait's "head level" option: with HeadFlat the static pitch of the head becomes its
// offset; otherwise the offset is zero and the pitch is only reported.
void HeadOffset(const ModelSegment& segment, const SegmentFrames& segments, Cgm1Subject* subject,
                Cgm1CalibrationSummary* summary) {
  const auto head = segments.find(segment.name);
  if (head == segments.end()) return;
  const double pitch = Cgm1HeadOffset(head->second.axes);
  subject->head_offset_rad = subject->head_flat ? pitch : 0.0;
  summary->computed.push_back(
      {"HeadOffset", subject->head_offset_rad, "rad",
       subject->head_flat ? "static trial (HeadFlat)" : "0: HeadFlat not set"});
  if (!subject->head_flat)
    summary->computed.push_back({"HeadPitch", pitch, "rad", "static trial, not applied"});
}

}  // namespace

double Cgm1HeadOffset(const Eigen::Matrix3d& head_axes) {
  const Eigen::Vector3d y = head_axes.col(1);
  const Eigen::Vector3d x = y.cross(Eigen::Vector3d::UnitZ());
  Eigen::Matrix3d level;
  level.col(0) = x;
  level.col(1) = y;
  level.col(2) = x.cross(y);
  return YxzAngles(head_axes.transpose() * level)[0];
}

void ComputeCgm1StaticOffsets(const Model& model, const PointSet& means, const std::string& file,
                              Cgm1Subject* subject, Cgm1CalibrationSummary* summary) {
  Cgm1Subject uncorrected = *subject;
  uncorrected.left.foot_offset = uncorrected.right.foot_offset = Eigen::Matrix3d::Identity();
  uncorrected.head_offset_rad = 0.0;
  uncorrected.left.ankle_abadd_rad = uncorrected.right.ankle_abadd_rad = 0.0;
  PointSet points = means;
  const SegmentFrames segments = EvaluateModel(model, uncorrected, &points);
  for (const ModelSegment& s : model.segments) {
    if (s.frame.static_offset == "foot") {
      FootOffset(s, segments, points, file, subject, summary);
      AnkleAbAddOffset(model, s, segments, points, subject, summary);
    }
    if (s.frame.static_offset == "head") HeadOffset(s, segments, subject, summary);
  }
}

std::vector<MarkerResidual> Cgm1StaticResiduals(const Model& model, const MarkerTrajectories& trial,
                                                const MarkerIndex& index,
                                                const Cgm1Subject& subject, int first, int last) {
  std::vector<std::pair<std::string, std::string>> pairs;  // (segment, marker)
  for (const ModelSegment& s : model.segments)
    for (const std::string& m : s.markers) pairs.emplace_back(s.name, m);
  std::vector<std::vector<Eigen::Vector3d>> local(pairs.size());
  for (int f = first; f <= last; ++f) {
    PointSet points(trial, index, f);
    const SegmentFrames segments = EvaluateModel(model, subject, &points);
    for (size_t i = 0; i < pairs.size(); ++i) {
      const auto seg = segments.find(pairs[i].first);
      const std::optional<Eigen::Vector3d> p = points.Find(pairs[i].second);
      if (seg == segments.end() || !p) continue;
      local[i].push_back(seg->second.axes.transpose() * (*p - seg->second.origin));
    }
  }
  std::vector<MarkerResidual> out;
  for (size_t i = 0; i < pairs.size(); ++i) {
    if (local[i].empty()) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& l : local[i]) mean += l;
    mean /= static_cast<double>(local[i].size());
    MarkerResidual r{pairs[i].second, pairs[i].first, 0.0, 0.0, static_cast<int>(local[i].size())};
    for (const Eigen::Vector3d& l : local[i]) {
      const double d = (l - mean).norm() * 1e3;
      r.rms_mm += d * d;
      r.max_mm = std::max(r.max_mm, d);
    }
    r.rms_mm = std::sqrt(r.rms_mm / r.frames);
    out.push_back(r);
  }
  return out;
}

}  // namespace hamilton
