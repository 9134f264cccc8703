#include "solve/cgm1_direct.h"

#include <algorithm>
#include <limits>
#include <set>
#include <sstream>

#include "solve/marker_frame.h"

namespace hamilton {

namespace {

const Eigen::Matrix3d* Axes(const SegmentFrames& segments, const std::string& name,
                            const ProgressionFrame& progression) {
  if (name.empty()) return &progression.axes;
  const auto it = segments.find(name);
  return it == segments.end() ? nullptr : &it->second.axes;
}

}  // namespace

void ListModelMarkers(const Model& model, const MarkerTrajectories& t, const MarkerIndex& index,
                      Cgm1DirectSummary* summary) {
  summary->missing_markers = index.Missing(model.markers);
  for (const std::string& label : t.labels)
    if (!model.HasMarker(std::string(BareMarkerLabel(label))))
      summary->ignored_labels.push_back(label);
}

int Cgm1Kinematics::FindAngle(const std::string& name) const {
  const auto it = std::find(angle_names.begin(), angle_names.end(), name);
  return it == angle_names.end() ? -1 : static_cast<int>(it - angle_names.begin());
}

std::string Cgm1DirectSummary::Format() const {
  std::ostringstream out;
  out << "frames: " << frames << " (pelvis in " << frames_with_pelvis << ")\n";
  if (!missing_markers.empty()) {
    out << "model markers absent from the trial:";
    for (const std::string& m : missing_markers) out << " " << m;
    out << "\n";
  }
  if (!ignored_labels.empty())
    out << "markers the model does not use: " << ignored_labels.size() << "\n";
  return out.str();
}

void StoreModelAngles(const Model& model, const SegmentFrames& segments, int f,
                      std::vector<Eigen::Vector3d>* previous, Cgm1Kinematics* out) {
  const std::vector<AngleDefinition>& definitions = model.angles;
  for (size_t a = 0; a < definitions.size(); ++a) {
    const Eigen::Matrix3d* p = Axes(segments, definitions[a].proximal, out->progression);
    const Eigen::Matrix3d* d = Axes(segments, definitions[a].distal, out->progression);
    if (!p || !d) continue;
    const Eigen::Vector3d euler = RelativeEuler(*p, *d, definitions[a].sequence);
    (*previous)[a] = WrapAnglesNear(ClinicalFromEuler(euler, definitions[a]), (*previous)[a]);
    out->angles[static_cast<size_t>(f) * definitions.size() + a] = (*previous)[a];
  }
}

Cgm1Kinematics EmptyKinematics(const Model& model, int frames) {
  Cgm1Kinematics out;
  for (const AngleDefinition& d : model.angles) out.angle_names.push_back(d.name);
  out.point_names = model.joint_centres;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector3d missing(nan, nan, nan);
  out.angles.assign(static_cast<size_t>(frames) * model.angles.size(), missing);
  out.points.assign(static_cast<size_t>(frames) * out.point_names.size(), missing);
  out.summary.frames = frames;
  return out;
}

Cgm1DirectStream::Cgm1DirectStream(const Model& model, const Cgm1Subject& subject,
                                   const MarkerIndex& index, const ProgressionFrame& progression)
    : model_(model),
      subject_(subject),
      index_(index),
      progression_(progression),
      previous_(model.angles.size(), Eigen::Vector3d::Zero()) {}

Cgm1Kinematics Cgm1DirectStream::Solve(const MarkerTrajectories& t) {
  Cgm1Kinematics out = EmptyKinematics(model_, t.num_frames);
  out.progression = progression_;
  const std::string root = model_.segments.empty() ? "" : model_.segments.front().name;
  for (int f = 0; f < t.num_frames; ++f) {
    PointSet points(t, index_, f);
    const SegmentFrames segments = EvaluateModel(model_, subject_, &points);
    if (segments.count(root)) ++out.summary.frames_with_pelvis;
    StoreModelAngles(model_, segments, f, &previous_, &out);
    for (size_t i = 0; i < out.point_names.size(); ++i)
      if (const std::optional<Eigen::Vector3d> c = points.Find(out.point_names[i]))
        out.points[static_cast<size_t>(f) * out.point_names.size() + i] = *c;
  }
  return out;
}

Cgm1Kinematics SolveCgm1Direct(const Model& model, const Cgm1Subject& subject,
                               const MarkerTrajectories& t) {
  const MarkerIndex index(t);
  Cgm1Kinematics out =
      Cgm1DirectStream(model, subject, index, FindProgressionFrame(t, index)).Solve(t);
  ListModelMarkers(model, t, index, &out.summary);
  return out;
}

}  // namespace hamilton
