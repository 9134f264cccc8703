#include "reconstruct/correspondence.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "reconstruct/pixel_index.h"

namespace hamilton {

std::string CorrespondenceOptions::Check() const {
  if (!(pair_max_px > 0.0)) return "correspondence.pair_max_px must be positive";
  if (!(support_radius_px > 0.0)) return "correspondence.support_radius_px must be positive";
  if (!(max_view_residual_px > 0.0)) return "correspondence.max_view_residual_px must be positive";
  if (!(max_rms_px > 0.0)) return "correspondence.max_rms_px must be positive";
  if (!(two_view_max_rms_px > 0.0)) return "correspondence.two_view_max_rms_px must be positive";
  if (min_views < 2) return "correspondence.min_views must be at least 2";
  return triangulation.Check();
}

namespace {

// A candidate point: its views as (camera, centroid) and, once evaluated, its triangulation.
struct Candidate {
  std::vector<std::pair<int, int>> views;  // sorted by camera, one centroid per camera
  TriangulatedPoint point;
};

// Orders candidates for the greedy selection: more views first, then lower RMS.
struct WorseCandidate {
  bool operator()(const Candidate& x, const Candidate& y) const {
    if (x.views.size() != y.views.size()) return x.views.size() < y.views.size();
    return x.point.rms_px > y.point.rms_px;
  }
};

}  // namespace

// A gathering the seed loop evaluated: its views as gathered, and whether they gave a candidate.
struct Gathering {
  std::vector<std::pair<int, int>> views;
  bool accepted = false;
};

// Everything a frame's matching needs besides its input, kept from frame to frame.
struct FullMatcher::Buffers {
  std::vector<PixelIndex> by_x;        // per camera
  std::vector<PointView> point_views;  // Evaluate's buffer
  // covered[covered_start[a * n + b] + i * nb + j]: the pair (a, i), (b, j) (a < b) is already
  // part of a gathered candidate.
  std::vector<char> covered;
  std::vector<size_t> covered_start;
  std::vector<std::vector<Eigen::Vector3d>> homogeneous;  // per camera
  // A max-heap by WorseCandidate (std::push_heap / std::pop_heap, as std::priority_queue).
  std::vector<Candidate> queue;
  std::vector<std::array<int, 4>> two_view_seeds;
  // Every gathering of more than two views the seed loop evaluated, and what came of it (an
  // evaluation is a function of the gathered views alone: a seed that gathers the same views again
  // gets the same verdict without a second triangulation).
  std::vector<Gathering> evaluated;  // [0, num_evaluated): this frame's (the rest: capacity)
  size_t num_evaluated = 0;
  std::vector<std::vector<char>> used;  // [camera][centroid]
  Candidate candidate, again;           // the seed loop's scratch
  // Candidates done with (selected or dropped), their vectors' capacity kept for the next ones.
  std::vector<Candidate> spare;
};

namespace {

class Matcher {
 public:
  Matcher(const Rig& rig, const RigGeometry& geometry, const FrameViews& frame,
          const CorrespondenceOptions& options, FullMatcher::Buffers* buffers)
      : rig_(rig), geometry_(geometry), frame_(frame), options_(options), b_(*buffers) {
    b_.by_x.resize(frame.views.size());
    for (size_t c = 0; c < frame.views.size(); ++c) b_.by_x[c].Build(frame.views[c].pixels);
  }

  std::vector<FramePoint> Run();

