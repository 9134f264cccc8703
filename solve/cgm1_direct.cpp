#include "solve/cgm1_direct.h"

#include <algorithm>
#include <limits>
#include <set>
#include <sstream>

#include "solve/marker_frame.h"
#include "solve/model_evaluate.h"

namespace hamilton {

namespace {

const Eigen::Matrix3d* Axes(const SegmentFrames& segments, const std::string& name,
                            const ProgressionFrame& progression) {
  if (name.empty()) return &progression.axes;
  const auto it = segments.find(name);
  return it == segments.end() ? nullptr : &it->second.axes;
}

void ListMarkers(const Model& model, const MarkerTrajectories& t, const MarkerIndex& index,
                 Cgm1DirectSummary* summary) {
  summary->missing_markers = index.Missing(model.markers);
  for (const std::string& label : t.labels)
    if (!model.HasMarker(std::string(BareMarkerLabel(label))))
      summary->ignored_labels.push_back(label);
}

}  // namespace

int Cgm1DirectResult::FindAngle(const std::string& name) const {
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
    out << "trajectories the model does not use: " << ignored_labels.size() << "\n";
  return out.str();
}

Cgm1DirectResult SolveCgm1Direct(const Model& model, const Cgm1Subject& subject,
                                 const MarkerTrajectories& t) {
  const MarkerIndex index(t);
  Cgm1DirectResult out;
  out.progression = FindProgressionFrame(t, index);
  const std::vector<AngleDefinition>& definitions = model.angles;
  for (const AngleDefinition& d : definitions) out.angle_names.push_back(d.name);
  out.point_names = model.joint_centres;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector3d missing(nan, nan, nan);
  out.angles.assign(static_cast<size_t>(t.num_frames) * definitions.size(), missing);
  out.points.assign(static_cast<size_t>(t.num_frames) * out.point_names.size(), missing);
  std::vector<Eigen::Vector3d> previous(definitions.size(), Eigen::Vector3d::Zero());
  const std::string root = model.segments.empty() ? "" : model.segments.front().name;
  for (int f = 0; f < t.num_frames; ++f) {
    PointSet points(t, index, f);
    const SegmentFrames segments = EvaluateModel(model, subject, &points);
    if (segments.count(root)) ++out.summary.frames_with_pelvis;
    for (size_t a = 0; a < definitions.size(); ++a) {
      const Eigen::Matrix3d* p = Axes(segments, definitions[a].proximal, out.progression);
      const Eigen::Matrix3d* d = Axes(segments, definitions[a].distal, out.progression);
      if (!p || !d) continue;
      const Eigen::Vector3d euler = RelativeEuler(*p, *d, definitions[a].sequence);
      previous[a] = WrapAnglesNear(ClinicalFromEuler(euler, definitions[a]), previous[a]);
      out.angles[static_cast<size_t>(f) * definitions.size() + a] = previous[a];
    }
    for (size_t i = 0; i < out.point_names.size(); ++i)
      if (const std::optional<Eigen::Vector3d> c = points.Find(out.point_names[i]))
        out.points[static_cast<size_t>(f) * out.point_names.size() + i] = *c;
  }
  out.summary.frames = t.num_frames;
  ListMarkers(model, t, index, &out.summary);
  return out;
}

}  // namespace hamilton
