#include "solve/cgm1_ik.h"

#include <utility>

#include "solve/marker_frame.h"

namespace hamilton {

namespace {

// For each of the model's joint centres, the rigid segment whose origin it is (-1 if none).
std::vector<int> JointCentreSegments(const Model& model, const Cgm1RigidSkeleton& rigid) {
  std::vector<int> out;
  for (const std::string& point : model.joint_centres) {
    int found = -1;
    for (const ModelSegment& s : model.segments)
      if (s.frame.origin == point)
        if (const std::optional<int> i = rigid.skeleton.FindSegment(s.name)) found = *i;
    out.push_back(found);
  }
  return out;
}

// The fitted markers and the rigid segments' origins (under their origin points' names).
PointSet FittedPoints(const Model& model, const Cgm1RigidSkeleton& rigid, const SkeletonPose& pose,
                      const std::vector<Rigid3d>& world) {
  PointSet points;
  const std::vector<Eigen::Vector3d> markers = MarkerPositions(rigid.skeleton, pose);
  for (size_t m = 0; m < markers.size(); ++m)
    points.Set(rigid.skeleton.markers[m].name, markers[m]);
  for (const ModelSegment& s : model.segments)
    if (const std::optional<int> i = rigid.skeleton.FindSegment(s.name))
      points.Set(s.frame.origin, world[*i].translation);
  return points;
}

SegmentFrames FittedFrames(const Model& model, const Cgm1Subject& subject,
                           const Cgm1RigidSkeleton& rigid, const SkeletonPose& pose) {
  const std::vector<Rigid3d> world = ForwardKinematics(rigid.skeleton, pose);
  SegmentFrames frames = AnatomicalFrames(rigid, world);
  const PointSet points = FittedPoints(model, rigid, pose, world);
  for (const ModelSegment& s : model.segments)
    if (s.frame.method == FrameMethod::kDirection)
      if (const std::optional<SegmentFrame> f =
              EvaluateModelFrame(s.frame, subject, points, frames))
        frames[s.name] = *f;
  return frames;
}

// The trajectories with their labels' subject prefixes removed.
MarkerTrajectories Bare(MarkerTrajectories t) {
  t.labels = BareMarkerLabels(std::move(t.labels));
  return t;
}

SolveOptions Limited(const Model& model, const Cgm1RigidSkeleton& rigid, SolveOptions options) {
  if (options.ik.joint_limits.empty()) options.ik.joint_limits = Cgm1JointLimits(model, rigid);
  return options;
}

// Frame f of *k from the solved pose: the angles (wrapped toward *previous) and joint centres.
void StoreFittedFrame(const Model& model, const Cgm1Subject& subject,
                      const Cgm1RigidSkeleton& rigid, const std::vector<int>& centres,
                      const SkeletonPose& pose, int f, std::vector<Eigen::Vector3d>* previous,
                      Cgm1Kinematics* k) {
  const std::vector<Rigid3d> world = ForwardKinematics(rigid.skeleton, pose);
  StoreModelAngles(model, FittedFrames(model, subject, rigid, pose), f, previous, k);
  ++k->summary.frames_with_pelvis;
  for (size_t i = 0; i < centres.size(); ++i)
    if (centres[i] >= 0)
      k->points[static_cast<size_t>(f) * centres.size() + i] = world[centres[i]].translation;
}

}  // namespace

std::vector<IkJointLimit> Cgm1JointLimits(const Model& model, const Cgm1RigidSkeleton& rigid) {
  constexpr double kRadPerDeg = M_PI / 180.0;
  std::vector<IkJointLimit> out;
  for (const ModelSegment& s : model.segments) {
    const std::optional<int> segment = rigid.skeleton.FindSegment(s.name);
    if (!s.limits || !segment) continue;
    IkJointLimit limit;
    limit.segment = *segment;
    for (const AnatomicalAttachment& a : rigid.anatomical) {
      if (a.segment == s.name) limit.axes = a.axes;
      if (a.segment == s.parent) limit.parent_axes = a.axes;
    }
    if (s.limits->swing_twist) {
      limit.kind = IkJointLimit::Kind::kSwingTwist;
      limit.twist_axis = s.limits->twist_axis;
      limit.swing_max_rad = kRadPerDeg * s.limits->swing_deg;
      limit.twist_min_rad = kRadPerDeg * s.limits->twist_deg[0];
      limit.twist_max_rad = kRadPerDeg * s.limits->twist_deg[1];
    } else {
      limit.sequence = s.limits->sequence;
      for (int c = 0; c < 3; ++c) {
        limit.min_rad[c] = kRadPerDeg * s.limits->min_deg[c];
        limit.max_rad[c] = kRadPerDeg * s.limits->max_deg[c];
      }
    }
    out.push_back(limit);
  }
  return out;
}

SolveOptions Cgm1IkSolveOptions() {
  SolveOptions options;
  options.ik.rest_prior_m_per_rad = 0.0;
  options.restart_refinements = 100;
  return options;
}

Cgm1IkResult SolveCgm1Ik(const Model& model, const Cgm1Subject& subject,
                         const Cgm1RigidSkeleton& rigid, const MarkerTrajectories& trajectories,
                         const SolveOptions& options) {
  const MarkerTrajectories bare = Bare(trajectories);
  const MarkerIndex index(bare);
  const TakeSolution solution = SolveTake(rigid.skeleton, bare, Limited(model, rigid, options));
  Cgm1IkResult out;
  out.ik = solution.summary;
  out.kinematics = EmptyKinematics(model, bare.num_frames);
  Cgm1Kinematics& k = out.kinematics;
  k.progression = FindProgressionFrame(bare, index);
  const std::vector<int> centres = JointCentreSegments(model, rigid);
  std::vector<Eigen::Vector3d> previous(model.angles.size(), Eigen::Vector3d::Zero());
  for (int f = 0; f < bare.num_frames; ++f)
    if (solution.frames[f].solved)
      StoreFittedFrame(model, subject, rigid, centres, solution.poses[f], f, &previous, &k);
  ListModelMarkers(model, bare, index, &k.summary);
  return out;
}

Cgm1IkStream::Cgm1IkStream(const Model& model, const Cgm1Subject& subject,
                           const Cgm1RigidSkeleton& rigid, const std::vector<std::string>& labels,
                           const ProgressionFrame& progression, const SolveOptions& options)
    : model_(model),
      subject_(subject),
      rigid_(rigid),
      progression_(progression),
      centres_(JointCentreSegments(model, rigid)),
      solver_(rigid.skeleton, BareMarkerLabels(labels), Limited(model, rigid, options)),
      previous_(model.angles.size(), Eigen::Vector3d::Zero()) {}

Cgm1Kinematics Cgm1IkStream::Kinematics(const std::vector<SkeletonPose>& poses,
                                        const std::vector<IkFrameSummary>& frames) {
  Cgm1Kinematics k = EmptyKinematics(model_, static_cast<int>(poses.size()));
  k.progression = progression_;
  for (size_t f = 0; f < poses.size(); ++f)
    if (frames[f].solved)
      StoreFittedFrame(model_, subject_, rigid_, centres_, poses[f], static_cast<int>(f),
                       &previous_, &k);
  return k;
}

Cgm1Kinematics Cgm1IkStream::Solve(const MarkerTrajectories& chunk) {
  std::vector<SkeletonPose> poses;
  std::vector<IkFrameSummary> frames;
  solver_.Solve(chunk, &poses, &frames);  // the labels were matched when solver_ was made
  return Kinematics(poses, frames);
}

Cgm1Kinematics Cgm1IkStream::Finish(SolveSummary* summary) {
  std::vector<SkeletonPose> poses;
  std::vector<IkFrameSummary> frames;
  *summary = solver_.Finish(&poses, &frames);
  return Kinematics(poses, frames);
}

}  // namespace hamilton