 private:
  // Closest approach of the rays of (a, i) and (b, j): the midpoint when the rays pass within the
  // epipolar gate in front of both cameras.
  std::optional<Eigen::Vector3d> RayPair(int a, int i, int b, int j) const;
  // The nearest centroid of camera c within the support radius of the point's projection, or -1.
  int NearestCentroid(int c, const Eigen::Vector3d& point) const;
  // Views from `seed` (kept) plus the nearest centroid in every other camera.
  // Into *views (cleared first, its capacity kept: a reused buffer allocates nothing).
  void Gather(const std::vector<std::pair<int, int>>& seed, const Eigen::Vector3d& point,
              std::vector<std::pair<int, int>>* views) const;
  // Gather without a seed from an evaluated candidate's refined point: in its views' cameras from
  // the projections its triangulation made (the pixels a new projection would give).
  void Regather(const Candidate& candidate, std::vector<std::pair<int, int>>* views) const;
  // Triangulates the views, dropping the worst while it is beyond the residual bound. False when
  // fewer than two views remain or the RMS bound fails.
  bool Evaluate(Candidate* candidate);
  FramePoint ToFramePoint(const Candidate& candidate) const;
  // The buffers sized for this frame, cleared.
  void Reset();
  char& Covered(int a, int i, int b, int j) {
    const size_t n = frame_.views.size();
    return b_
        .covered[b_.covered_start[a * n + b] + static_cast<size_t>(i) * frame_.views[b].size() + j];
  }
  void Push(Candidate&& candidate) {
    b_.queue.push_back(std::move(candidate));
    std::push_heap(b_.queue.begin(), b_.queue.end(), WorseCandidate());
  }
  // A candidate to fill (every field is overwritten before it is read): a spare one when there is.
  Candidate Fresh() {
    if (b_.spare.empty()) return Candidate();
    Candidate candidate = std::move(b_.spare.back());
    b_.spare.pop_back();
    return candidate;
  }
  // What a seed's gathering (more than two views, in *candidate) gives: evaluated, then gathered
  // again from the refined point (views the midpoint missed); kept when more than two views remain.
  // A gathering evaluated before gets its verdict again without a triangulation (kRepeated: its
  // candidate was covered and queued then).
  enum class Outcome { kRejected, kAccepted, kRepeated };
  Outcome Grow(Candidate* candidate);
  // True when a queued candidate has these views (during the seed loop nothing leaves the queue).
  bool Queued(const std::vector<std::pair<int, int>>& views) const;
  // The seeds: every epipolar pair gathered, verified and queued (or kept as a two-view seed).
  void Seed();
  // Greedy selection into *points; a candidate that lost centroids to a better one is
  // re-evaluated without them.
  void Select(std::vector<FramePoint>* points);

