#include "reconstruct/labelling_any_pose.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/rigid_fit.h"

namespace hamilton {

std::string AnyPoseOptions::Check() const {
  if (const std::string problem = segment.Check(); !problem.empty()) return problem;
  if (!(joint_gate_m > 0.0)) return "any_pose.joint_gate_m must be positive";
  if (!(reach_slack_m >= 0.0)) return "any_pose.reach_slack_m must not be negative";
  if (!(rotation_penalty >= 0.0 && rotation_penalty < 1.0))
    return "any_pose.rotation_penalty must be in [0, 1)";
  if (!(chain_tolerance_m > 0.0)) return "any_pose.chain_tolerance_m must be positive";
  if (!(chain_rest_share >= 0.0)) return "any_pose.chain_rest_share must not be negative";
  if (!(chain_margin >= 0.0)) return "any_pose.chain_margin must not be negative";
  if (max_search_nodes < 1) return "any_pose.max_search_nodes must be at least 1";
  return "";
}

namespace {

using Points = std::vector<Eigen::Vector3d>;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The skeleton's markers grouped by segment, and each segment's children.
struct Layout {
  std::vector<std::vector<int>> markers;   // per segment: indices into skeleton.markers
  std::vector<std::vector<int>> children;  // per segment
};

Layout MakeLayout(const Skeleton& skeleton) {
  Layout layout;
  layout.markers.resize(skeleton.segments.size());
  layout.children.resize(skeleton.segments.size());
  for (size_t m = 0; m < skeleton.markers.size(); ++m)
    layout.markers[skeleton.markers[m].segment].push_back(static_cast<int>(m));
  for (size_t s = 1; s < skeleton.segments.size(); ++s)
    layout.children[skeleton.segments[s].parent].push_back(static_cast<int>(s));
  return layout;
}

bool FewMarkers(const Layout& layout, int segment) {
  const size_t n = layout.markers[segment].size();
  return n >= 1 && n < 3;
}

// A hypothesis of a segment with three or more markers, and its worth in the search.
struct Candidate {
  SegmentHypothesis hypothesis;
  std::vector<int> points;  // the points it uses
  double value = 0.0;       // markers matched and supported, less a small RMS penalty
};

// Markers of 1- and 2-marker neighbours found at their exact distance from the joint that
// `world_from_segment` shares with them, among the points the hypothesis does not use.
int Support(const Skeleton& skeleton, const Layout& layout, int segment,
            const Rigid3d& world_from_segment, const std::vector<int>& used, const Points& points,
            double tolerance) {
  struct Probe {
    Eigen::Vector3d joint;
    double distance;
  };
  std::vector<Probe> probes;
  const Segment& self = skeleton.segments[segment];
  if (self.parent >= 0 && FewMarkers(layout, self.parent))
    for (int m : layout.markers[self.parent])
      probes.push_back({world_from_segment.translation,
                        (skeleton.markers[m].offset_in_segment - self.offset_in_parent).norm()});
  for (int child : layout.children[segment]) {
    if (!FewMarkers(layout, child)) continue;
    const Eigen::Vector3d joint = world_from_segment * skeleton.segments[child].offset_in_parent;
    for (int m : layout.markers[child])
      probes.push_back({joint, skeleton.markers[m].offset_in_segment.norm()});
  }
  int support = 0;
  for (const Probe& probe : probes)
    for (size_t i = 0; i < points.size(); ++i)
      if (std::find(used.begin(), used.end(), static_cast<int>(i)) == used.end() &&
          std::abs((points[i] - probe.joint).norm() - probe.distance) <= tolerance) {
        ++support;
        break;
      }
  return support;
}

// The joint test of labelling_any_pose.h for `segment` at world_from_segment against its nearest
// ancestor with a pose: nullopt when it fails, else the penalty for the rotation from that
// ancestor (0 without one).
std::optional<double> JointPenalty(const Skeleton& skeleton,
                                   const std::vector<std::optional<Rigid3d>>& pose, int segment,
                                   const Rigid3d& world_from_segment,
                                   const AnyPoseOptions& options) {
  int child = segment, t = skeleton.segments[segment].parent;
  double reach = 0.0;
  while (t >= 0 && !pose[t]) {
    reach += skeleton.segments[child].offset_in_parent.norm();
    child = t;
    t = skeleton.segments[t].parent;
  }
  if (t < 0) return 0.0;
  const Eigen::Vector3d joint = *pose[t] * skeleton.segments[child].offset_in_parent;
  const double distance = (world_from_segment.translation - joint).norm();
  if (distance > (child == segment ? options.joint_gate_m : reach + options.reach_slack_m))
    return std::nullopt;
  return options.rotation_penalty * world_from_segment.rotation.angularDistance(pose[t]->rotation) /
         M_PI;
}

// Step 2 of labelling_any_pose.h: one hypothesis or none per segment with three or more markers.
class PoseSearch {
 public:
  PoseSearch(const Skeleton& skeleton, const Layout& layout, const Points& points,
             const AnyPoseOptions& options)
      : skeleton_(skeleton),
        layout_(layout),
        options_(options),
        used_(points.size(), 0),
        pose_(skeleton.segments.size()) {
    for (size_t s = 0; s < skeleton.segments.size(); ++s) {
      if (layout.markers[s].size() < 3) continue;
      Points offsets;
      for (int m : layout.markers[s]) offsets.push_back(skeleton.markers[m].offset_in_segment);
      std::vector<Candidate> candidates;
      for (SegmentHypothesis& h : MatchSegment(offsets, points, options.segment)) {
        Candidate c;
        for (int i : h.point_of_marker)
          if (i >= 0) c.points.push_back(i);
        const int support = Support(skeleton, layout, static_cast<int>(s), h.world_from_segment,
                                    c.points, points, options.chain_tolerance_m);
        c.value = h.matched + support - 0.05 * h.rms_m / options.segment.gate_m;
        c.hypothesis = std::move(h);
        candidates.push_back(std::move(c));
      }
      std::sort(candidates.begin(), candidates.end(),
                [](const Candidate& x, const Candidate& y) { return x.value > y.value; });
      order_.push_back(static_cast<int>(s));
      candidates_.push_back(std::move(candidates));
    }
    // bound_[k]: the most the segments from k on can still add.
    bound_.assign(order_.size() + 1, 0.0);
    for (int k = static_cast<int>(order_.size()) - 1; k >= 0; --k)
      bound_[k] = bound_[k + 1] + (candidates_[k].empty() ? 0.0 : candidates_[k].front().value);
    choice_.assign(order_.size(), -1);
  }

