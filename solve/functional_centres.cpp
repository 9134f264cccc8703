#include "solve/functional_centres.h"

#include <cstdio>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/rigid_fit.h"
#include "solve/model_evaluate.h"
#include "solve/static_trial.h"

namespace hamilton {

namespace {

std::string MethodName(PointMethod m) {
  switch (m) {
    case PointMethod::kMidpoint:
      return "midpoint";
    case PointMethod::kChord:
      return "chord";
    case PointMethod::kDavis:
      return "davis";
    case PointMethod::kAlongAxis:
      return "along_axis";
    case PointMethod::kWandNormal:
      return "wand_normal";
    case PointMethod::kPlaneNormal:
      return "plane_normal";
    case PointMethod::kInterpolate:
      return "interpolate";
    case PointMethod::kHarrington:
      return "harrington";
    case PointMethod::kScore:
      return "score";
  }
  return "";
}

// The child's reference positions: the static means when the static trial has every one of its
// markers, else the first frame of the first trial that has them all (a cluster worn for the
// functional trials only). Any pose of a rigid cluster serves, the same one for every trial.
PointSet ChildReference(const std::vector<std::string>& markers, const PointSet& static_means,
                        const std::vector<FunctionalTrial>& trials) {
  bool in_static = true;
  for (const std::string& m : markers) in_static = in_static && static_means.Has(m);
  if (in_static) return static_means;
  for (const FunctionalTrial& t : trials) {
    const MarkerIndex index(t.markers);
    for (int f = 0; f < t.markers.num_frames; ++f) {
      const PointSet frame(t.markers, index, f);  // refers to `index`: copied out below
      bool all = true;
      for (const std::string& m : markers) all = all && frame.Has(m);
      if (!all) continue;
      PointSet out;
      for (const std::string& m : markers) out.Set(m, frame.At(m));
      return out;
    }
  }
  return static_means;  // SegmentMotion then fits what it can and the frame count says the rest
}

void CheckLabels(const FunctionalTrial& t, const MarkerIndex& index,
                 const std::vector<std::string>& markers, const std::string& point,
                 const std::string& segment) {
  const size_t present = markers.size() - index.Missing(markers).size();
  if (present < 3)
    throw InputError(t.file, "POINT:LABELS",
                     "SCoRE for " + point + " needs at least 3 markers moving with " + segment +
                         " (" + JoinNames(markers) + "); the trial has " + std::to_string(present));
}

// Both segments' motion over every trial, the frames where both were fitted.
void PooledMotion(const ModelPoint& p, const std::vector<FunctionalTrial>& trials,
                  const FunctionalCentreSummary& s, const PointSet& parent_reference,
                  const PointSet& child_reference, std::vector<Rigid3d>* parent,
                  std::vector<Rigid3d>* child) {
  for (const FunctionalTrial& t : trials) {
    const MarkerIndex index(t.markers);
    CheckLabels(t, index, s.parent_markers, p.name, p.segment);
    CheckLabels(t, index, s.child_markers, p.name, p.child);
    const auto pm = SegmentMotion(t.markers, index, s.parent_markers, parent_reference);
    const auto cm = SegmentMotion(t.markers, index, s.child_markers, child_reference);
    for (size_t f = 0; f < pm.size(); ++f)
      if (pm[f] && cm[f]) {
        parent->push_back(*pm[f]);
        child->push_back(*cm[f]);
      }
  }
}

std::string TrialNames(const std::vector<FunctionalTrial>& trials) {
  std::vector<std::string> names;
  for (const FunctionalTrial& t : trials) names.push_back(t.file);
  return JoinNames(names);
}

// One score point over the trials: its centre in `centres` (parent frame) unless a hinge's trials
// do not flex it. The static pose is evaluated with the centres found so far, so that a knee's
// parent frame (the thigh's, its origin the hip) has the functional hip.
void ScorePoint(const Model& model, const ModelPoint& p, const Cgm1Subject& subject,
                const PointSet& static_means, const std::vector<FunctionalTrial>& trials,
                const ScoreOptions& options, std::map<std::string, Eigen::Vector3d>* centres,
                FunctionalCentreSummary* s) {
  Cgm1Subject so_far = subject;
  so_far.functional_centres = *centres;
  PointSet points = static_means;
  const SegmentFrames frames = EvaluateModel(model, so_far, &points);
  const std::optional<Eigen::Vector3d> fallback = points.Find(p.name);
  std::vector<Rigid3d> parent, child;
  PooledMotion(p, trials, *s, static_means, ChildReference(s->child_markers, static_means, trials),
               &parent, &child);
  if (p.hinge) {
    CheckInput(fallback.has_value(), TrialNames(trials), "SCoRE " + p.name,
               "the static trial does not give the fallback " + p.name + " (the hinge's guess)");
    s->score = ScoreHingeCentre(parent, child, *fallback, options);
    if (!s->score.ok) {  // a trial of the hips alone: the knee keeps its fallback
      s->not_functional_because = s->score.message;
      return;
    }
  } else {
    s->score = ScoreJointCentre(parent, child, options);
    if (!s->score.ok) throw InputError(TrialNames(trials), "SCoRE " + p.name, s->score.message);
  }
  const auto frame = frames.find(p.segment);
  CheckInput(frame != frames.end(), TrialNames(trials), "SCoRE " + p.name,
             "the static trial does not give " + p.segment + "'s frame");
  s->functional = true;
  s->from_fallback_mm = fallback ? (s->score.centre_in_parent - *fallback).norm() * 1e3
                                 : std::numeric_limits<double>::quiet_NaN();
  (*centres)[p.name] =
      frame->second.axes.transpose() * (s->score.centre_in_parent - frame->second.origin);
}

}  // namespace

std::vector<std::optional<Rigid3d>> SegmentMotion(const MarkerTrajectories& trial,
                                                  const MarkerIndex& index,
                                                  const std::vector<std::string>& markers,
                                                  const PointSet& reference) {
  std::vector<std::optional<Rigid3d>> out(static_cast<size_t>(trial.num_frames));
  for (int f = 0; f < trial.num_frames; ++f) {
    std::vector<Eigen::Vector3d> from, to;
    for (const std::string& m : markers) {
      const int column = index.Find(m);
      const std::optional<Eigen::Vector3d> r = reference.Find(m);
      if (column < 0 || !r || !trial.Valid(f, column)) continue;
      from.push_back(*r);
      to.push_back(trial.At(f, column));
    }
    out[f] = FitRigid(from, to);
  }
  return out;
}

std::vector<std::string> ScoreMarkers(const Model& model, const ModelPoint& p, bool parent) {
  const std::vector<std::string>& listed = parent ? p.parent_markers : p.child_markers;
  if (!listed.empty()) return listed;
  return model.segments[model.FindSegment(parent ? p.segment : p.child)].markers;
}

std::vector<FunctionalCentreSummary> FindFunctionalCentres(
    const Model& model, const Cgm1Subject& subject, const PointSet& static_means,
    const std::vector<FunctionalTrial>& trials, const ScoreOptions& options,
    std::map<std::string, Eigen::Vector3d>* centres) {
  std::vector<FunctionalCentreSummary> out;
  for (int node : model.order) {  // each point after what it uses
    if (node < 0 || model.points[node].method != PointMethod::kScore) continue;
    const ModelPoint& p = model.points[node];
    FunctionalCentreSummary s;
    s.point = p.name;
    s.parent = p.segment;
    s.child = p.child;
    s.hinge = p.hinge;
    s.fallback = MethodName(p.fallback[0].method);
    s.parent_markers = ScoreMarkers(model, p, true);
    s.child_markers = ScoreMarkers(model, p, false);
    if (!trials.empty()) ScorePoint(model, p, subject, static_means, trials, options, centres, &s);
    out.push_back(s);
  }
  return out;
}

std::string FormatFunctionalCentres(const std::vector<FunctionalCentreSummary>& summaries) {
  std::ostringstream out;
  for (const FunctionalCentreSummary& s : summaries) {
    char line[400];
    if (s.functional)
      std::snprintf(line, sizeof(line),
                    "  %-6s SCoRE%s (%s / %s): %d frames, residual %.2f mm RMS, rotation ranges "
                    "%.1f, %.1f, %.1f deg; %.1f mm from %s\n",
                    s.point.c_str(), s.hinge ? " hinge" : "", s.parent.c_str(), s.child.c_str(),
                    s.score.frames, s.score.residual_rms_mm, s.score.range_deg[0],
                    s.score.range_deg[1], s.score.range_deg[2], s.from_fallback_mm,
                    s.fallback.c_str());
    else if (!s.not_functional_because.empty())
      std::snprintf(line, sizeof(line), "  %-6s %s, the model's fallback (functional trials: %s)\n",
                    s.point.c_str(), s.fallback.c_str(), s.not_functional_because.c_str());
    else
      std::snprintf(line, sizeof(line), "  %-6s %s, the model's fallback (no functional trial)\n",
                    s.point.c_str(), s.fallback.c_str());
    out << line;
  }
  return out.str();
}

}  // namespace hamilton