  const Rig& rig_;
  const RigGeometry& geometry_;
  const FrameViews& frame_;
  const CorrespondenceOptions& options_;
  FullMatcher::Buffers& b_;
};

std::optional<Eigen::Vector3d> Matcher::RayPair(int a, int i, int b, int j) const {
  const Eigen::Vector3d& da = frame_.views[a].rays_in_world[i];
  const Eigen::Vector3d& db = frame_.views[b].rays_in_world[j];
  const Eigen::Vector3d w = geometry_.centers_in_world[a] - geometry_.centers_in_world[b];
  const double cos_ab = da.dot(db);
  const double denom = 1.0 - cos_ab * cos_ab;
  if (!(denom > 1e-8)) return std::nullopt;  // parallel rays (or NaN)
  const double d = da.dot(w), e = db.dot(w);
  const double s = (cos_ab * e - d) / denom;  // depth along ray a
  const double t = e + s * cos_ab;            // depth along ray b
  const double min_depth = options_.triangulation.min_depth_m;
  if (!(s > min_depth) || !(t > min_depth)) return std::nullopt;
  const Eigen::Vector3d pa = geometry_.centers_in_world[a] + s * da;
  const Eigen::Vector3d pb = geometry_.centers_in_world[b] + t * db;
  const double gap = (pa - pb).norm();
  const double px = 0.5 * gap * (rig_.cameras[a].fx() / s + rig_.cameras[b].fx() / t);
  if (!(px <= options_.pair_max_px)) return std::nullopt;
  return 0.5 * (pa + pb);
}

int Matcher::NearestCentroid(int c, const Eigen::Vector3d& point) const {
  if (frame_.views[c].size() == 0) return -1;  // nothing to find: no projection
  const Eigen::Vector3d p = geometry_.rotations[c] * point + geometry_.translations[c];
  if (!(p.z() > options_.triangulation.min_depth_m)) return -1;
  Eigen::Vector2d pixel;
  ProjectPointInCamera(rig_.cameras[c].intrinsics.data(), p.data(), pixel.data());
  return b_.by_x[c].Nearest(pixel, options_.support_radius_px);
}

void Matcher::Gather(const std::vector<std::pair<int, int>>& seed, const Eigen::Vector3d& point,
                     std::vector<std::pair<int, int>>* views) const {
  views->clear();
  const int n = static_cast<int>(rig_.cameras.size());
  size_t s = 0;
  for (int c = 0; c < n; ++c) {
    while (s < seed.size() && seed[s].first < c) ++s;
    if (s < seed.size() && seed[s].first == c) {
      views->push_back(seed[s]);
      continue;
    }
    const int k = NearestCentroid(c, point);
    if (k >= 0) views->emplace_back(c, k);
  }
}

void Matcher::Regather(const Candidate& candidate, std::vector<std::pair<int, int>>* views) const {
  views->clear();
  const int n = static_cast<int>(rig_.cameras.size());
  size_t v = 0;
  for (int c = 0; c < n; ++c) {
    const bool has_view = v < candidate.views.size() && candidate.views[v].first == c;
    const int k = has_view
                      ? b_.by_x[c].Nearest(candidate.point.pixels[v++], options_.support_radius_px)
                      : NearestCentroid(c, candidate.point.point_in_world);
    if (k >= 0) views->emplace_back(c, k);
  }
}

bool Matcher::Evaluate(Candidate* candidate) {
  return VerifyViews(rig_, geometry_, frame_, options_, &candidate->views, &b_.point_views,
                     &candidate->point);
}

FramePoint Matcher::ToFramePoint(const Candidate& candidate) const {
  FramePoint out;
  out.position = candidate.point.point_in_world;
  out.rms_px = candidate.point.rms_px;
  out.rms_ray_distance_m = candidate.point.rms_ray_distance_m;
  out.views = candidate.views;
  return out;
}

void Matcher::Reset() {
  const size_t n = frame_.views.size();
  b_.covered_start.assign(n * n, 0);
  size_t size = 0;
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n; ++b) {
      b_.covered_start[a * n + b] = size;
      size += static_cast<size_t>(frame_.views[a].size()) * frame_.views[b].size();
    }
  b_.covered.assign(size, 0);
  // Homogeneous normalised coordinates, for the epipolar prefilter.
  b_.homogeneous.resize(n);
  b_.used.resize(n);
  for (size_t c = 0; c < n; ++c) {
    b_.homogeneous[c].clear();
    for (const Eigen::Vector2d& x : frame_.views[c].normalized)
      b_.homogeneous[c].emplace_back(x.x(), x.y(), 1.0);
    b_.used[c].assign(frame_.views[c].size(), 0);
  }
  b_.queue.clear();
  b_.two_view_seeds.clear();
  b_.num_evaluated = 0;
}

Matcher::Outcome Matcher::Grow(Candidate* candidate) {
  for (size_t g = 0; g < b_.num_evaluated; ++g)
    if (b_.evaluated[g].views == candidate->views)
      return b_.evaluated[g].accepted ? Outcome::kRepeated : Outcome::kRejected;
  // Without reuse the gathering is not kept: every seed evaluates its own.
  if (b_.evaluated.size() <= b_.num_evaluated) b_.evaluated.emplace_back();
  Gathering& gathering = b_.evaluated[b_.num_evaluated];
  if (options_.reuse_evaluations) ++b_.num_evaluated;
  gathering.views.assign(candidate->views.begin(), candidate->views.end());
  gathering.accepted = false;
  if (!Evaluate(candidate)) return Outcome::kRejected;
  Candidate& again = b_.again;
  Regather(*candidate, &again.views);
  if (again.views.size() > candidate->views.size() && Evaluate(&again) &&
      again.views.size() > candidate->views.size())
    *candidate = again;
  gathering.accepted = candidate->views.size() > 2;
  return gathering.accepted ? Outcome::kAccepted : Outcome::kRejected;
}

bool Matcher::Queued(const std::vector<std::pair<int, int>>& views) const {
  return std::any_of(b_.queue.begin(), b_.queue.end(),
                     [&](const Candidate& queued) { return queued.views == views; });
}

void Matcher::Seed() {
  const int n = static_cast<int>(rig_.cameras.size());
  // Pairs of a candidate's views are covered: no seed of them again.
  auto cover = [&](const std::vector<std::pair<int, int>>& views) {
    for (size_t x = 0; x < views.size(); ++x)
      for (size_t y = x + 1; y < views.size(); ++y)
        Covered(views[x].first, views[x].second, views[y].first, views[y].second) = 1;
  };
  // Reused from seed to seed: most seeds are chance crossings that gather no third view.
  Candidate& candidate = b_.candidate;
  std::vector<std::pair<int, int>> seed(2);
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      const int na = frame_.views[a].size(), nb = frame_.views[b].size();
      const Eigen::Matrix3d& e = geometry_.Essential(a, b);
      // Generous: the ray test below is the real gate (its pixels average both views).
      const double line_gate = 2.0 * options_.pair_max_px / rig_.cameras[b].fx();
      const std::vector<Eigen::Vector3d>& xa = b_.homogeneous[a];
      const std::vector<Eigen::Vector3d>& xb = b_.homogeneous[b];
      for (int i = 0; i < na; ++i) {
        const Eigen::Vector3d line = e * xa[i];
        // Not std::hypot: this prefilter needs no overflow guard and hypot is slow in this loop.
        const double line_norm = std::sqrt(line.x() * line.x() + line.y() * line.y());
        if (!(line_norm > 0.0)) continue;
        const double bound = line_gate * line_norm;
        for (int j = 0; j < nb; ++j) {
          if (!(std::abs(line.dot(xb[j])) <= bound)) continue;
          char& covered = Covered(a, i, b, j);
          if (covered) continue;
          const std::optional<Eigen::Vector3d> midpoint = RayPair(a, i, b, j);
          if (!midpoint) continue;
          seed[0] = {a, i};
          seed[1] = {b, j};
          Gather(seed, *midpoint, &candidate.views);
          covered = 1;
          const Outcome outcome =
              candidate.views.size() > 2 ? Grow(&candidate) : Outcome::kRejected;
          if (outcome == Outcome::kRejected) b_.two_view_seeds.push_back({a, i, b, j});
          if (outcome != Outcome::kAccepted) continue;
          cover(candidate.views);
          if (!Queued(candidate.views)) Push(std::move(candidate));
          candidate = Fresh();
        }
      }
    }
  }
}

