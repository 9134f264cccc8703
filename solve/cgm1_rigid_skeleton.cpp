#include "solve/cgm1_rigid_skeleton.h"

#include "core/error.h"

namespace hamilton {

namespace {

// The nearest of `segment` and its ancestors that carries markers ("" when none does).
std::string RigidOf(const Model& model, const std::string& segment) {
  for (std::string at = segment; !at.empty();) {
    const ModelSegment& s = model.segments[model.FindSegment(at)];
    if (!s.markers.empty()) return s.name;
    at = s.parent;
  }
  return "";
}

}  // namespace

Cgm1RigidSkeleton BuildCgm1RigidSkeleton(const Model& model, const Cgm1Subject& subject,
                                         const PointSet& means, const std::string& file) {
  PointSet points = means;
  const SegmentFrames frames = EvaluateModel(model, subject, &points);
  Cgm1RigidSkeleton out;
  out.skeleton.name = model.name;
  std::map<std::string, Eigen::Vector3d> origin;  // rigid segment -> its origin in the world
  for (const ModelSegment& s : model.segments) {  // parents come first in a model file's tree
    if (s.markers.empty()) continue;
    const auto frame = frames.find(s.name);
    CheckInput(frame != frames.end(), file, s.name,
               "the static trial does not give this segment's frame");
    Segment segment;
    segment.name = s.name;
    const std::string parent = s.parent.empty() ? "" : RigidOf(model, s.parent);
    origin[s.name] = frame->second.origin;
    if (parent.empty()) {
      segment.offset_in_parent = frame->second.origin;
    } else {
      segment.parent = *out.skeleton.FindSegment(parent);
      segment.offset_in_parent = frame->second.origin - origin.at(parent);
    }
    out.skeleton.segments.push_back(segment);
    for (const std::string& m : s.markers)
      if (const std::optional<Eigen::Vector3d> p = means.Find(m))
        out.skeleton.markers.push_back(MarkerAttachment{
            m, static_cast<int>(out.skeleton.segments.size()) - 1, *p - frame->second.origin});
  }
  for (const ModelSegment& s : model.segments) {
    const auto frame = frames.find(s.name);
    const std::string rigid = RigidOf(model, s.name);
    if (frame == frames.end() || rigid.empty()) continue;
    out.anatomical.push_back(AnatomicalAttachment{s.name, rigid, frame->second.axes});
  }
  return out;
}

SegmentFrames AnatomicalFrames(const Cgm1RigidSkeleton& rigid,
                               const std::vector<Rigid3d>& world_from_segment) {
  SegmentFrames out;
  for (const AnatomicalAttachment& a : rigid.anatomical) {
    const int s = *rigid.skeleton.FindSegment(a.rigid);
    const Eigen::Matrix3d r = world_from_segment[s].RotationMatrix();
    out[a.segment] = SegmentFrame{r * a.axes, world_from_segment[s].translation};
  }
  return out;
}

}  // namespace hamilton
