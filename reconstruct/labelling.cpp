#include "reconstruct/labelling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>

#include <Eigen/Geometry>

#include "core/error.h"
#include "core/rigid_fit.h"
#include "reconstruct/assignment.h"

namespace hamilton {

std::string LabellingOptions::Check() const {
  if (tpose_search_frames < 1) return "labelling.tpose_search_frames must be at least 1";
  if (yaw_hypotheses < 1) return "labelling.yaw_hypotheses must be at least 1";
  if (icp_iterations < 1) return "labelling.icp_iterations must be at least 1";
  if (!(tpose_gate_m > 0.0)) return "labelling.tpose_gate_m must be positive";
  if (!(relabel_gate_m > 0.0)) return "labelling.relabel_gate_m must be positive";
  if (!(relabel_gate_growth_mps >= 0.0))
    return "labelling.relabel_gate_growth_mps must not be negative";
  if (!(relabel_max_gate_m >= relabel_gate_m))
    return "labelling.relabel_max_gate_m must be at least relabel_gate_m";
  if (!(ambiguity_factor >= 1.0)) return "labelling.ambiguity_factor must be at least 1";
  if (!(ambiguity_margin_m >= 0.0)) return "labelling.ambiguity_margin_m must not be negative";
  if (min_track_frames < 1) return "labelling.min_track_frames must be at least 1";
  if (!(min_rigid_spread_m >= 0.0)) return "labelling.min_rigid_spread_m must not be negative";
  if (!(rigid_distance_gate_m > 0.0)) return "labelling.rigid_distance_gate_m must be positive";
  if (!(auto_min_share >= 0.0 && auto_min_share <= 1.0))
    return "labelling.auto_min_share must be in [0, 1]";
  return any_pose.Check();
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The template fits (ICP steps and the T-pose anchors) take whatever the matched points give, near
// collinear or not: no spread check.
const RigidFitOptions kNoSpreadCheck{.min_spread_ratio = 0.0};

struct TemplateFit {
  std::vector<int> point_of_marker;  // index into the points, -1 unmatched
  double cost = kInf;
  double rms_m = 0.0;
  int matched = 0;
  double yaw_rad = 0.0;
};

Eigen::Vector3d Mean(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) sum += p;
  return points.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(points.size()));
}

std::vector<int> MatchTemplate(const std::vector<Eigen::Vector3d>& markers,
                               const std::vector<Eigen::Vector3d>& points,
                               const Rigid3d& world_from_template, double gate) {
  Eigen::MatrixXd cost(markers.size(), points.size());
  for (size_t i = 0; i < markers.size(); ++i) {
    const Eigen::Vector3d m = world_from_template * markers[i];
    for (size_t j = 0; j < points.size(); ++j) cost(i, j) = (m - points[j]).squaredNorm();
  }
  return SolveAssignment(cost, gate * gate);
}