void Matcher::Select(std::vector<FramePoint>* points) {
  std::vector<Candidate>& queue = b_.queue;
  while (!queue.empty()) {
    std::pop_heap(queue.begin(), queue.end(), WorseCandidate());
    Candidate candidate = std::move(queue.back());
    queue.pop_back();
    const size_t before = candidate.views.size();
    std::erase_if(candidate.views,
                  [&](const std::pair<int, int>& v) { return b_.used[v.first][v.second] != 0; });
    if (candidate.views.size() != before) {
      if (candidate.views.size() >= 2 && Evaluate(&candidate))
        Push(std::move(candidate));
      else
        b_.spare.push_back(std::move(candidate));
      continue;
    }
    for (const auto& [c, k] : candidate.views) b_.used[c][k] = 1;
    points->push_back(ToFramePoint(candidate));
    b_.spare.push_back(std::move(candidate));
  }
}

std::vector<FramePoint> Matcher::Run() {
  Reset();
  Seed();
  std::vector<FramePoint> points;
  Select(&points);
  if (options_.min_views <= 2) {
    for (const auto& [a, i, b, j] : b_.two_view_seeds) {
      if (b_.used[a][i] || b_.used[b][j]) continue;
      Candidate candidate = Fresh();
      candidate.views.assign({{a, i}, {b, j}});
      if (Evaluate(&candidate))
        Push(std::move(candidate));
      else
        b_.spare.push_back(std::move(candidate));
    }
    Select(&points);
  }
  return points;
}

}  // namespace

bool VerifyViews(const Rig& rig, const RigGeometry& geometry, const FrameViews& frame,
                 const CorrespondenceOptions& options, std::vector<std::pair<int, int>>* views,
                 std::vector<PointView>* buffer, TriangulatedPoint* point,
                 const Eigen::Vector3d* start) {
  while (views->size() >= 2) {
    buffer->clear();
    for (const auto& [c, k] : *views)
      buffer->push_back({c, frame.views[c].pixels[k], frame.views[c].normalized[k]});
    if (!Triangulate(rig, geometry, *buffer, options.triangulation, point, start)) return false;
    const auto worst = std::max_element(point->residuals_px.begin(), point->residuals_px.end());
    if (*worst > options.max_view_residual_px) {
      if (views->size() == 2) return false;
      views->erase(views->begin() + (worst - point->residuals_px.begin()));
      continue;
    }
    const double bound = views->size() == 2 ? options.two_view_max_rms_px : options.max_rms_px;
    return static_cast<int>(views->size()) >= options.min_views && point->rms_px <= bound;
  }
  return false;
}

FullMatcher::FullMatcher() : buffers_(std::make_unique<Buffers>()) {}
FullMatcher::~FullMatcher() = default;
FullMatcher::FullMatcher(FullMatcher&&) noexcept = default;
FullMatcher& FullMatcher::operator=(FullMatcher&&) noexcept = default;

std::vector<FramePoint> FullMatcher::Find(const Rig& rig, const RigGeometry& geometry,
                                          const FrameViews& frame,
                                          const CorrespondenceOptions& options) {
  Matcher matcher(rig, geometry, frame, options, buffers_.get());
  return matcher.Run();
}

std::vector<FramePoint> FindCorrespondences(const Rig& rig, const RigGeometry& geometry,
                                            const FrameViews& frame,
                                            const CorrespondenceOptions& options) {
  return FullMatcher().Find(rig, geometry, frame, options);
}

std::vector<FramePoint> FindCorrespondences(const Rig& rig, const FrameViews& frame,
                                            const CorrespondenceOptions& options) {
  return FindCorrespondences(rig, ComputeRigGeometry(rig), frame, options);
}

}  // namespace hamilton
