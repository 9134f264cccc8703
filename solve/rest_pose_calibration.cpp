#include "solve/rest_pose_calibration.h"

#include "core/error.h"
#include "solve/cgm1_static_offsets.h"
#include "solve/model_evaluate.h"
#include "solve/static_trial.h"

namespace hamilton {

namespace {

Skeleton RestSkeleton(const Model& model, const SegmentFrames& frames, const PointSet& means,
                      const std::string& file) {
  Skeleton skeleton;
  skeleton.name = model.name;
  std::vector<Eigen::Vector3d> origin;  // of each skeleton segment, world
  for (const ModelSegment& s : model.segments) {
    const auto frame = frames.find(s.name);
    CheckInput(frame != frames.end(), file, s.name,
               "the static trial does not give this segment's origin");
    Segment segment;
    segment.name = s.name;
    segment.offset_in_parent = frame->second.origin;
    if (!s.parent.empty()) {
      const std::optional<int> parent = skeleton.FindSegment(s.parent);
      CheckInput(parent.has_value(), model.file, s.name,
                 "a rest-pose model lists each segment after its parent '" + s.parent + "'");
      segment.parent = *parent;
      segment.offset_in_parent -= origin[*parent];
    }
    skeleton.segments.push_back(segment);
    origin.push_back(frame->second.origin);
    for (const std::string& m : s.markers)
      skeleton.markers.push_back(MarkerAttachment{m, static_cast<int>(skeleton.segments.size()) - 1,
                                                  *means.Find(m) - origin.back()});
  }
  return skeleton;
}

}  // namespace

bool IsRestPoseModel(const Model& model) {
  for (const ModelSegment& s : model.segments)
    if (s.frame.method != FrameMethod::kWorld) return false;
  return !model.segments.empty();
}

RestPoseCalibration CalibrateRestPoseModel(const Model& model, const MarkerTrajectories& trial,
                                           const std::string& file,
                                           const SubjectMeasurements& measurements,
                                           const Cgm1CalibrationOptions& options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "Cgm1CalibrationOptions: " + problem);
  const MarkerIndex index(trial);
  CheckStaticMarkers(index, model.markers, file);
  const int last = StaticLastFrame(trial, options, file);
  const PointSet means = StaticMeanPoints(trial, index, options.first_frame, last);

  RestPoseCalibration out;
  out.summary.frames_used = last - options.first_frame + 1;
  Cgm1Subject subject;
  ResolveCgm1Measurements(measurements, MeasureStaticGeometry(means), options, &subject,
                          &out.summary);
  subject.functional_centres = options.functional_centres;
  PointSet points = means;
  const SegmentFrames frames = EvaluateModel(model, subject, &points);
  out.skeleton = RestSkeleton(model, frames, means, file);
  for (const Segment& s : out.skeleton.segments)
    if (s.parent >= 0)
      out.summary.computed.push_back(
          UsedMeasurement{s.name + " length", s.offset_in_parent.norm() * 1e3, "mm",
                          "its joint to " + out.skeleton.segments[s.parent].name + "'s"});
  out.summary.residuals =
      Cgm1StaticResiduals(model, trial, index, subject, options.first_frame, last);
  return out;
}

}  // namespace hamilton