// Rigid fit of the rest-pose template to one frame's points (see labelling.h).
TemplateFit FitTemplate(const std::vector<Eigen::Vector3d>& markers,
                        const std::vector<Eigen::Vector3d>& points,
                        const LabellingOptions& options) {
  const double gate = options.tpose_gate_m;
  const Eigen::Vector3d template_center = Mean(markers), points_center = Mean(points);
  TemplateFit best;
  // Coarse pass: every yaw scored by the nearest-neighbour cost after centring; ICP with optimal
  // matching refines the best few.
  std::vector<std::pair<double, int>> coarse;
  for (int h = 0; h < options.yaw_hypotheses; ++h) {
    const double yaw = 2.0 * std::numbers::pi * h / options.yaw_hypotheses;
    const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    double cost = 0.0;
    for (const Eigen::Vector3d& m : markers) {
      const Eigen::Vector3d p = q * (m - template_center) + points_center;
      double best_d2 = gate * gate * 4.0;
      for (const Eigen::Vector3d& point : points)
        best_d2 = std::min(best_d2, (p - point).squaredNorm());
      cost += best_d2;
    }
    coarse.emplace_back(cost, h);
  }
  std::sort(coarse.begin(), coarse.end());
  coarse.resize(std::min<size_t>(coarse.size(), 4));
  for (const auto& [coarse_cost, h] : coarse) {
    const double yaw = 2.0 * std::numbers::pi * h / options.yaw_hypotheses;
    Rigid3d x(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())),
              Eigen::Vector3d::Zero());
    x.translation = points_center - x.rotation * template_center;
    std::vector<int> match;
    for (int iteration = 0; iteration < options.icp_iterations; ++iteration) {
      std::vector<int> next = MatchTemplate(markers, points, x, gate);
      if (next == match) break;
      match = std::move(next);
      std::vector<Eigen::Vector3d> a, b;
      for (size_t i = 0; i < markers.size(); ++i)
        if (match[i] >= 0) {
          a.push_back(markers[i]);
          b.push_back(points[match[i]]);
        }
      const std::optional<Rigid3d> fit = FitRigid(a, b, kNoSpreadCheck);
      if (!fit) break;
      x = *fit;
    }
    match = MatchTemplate(markers, points, x, gate);
    double cost = 0.0, sum_sq = 0.0;
    int matched = 0;
    for (size_t i = 0; i < markers.size(); ++i) {
      if (match[i] < 0) {
        cost += gate * gate;
        continue;
      }
      const double d2 = (x * markers[i] - points[match[i]]).squaredNorm();
      cost += d2;
      sum_sq += d2;
      ++matched;
    }
    cost += gate * gate * static_cast<double>(points.size() - matched);
    if (cost < best.cost) {
      best.cost = cost;
      best.point_of_marker = match;
      best.matched = matched;
      best.rms_m = matched > 0 ? std::sqrt(sum_sq / matched) : 0.0;
      const Eigen::Vector3d forward = x.rotation * Eigen::Vector3d::UnitX();
      best.yaw_rad = std::atan2(forward.y(), forward.x());
    }
  }
  return best;
}

// Tree distance (number of joints) between every two segments.
std::vector<std::vector<int>> SegmentHops(const Skeleton& skeleton) {
  const int n = static_cast<int>(skeleton.segments.size());
  std::vector<int> depth(n, 0);
  for (int i = 1; i < n; ++i) depth[i] = depth[skeleton.segments[i].parent] + 1;
  std::vector<std::vector<int>> hops(n, std::vector<int>(n, 0));
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      int x = a, y = b, count = 0;
      while (x != y) {
        if (depth[x] >= depth[y]) {
          x = skeleton.segments[x].parent;
        } else {
          y = skeleton.segments[y].parent;
        }
        ++count;
      }
      hops[a][b] = count;
    }
  return hops;
}

class Labeller {
 public:
  Labeller(const Skeleton& skeleton, const std::vector<std::vector<FramePoint>>& frames,
           const std::vector<Track>& tracks, double rate_hz, const LabellingOptions& options)
      : skeleton_(skeleton),
        frames_(frames),
        tracks_(tracks),
        dt_(1.0 / rate_hz),
        options_(options),
        num_labels_(static_cast<int>(skeleton.markers.size())),
        num_frames_(static_cast<int>(frames.size())),
        hops_(SegmentHops(skeleton)),
        label_of_track_(tracks.size(), -1),
        holder_(num_labels_, std::vector<int>(num_frames_, -1)),
        anchor_(num_labels_, Eigen::Vector3d::Zero()),
        anchored_(num_labels_, 1),
        rigid_distance_(Eigen::MatrixXd::Constant(num_labels_, num_labels_,
                                                  std::numeric_limits<double>::quiet_NaN())) {
    const std::vector<Eigen::Vector3d> markers =
        MarkerPositions(skeleton_, SkeletonPose::Rest(skeleton_));
    for (int l = 0; l < num_labels_; ++l)
      for (int r = 0; r < num_labels_; ++r)
        if (skeleton_.markers[l].segment == skeleton_.markers[r].segment)
          rigid_distance_(l, r) = (markers[l] - markers[r]).norm();
  }

  std::vector<int> Run(LabellingSummary* summary);

 private:
  struct Prediction {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    int frames_unseen = 0;
    // Markers of the same segment seen now: their positions and rigid distances to the label.
    std::vector<std::pair<Eigen::Vector3d, double>> segment_mates;
  };