  // The chosen hypothesis per segment (nullptr: none).
  std::vector<const SegmentHypothesis*> Run(long* nodes) {
    Search(0, 0.0);
    *nodes = nodes_;
    std::vector<const SegmentHypothesis*> chosen(skeleton_.segments.size(), nullptr);
    for (size_t k = 0; k < order_.size(); ++k)
      if (best_choice_.size() == order_.size() && best_choice_[k] >= 0)
        chosen[order_[k]] = &candidates_[k][best_choice_[k]].hypothesis;
    return chosen;
  }

 private:
  bool Free(const Candidate& c) const {
    return std::none_of(c.points.begin(), c.points.end(), [&](int i) { return used_[i]; });
  }

  void Search(size_t k, double score) {
    if (++nodes_ > options_.max_search_nodes) return;
    if (score + bound_[k] <= best_score_) return;
    if (k == order_.size()) {
      best_score_ = score;
      best_choice_ = choice_;
      return;
    }
    const int segment = order_[k];
    for (size_t c = 0; c < candidates_[k].size(); ++c) {
      const Candidate& candidate = candidates_[k][c];
      if (!Free(candidate)) continue;
      const std::optional<double> penalty = JointPenalty(
          skeleton_, pose_, segment, candidate.hypothesis.world_from_segment, options_);
      if (!penalty) continue;
      for (int i : candidate.points) used_[i] = 1;
      pose_[segment] = candidate.hypothesis.world_from_segment;
      choice_[k] = static_cast<int>(c);
      Search(k + 1, score + candidate.value - *penalty);
      for (int i : candidate.points) used_[i] = 0;
      pose_[segment].reset();
      choice_[k] = -1;
    }
    Search(k + 1, score);
  }

  const Skeleton& skeleton_;
  const Layout& layout_;
  const AnyPoseOptions& options_;
  std::vector<int> order_;                          // segments with three or more markers
  std::vector<std::vector<Candidate>> candidates_;  // per order_ entry, best first
  std::vector<double> bound_;
  std::vector<char> used_;                    // points taken on the current path
  std::vector<std::optional<Rigid3d>> pose_;  // per segment, on the current path
  std::vector<int> choice_, best_choice_;
  double best_score_ = -kInf;
  long nodes_ = 0;
};

// A distance constraint of chain matching: the marker lies `distance` from `center`.
struct Constraint {
  Eigen::Vector3d center;
  double distance;
  double tolerance;
  bool exact;  // not through a segment taken at rest
};

// Step 3 of labelling_any_pose.h.
class ChainMatcher {
 public:
  // wanted: one flag per skeleton marker, those that may be matched (nullptr: all).
  ChainMatcher(const Skeleton& skeleton, const Layout& layout, const Points& points,
               const AnyPoseOptions& options, const std::vector<char>* wanted, AnyPoseFit* fit)
      : skeleton_(skeleton),
        layout_(layout),
        points_(points),
        options_(options),
        wanted_(wanted),
        fit_(fit) {
    used_.assign(points.size(), 0);
    for (int i : fit->point_of_marker)
      if (i >= 0) used_[i] = 1;
  }