  bool Eligible(int t) const {
    return label_of_track_[t] < 0 && tracks_[t].NumObserved() >= options_.min_track_frames;
  }
  const Eigen::Vector3d& TrackPosition(int t, int f) const {
    return frames_[f][tracks_[t].PointAt(f)].position;
  }
  // The position of label l in frame f when a labelled track observes it there.
  const Eigen::Vector3d* LabelPosition(int l, int f) const {
    const int t = holder_[l][f];
    if (t < 0 || !tracks_[t].Has(f)) return nullptr;
    return &TrackPosition(t, f);
  }
  void Assign(int t, int l) {
    label_of_track_[t] = l;
    for (int f = tracks_[t].first_frame; f <= tracks_[t].last_frame(); ++f) holder_[l][f] = t;
  }
  bool FreeDuring(int l, int t) const {
    for (int f = tracks_[t].first_frame; f <= tracks_[t].last_frame(); ++f)
      if (holder_[l][f] >= 0) return false;
    return true;
  }
  int TPoseFrame() const;
  void EligiblePoints(int frame, std::vector<int>* track_of_point,
                      std::vector<Eigen::Vector3d>* points) const;
  void LabelTPose(int frame, LabellingSummary* summary);
  bool LabelAnyPose(int frame, LabellingSummary* summary);
  void LabelFirst(int frame, LabellingSummary* summary);
  std::optional<Prediction> Predict(int l, int f) const;
  void LabelFrame(int f);
  void LabelByKinematicChain(int f, const std::vector<int>& candidates,
                             const std::vector<int>& lost);

  const Skeleton& skeleton_;
  const std::vector<std::vector<FramePoint>>& frames_;
  const std::vector<Track>& tracks_;
  const double dt_;
  const LabellingOptions& options_;
  const int num_labels_;
  const int num_frames_;
  const std::vector<std::vector<int>> hops_;
  std::vector<int> label_of_track_;
  std::vector<std::vector<int>> holder_;  // holder_[label][frame]: the track holding it, or -1
  int tpose_frame_ = -1;
  std::vector<Eigen::Vector3d> anchor_;  // fitted template position in the T-pose frame
  std::vector<char> anchored_;           // anchor_ is known (any pose: not for every marker)
  bool any_pose_ = false;                // the first labels came from LabelAnyPose
  // Distances between markers of one segment (NaN across segments): measured in the T-pose where
  // both were seen, else the template's.
  Eigen::MatrixXd rigid_distance_;
};

int Labeller::TPoseFrame() const {
  std::vector<int> count(std::min(num_frames_, options_.tpose_search_frames), 0);
  for (size_t t = 0; t < tracks_.size(); ++t) {
    if (!Eligible(static_cast<int>(t))) continue;
    for (int f = 0; f < static_cast<int>(count.size()); ++f)
      if (tracks_[t].Has(f)) ++count[f];
  }
  if (count.empty()) return -1;
  return static_cast<int>(std::max_element(count.begin(), count.end()) - count.begin());
}

// The points of `frame` held by tracks long enough to label, and their tracks.
void Labeller::EligiblePoints(int frame, std::vector<int>* track_of_point,
                              std::vector<Eigen::Vector3d>* points) const {
  for (size_t t = 0; t < tracks_.size(); ++t)
    if (Eligible(static_cast<int>(t)) && tracks_[t].Has(frame)) {
      track_of_point->push_back(static_cast<int>(t));
      points->push_back(TrackPosition(static_cast<int>(t), frame));
    }
}

void Labeller::LabelTPose(int frame, LabellingSummary* summary) {
  std::vector<int> track_of_point;
  std::vector<Eigen::Vector3d> points;
  EligiblePoints(frame, &track_of_point, &points);
  const std::vector<Eigen::Vector3d> markers =
      MarkerPositions(skeleton_, SkeletonPose::Rest(skeleton_));
  if (points.size() < 3) return;
  const TemplateFit fit = FitTemplate(markers, points, options_);
  // Anchors: the template where the fit put it, refined by the matched points themselves.
  std::vector<Eigen::Vector3d> a, b;
  for (int l = 0; l < num_labels_; ++l)
    if (fit.point_of_marker[l] >= 0) {
      a.push_back(markers[l]);
      b.push_back(points[fit.point_of_marker[l]]);
    }
  const std::optional<Rigid3d> world_from_template = FitRigid(a, b, kNoSpreadCheck);
  for (int l = 0; l < num_labels_; ++l) {
    anchor_[l] = world_from_template ? *world_from_template * markers[l] : markers[l];
    if (fit.point_of_marker[l] >= 0) Assign(track_of_point[fit.point_of_marker[l]], l);
  }
  tpose_frame_ = frame;
  for (int l = 0; l < num_labels_; ++l)
    for (int r = 0; r < num_labels_; ++r) {
      if (skeleton_.markers[l].segment != skeleton_.markers[r].segment) continue;
      const int pl = fit.point_of_marker[l], pr = fit.point_of_marker[r];
      rigid_distance_(l, r) =
          pl >= 0 && pr >= 0 ? (points[pl] - points[pr]).norm() : (markers[l] - markers[r]).norm();
    }
  if (summary) {
    summary->first_points = static_cast<int>(points.size());
    summary->tpose_frame = frame;
    summary->tpose_matched = fit.matched;
    summary->tpose_rms_m = fit.rms_m;
    summary->tpose_yaw_rad = fit.yaw_rad;
  }
}

// Any pose: labels the points of `frame` with labelling_any_pose.h; false (nothing assigned) when
// kAuto finds too few of them matched.
bool Labeller::LabelAnyPose(int frame, LabellingSummary* summary) {
  std::vector<int> track_of_point;
  std::vector<Eigen::Vector3d> points;
  EligiblePoints(frame, &track_of_point, &points);
  const AnyPoseFit fit = FitAnyPose(skeleton_, points, options_.any_pose);
  if (summary) {
    summary->any_pose_fit = fit;
    summary->first_points = static_cast<int>(points.size());
  }
  if (options_.start == LabellingOptions::Start::kAuto &&
      fit.matched < options_.auto_min_share * static_cast<double>(points.size()))
    return false;
  anchor_ = fit.anchor;
  anchored_ = fit.anchored;
  for (int l = 0; l < num_labels_; ++l)
    if (fit.point_of_marker[l] >= 0) Assign(track_of_point[fit.point_of_marker[l]], l);
  // Rigid distances as observed where both markers have a point (else the skeleton's).
  for (int l = 0; l < num_labels_; ++l)
    for (int r = 0; r < num_labels_; ++r) {
      const int pl = fit.point_of_marker[l], pr = fit.point_of_marker[r];
      if (skeleton_.markers[l].segment == skeleton_.markers[r].segment && pl >= 0 && pr >= 0)
        rigid_distance_(l, r) = (points[pl] - points[pr]).norm();
    }
  tpose_frame_ = frame;
  any_pose_ = true;
  if (summary) {
    summary->any_pose = true;
    summary->tpose_frame = frame;
  }
  return true;
}

void Labeller::LabelFirst(int frame, LabellingSummary* summary) {
  if (options_.start != LabellingOptions::Start::kTPose && LabelAnyPose(frame, summary)) return;
  LabelTPose(frame, summary);
}