  void Run() {
    while (MatchOne()) ++fit_->chain_matched;
  }

 private:
  std::vector<Constraint> Constraints(int marker) const {
    const MarkerAttachment& m = skeleton_.markers[marker];
    const Segment& u = skeleton_.segments[m.segment];
    const auto& pose = fit_->world_from_segment;
    const double tol = options_.chain_tolerance_m;
    std::vector<Constraint> out;
    if (u.parent >= 0 && pose[u.parent]) {
      out.push_back({*pose[u.parent] * u.offset_in_parent, m.offset_in_segment.norm(), tol, true});
    } else if (u.parent > 0) {
      const Segment& p = skeleton_.segments[u.parent];
      if (pose[p.parent])
        out.push_back({*pose[p.parent] * (p.offset_in_parent + u.offset_in_parent),
                       m.offset_in_segment.norm(),
                       tol + options_.chain_rest_share * u.offset_in_parent.norm(), false});
    }
    for (int c : layout_.children[m.segment])
      if (pose[c])
        out.push_back({pose[c]->translation,
                       (m.offset_in_segment - skeleton_.segments[c].offset_in_parent).norm(), tol,
                       true});
    for (int other : layout_.markers[m.segment]) {
      const int i = fit_->point_of_marker[other];
      if (other == marker || i < 0) continue;
      out.push_back({points_[i],
                     (m.offset_in_segment - skeleton_.markers[other].offset_in_segment).norm(), tol,
                     true});
    }
    return out;
  }

  // RMS of the constraints' errors in tolerances; inf when one fails or none is exact.
  static double Cost(const std::vector<Constraint>& constraints, const Eigen::Vector3d& p) {
    double sum = 0.0;
    bool exact = false;
    for (const Constraint& c : constraints) {
      const double e = ((p - c.center).norm() - c.distance) / c.tolerance;
      if (std::abs(e) > 1.0) return kInf;
      sum += e * e;
      exact = exact || c.exact;
    }
    return exact ? std::sqrt(sum / constraints.size()) : kInf;
  }

  // Takes the best unambiguous (marker, point) match; false when there is none.
  bool MatchOne() {
    const int num_markers = static_cast<int>(skeleton_.markers.size());
    const int num_points = static_cast<int>(points_.size());
    Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(num_markers, num_points, kInf);
    for (int m = 0; m < num_markers; ++m) {
      if (fit_->point_of_marker[m] >= 0 || fit_->world_from_segment[skeleton_.markers[m].segment])
        continue;
      const std::vector<Constraint> constraints = Constraints(m);
      if (constraints.empty()) continue;
      for (int i = 0; i < num_points; ++i)
        if (!used_[i]) cost(m, i) = Cost(constraints, points_[i]);
    }
    int best_m = -1, best_i = -1;
    double best = kInf;
    for (int m = 0; m < num_markers; ++m)
      for (int i = 0; i < num_points; ++i) {
        const double c = cost(m, i);
        if (wanted_ && !(*wanted_)[m]) continue;
        if (!(c < best)) continue;
        bool clear = true;
        for (int j = 0; j < num_points && clear; ++j)
          if (j != i && cost(m, j) < c + options_.chain_margin) clear = false;
        for (int n = 0; n < num_markers && clear; ++n)
          if (n != m && cost(n, i) < c + options_.chain_margin) clear = false;
        if (!clear) continue;
        best = c;
        best_m = m;
        best_i = i;
      }
    if (best_m < 0) return false;
    fit_->point_of_marker[best_m] = best_i;
    used_[best_i] = 1;
    return true;
  }