std::optional<Labeller::Prediction> Labeller::Predict(int l, int f) const {
  // The last frame before f in which the label was seen, or the T-pose anchor.
  int f0 = f - 1;
  while (f0 >= 0 && !LabelPosition(l, f0)) --f0;
  Eigen::Vector3d p0;
  if (f0 >= 0) {
    p0 = *LabelPosition(l, f0);
  } else if (tpose_frame_ >= 0 && tpose_frame_ < f && anchored_[l]) {
    f0 = tpose_frame_;
    p0 = anchor_[l];
  } else {
    return std::nullopt;
  }
  struct Reference {
    int label;
    int hops;
    double distance;
    Eigen::Vector3d then, now;
  };
  std::vector<Reference> references;
  const int segment = skeleton_.markers[l].segment;
  for (int r = 0; r < num_labels_; ++r) {
    if (r == l) continue;
    const Eigen::Vector3d* then = LabelPosition(r, f0);
    const Eigen::Vector3d* now = then ? LabelPosition(r, f) : nullptr;
    if (!now) continue;
    references.push_back(
        {r, hops_[segment][skeleton_.markers[r].segment], (*then - p0).norm(), *then, *now});
  }
  std::sort(references.begin(), references.end(), [](const Reference& x, const Reference& y) {
    return x.hops != y.hops ? x.hops < y.hops : x.distance < y.distance;
  });
  Prediction prediction;
  prediction.frames_unseen = f - f0;
  prediction.position = p0;
  const size_t same_segment = static_cast<size_t>(std::count_if(
      references.begin(), references.end(), [](const Reference& r) { return r.hops == 0; }));
  const size_t near = static_cast<size_t>(std::count_if(
      references.begin(), references.end(), [](const Reference& r) { return r.hops <= 1; }));
  // Markers of the own segment move rigidly with the label; neighbouring segments nearly so, for a
  // while: they weigh less and only fill in what the own segment leaves undetermined.
  const auto fit_from = [&](size_t count) -> std::optional<Rigid3d> {
    std::vector<Eigen::Vector3d> a, b;
    std::vector<double> w;
    for (size_t i = 0; i < count; ++i) {
      a.push_back(references[i].then);
      b.push_back(references[i].now);
      w.push_back(references[i].hops == 0 ? 1.0 : 0.2);
    }
    return FitRigid(a, b,
                    {.weights = std::move(w),
                     .min_spread_m = options_.min_rigid_spread_m,
                     .min_spread_ratio = 0.0});
  };
  std::optional<Rigid3d> motion;
  if (same_segment >= 3) motion = fit_from(same_segment);
  if (!motion && near >= 3) motion = fit_from(std::min<size_t>(near, same_segment + 4));
  for (size_t i = 0; i < same_segment; ++i)
    prediction.segment_mates.emplace_back(references[i].now,
                                          rigid_distance_(l, references[i].label));
  if (motion) {
    prediction.position = *motion * p0;
  } else if (!references.empty()) {
    const size_t count = std::min<size_t>(references.size(), 2);
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < count; ++i) shift += references[i].now - references[i].then;
    prediction.position = p0 + shift / static_cast<double>(count);
  }
  return prediction;
}

void Labeller::LabelFrame(int f) {
  std::vector<int> candidates;
  for (size_t t = 0; t < tracks_.size(); ++t)
    if (tracks_[t].Has(f) && Eligible(static_cast<int>(t)))
      candidates.push_back(static_cast<int>(t));
  if (candidates.empty()) return;
  std::vector<int> free_labels;
  for (int l = 0; l < num_labels_; ++l)
    if (holder_[l][f] < 0) free_labels.push_back(l);
  if (free_labels.empty()) return;
  // cost(i, j): how far candidate i lies from where free label j should be (inf: not allowed):
  // the distance to the prediction, and, with markers of the label's segment in view, mostly the
  // mismatch of the rigid distances to them, which does not degrade with the time unseen.
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(candidates.size(), free_labels.size(), kInf);
  Eigen::MatrixXd allowed = Eigen::MatrixXd::Zero(candidates.size(), free_labels.size());
  std::vector<int> lost;  // free labels without a prediction (any pose: never seen yet)
  for (size_t j = 0; j < free_labels.size(); ++j) {
    const std::optional<Prediction> prediction = Predict(free_labels[j], f);
    if (!prediction) {
      lost.push_back(free_labels[j]);
      continue;
    }
    const double gate = std::min(options_.relabel_max_gate_m,
                                 options_.relabel_gate_m + options_.relabel_gate_growth_mps *
                                                               prediction->frames_unseen * dt_);
    for (size_t i = 0; i < candidates.size(); ++i) {
      if (!FreeDuring(free_labels[j], candidates[i])) continue;
      const Eigen::Vector3d& p = TrackPosition(candidates[i], f);
      const double e_p = (p - prediction->position).norm();
      if (prediction->segment_mates.empty()) {
        cost(i, j) = e_p;
        allowed(i, j) = e_p <= gate;
        continue;
      }
      double sum = 0.0;
      for (const auto& [mate, distance] : prediction->segment_mates)
        sum += std::pow((p - mate).norm() - distance, 2);
      const double e_d = std::sqrt(sum / prediction->segment_mates.size());
      cost(i, j) = e_d + 0.25 * e_p;
      allowed(i, j) = e_d <= options_.rigid_distance_gate_m && e_p <= gate;
    }
  }
  const auto clear_of = [&](double alternative, double c) {
    return alternative >= std::max(options_.ambiguity_factor * c, c + options_.ambiguity_margin_m);
  };
  struct Match {
    int i, j;
    double cost;
  };
  std::vector<Match> matches;
  for (int i = 0; i < cost.rows(); ++i)
    for (int j = 0; j < cost.cols(); ++j)
      if (allowed(i, j) != 0.0) matches.push_back({i, j, cost(i, j)});
  std::sort(matches.begin(), matches.end(),
            [](const Match& x, const Match& y) { return x.cost < y.cost; });
  std::vector<char> row_done(cost.rows(), 0), col_done(cost.cols(), 0);
  for (const Match& m : matches) {
    if (row_done[m.i] || col_done[m.j]) continue;
    bool clear = true;
    for (int j = 0; j < cost.cols() && clear; ++j)
      if (j != m.j && !clear_of(cost(m.i, j), m.cost)) clear = false;
    for (int i = 0; i < cost.rows() && clear; ++i)
      if (i != m.i && !clear_of(cost(i, m.j), m.cost)) clear = false;
    row_done[m.i] = col_done[m.j] = 1;
    if (clear) Assign(candidates[m.i], free_labels[m.j]);
  }
  if (any_pose_ && !lost.empty()) LabelByKinematicChain(f, candidates, lost);
}

// Labels without a prediction from the kinematic chain of the frame's labelled points
// (labelling_any_pose.h, LabelByChain), among the candidates still unlabelled.
void Labeller::LabelByKinematicChain(int f, const std::vector<int>& candidates,
                                     const std::vector<int>& lost) {
  std::vector<Eigen::Vector3d> points;
  std::vector<int> point_of_label(num_labels_, -1), track_of_point;
  for (int l = 0; l < num_labels_; ++l)
    if (const Eigen::Vector3d* p = LabelPosition(l, f)) {
      point_of_label[l] = static_cast<int>(points.size());
      points.push_back(*p);
      track_of_point.push_back(-1);
    }
  for (int t : candidates)
    if (label_of_track_[t] < 0) {
      points.push_back(TrackPosition(t, f));
      track_of_point.push_back(t);
    }
  std::vector<char> wanted(num_labels_, 0);
  for (int l : lost) wanted[l] = 1;
  if (LabelByChain(skeleton_, points, wanted, options_.any_pose, &point_of_label) == 0) return;
  for (int l : lost) {
    const int i = point_of_label[l];
    if (i >= 0 && track_of_point[i] >= 0 && FreeDuring(l, track_of_point[i]))
      Assign(track_of_point[i], l);
  }
}

std::vector<int> Labeller::Run(LabellingSummary* summary) {
  const int frame = TPoseFrame();
  if (frame >= 0) LabelFirst(frame, summary);
  for (int f = std::max(frame, 0); f < num_frames_; ++f) LabelFrame(f);
  if (summary) {
    summary->labelled_tracks = static_cast<int>(std::count_if(
        label_of_track_.begin(), label_of_track_.end(), [](int l) { return l >= 0; }));
    summary->unlabelled_tracks = static_cast<int>(tracks_.size()) - summary->labelled_tracks;
  }
  return label_of_track_;
}

}  // namespace

std::vector<int> LabelTracks(const Skeleton& skeleton,
                             const std::vector<std::vector<FramePoint>>& frames,
                             const std::vector<Track>& tracks, double rate_hz,
                             const LabellingOptions& options, LabellingSummary* summary) {
  CheckArgument(rate_hz > 0.0, "LabelTracks: rate_hz must be positive");
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  if (summary) *summary = LabellingSummary{};
  if (skeleton.markers.empty()) return std::vector<int>(tracks.size(), -1);
  Labeller labeller(skeleton, frames, tracks, rate_hz, options);
  return labeller.Run(summary);
}

}  // namespace hamilton