  const Skeleton& skeleton_;
  const Layout& layout_;
  const Points& points_;
  const AnyPoseOptions& options_;
  const std::vector<char>* wanted_;
  AnyPoseFit* fit_;
  std::vector<char> used_;
};

// Kabsch pose of every segment with three or more labelled markers.
void PoseLabelledSegments(const Skeleton& skeleton, const Layout& layout, const Points& points,
                          AnyPoseFit* fit) {
  for (size_t s = 0; s < skeleton.segments.size(); ++s) {
    Points from, to;
    for (int m : layout.markers[s])
      if (fit->point_of_marker[m] >= 0) {
        from.push_back(skeleton.markers[m].offset_in_segment);
        to.push_back(points[fit->point_of_marker[m]]);
      }
    if (from.size() >= 3) fit->world_from_segment[s] = FitRigid(from, to);
  }
}

// Segments of three or more markers, all of them unlabelled and wanted, posed by segment matching
// among the points no marker holds, when exactly one hypothesis passes the joint test against
// the posed ancestors (mirror twins on the other side hold their points already).
void PoseFreeSegments(const Skeleton& skeleton, const Layout& layout, const Points& points,
                      const std::vector<char>& wanted, const AnyPoseOptions& options,
                      AnyPoseFit* fit) {
  std::vector<char> held(points.size(), 0);
  for (int i : fit->point_of_marker)
    if (i >= 0) held[i] = 1;
  for (size_t s = 0; s < skeleton.segments.size(); ++s) {
    const std::vector<int>& markers = layout.markers[s];
    if (markers.size() < 3 || fit->world_from_segment[s]) continue;
    if (std::any_of(markers.begin(), markers.end(),
                    [&](int m) { return !wanted[m] || fit->point_of_marker[m] >= 0; }))
      continue;
    Points offsets, free;
    std::vector<int> index;  // free point -> point
    for (int m : markers) offsets.push_back(skeleton.markers[m].offset_in_segment);
    for (size_t i = 0; i < points.size(); ++i)
      if (!held[i]) {
        free.push_back(points[i]);
        index.push_back(static_cast<int>(i));
      }
    const SegmentHypothesis* found = nullptr;
    int consistent = 0;
    const std::vector<SegmentHypothesis> hypotheses = MatchSegment(offsets, free, options.segment);
    for (const SegmentHypothesis& h : hypotheses)
      if (JointPenalty(skeleton, fit->world_from_segment, static_cast<int>(s), h.world_from_segment,
                       options)) {
        found = found ? found : &h;
        ++consistent;
      }
    if (consistent != 1) continue;
    fit->world_from_segment[s] = found->world_from_segment;
    for (size_t k = 0; k < markers.size(); ++k) {
      if (found->point_of_marker[k] < 0) continue;
      fit->point_of_marker[markers[k]] = index[found->point_of_marker[k]];
      held[index[found->point_of_marker[k]]] = 1;
      ++fit->chain_matched;
    }
  }
}

}  // namespace

AnyPoseFit FitAnyPose(const Skeleton& skeleton, const Points& points,
                      const AnyPoseOptions& options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "FitAnyPose: " + problem);
  const Layout layout = MakeLayout(skeleton);
  const size_t num_markers = skeleton.markers.size();
  AnyPoseFit fit;
  fit.point_of_marker.assign(num_markers, -1);
  fit.world_from_segment.assign(skeleton.segments.size(), std::nullopt);
  fit.anchor.assign(num_markers, Eigen::Vector3d::Zero());
  fit.anchored.assign(num_markers, 0);

  PoseSearch search(skeleton, layout, points, options);
  const std::vector<const SegmentHypothesis*> chosen = search.Run(&fit.search_nodes);
  double sum_sq = 0.0;
  int posed_markers = 0;
  for (size_t s = 0; s < chosen.size(); ++s) {
    if (!chosen[s]) continue;
    ++fit.posed_segments;
    fit.world_from_segment[s] = chosen[s]->world_from_segment;
    const std::vector<int>& markers = layout.markers[s];
    for (size_t k = 0; k < markers.size(); ++k) {
      const int i = chosen[s]->point_of_marker[k];
      fit.anchor[markers[k]] =
          chosen[s]->world_from_segment * skeleton.markers[markers[k]].offset_in_segment;
      fit.anchored[markers[k]] = 1;
      if (i < 0) continue;
      fit.point_of_marker[markers[k]] = i;
      sum_sq += (fit.anchor[markers[k]] - points[i]).squaredNorm();
      ++posed_markers;
    }
  }
  fit.rms_m = posed_markers > 0 ? std::sqrt(sum_sq / posed_markers) : 0.0;
  ChainMatcher(skeleton, layout, points, options, nullptr, &fit).Run();
  for (size_t m = 0; m < num_markers; ++m) {
    if (fit.point_of_marker[m] < 0) continue;
    fit.anchor[m] = points[fit.point_of_marker[m]];
    fit.anchored[m] = 1;
    ++fit.matched;
  }
  return fit;
}

int LabelByChain(const Skeleton& skeleton, const Points& points, const std::vector<char>& wanted,
                 const AnyPoseOptions& options, std::vector<int>* point_of_marker) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "LabelByChain: " + problem);
  CheckArgument(point_of_marker->size() == skeleton.markers.size() &&
                    wanted.size() == skeleton.markers.size(),
                "LabelByChain: one entry per marker is needed");
  const Layout layout = MakeLayout(skeleton);
  AnyPoseFit fit;
  fit.point_of_marker = *point_of_marker;
  fit.world_from_segment.assign(skeleton.segments.size(), std::nullopt);
  PoseLabelledSegments(skeleton, layout, points, &fit);
  PoseFreeSegments(skeleton, layout, points, wanted, options, &fit);
  ChainMatcher(skeleton, layout, points, options, &wanted, &fit).Run();
  *point_of_marker = fit.point_of_marker;
  return fit.chain_matched;
}

}  // namespace hamilton
