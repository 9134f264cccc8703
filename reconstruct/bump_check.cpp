#include "reconstruct/bump_check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include "core/error.h"
#include "core/parallel.h"
#include "core/rotation/conversions.h"
#include "reconstruct/bump_search.h"

namespace hamilton {

std::string BumpCheckOptions::Check() const {
  if (frame_stride < 1) return "bump_check.frame_stride must be at least 1";
  if (min_points < 1) return "bump_check.min_points must be at least 1";
  if (!(min_sigma_px > 0.0)) return "bump_check.min_sigma_px must be positive";
  if (!(rematch_radius_px > 0.0)) return "bump_check.rematch_radius_px must be positive";
  if (num_threads < 0) return "bump_check.num_threads must not be negative";
  if (max_rounds < 1) return "bump_check.max_rounds must be at least 1";
  if (max_solve_frames < 1) return "bump_check.max_solve_frames must be at least 1";
  if (!(min_inlier_share >= 0.0 && min_inlier_share <= 1.0))
    return "bump_check.min_inlier_share must be in [0, 1]";
  for (const std::string& problem : {leave_one_out.Check(), steps.Check(), resection.Check(),
                                     wide_search.Check(), intrinsics.Check()})
    if (!problem.empty()) return problem;
  return "";
}

Rig RigAtFrame(const Rig& rig, const std::vector<CameraChange>& changes, int frame) {
  Rig out = rig;
  std::vector<int> latest(rig.cameras.size(), -1);  // from_frame of the change applied
  for (const CameraChange& change : changes)
    if (change.from_frame <= frame && change.from_frame >= latest.at(change.camera)) {
      latest[change.camera] = change.from_frame;
      Camera& camera = out.cameras[change.camera];
      camera = WithLens(camera, change.lens.value_or(LensOf(rig.cameras[change.camera])));
      camera.cam_from_world = change.cam_from_world;
    }
  return out;
}

std::vector<RigChange> ToRigChanges(const Rig& rig, const std::vector<CameraChange>& changes) {
  std::vector<RigChange> out;
  for (const CameraChange& change : changes)
    out.push_back({rig.cameras.at(change.camera).name, change.from_frame, change.cam_from_world,
                   change.lens});
  return out;
}

namespace {

// samples[c][i]: camera c's leave-one-out samples of frame frame_list[i].
using SampleTable = std::vector<std::vector<std::vector<LeaveOneOutSample>>>;
// [camera][listed frame]: the camera's median residual in the frame (nullopt: too few samples).
using MedianTable = std::vector<std::vector<std::optional<Eigen::Vector2d>>>;

// The median of the samples' residuals, axis by axis (nullopt: fewer than min_points).
std::optional<Eigen::Vector2d> MedianResidual(const std::vector<LeaveOneOutSample>& samples,
                                              int min_points) {
  if (static_cast<int>(samples.size()) < min_points) return std::nullopt;
  Eigen::Vector2d median;
  std::vector<double> values(samples.size());
  for (int axis = 0; axis < 2; ++axis) {
    for (size_t i = 0; i < samples.size(); ++i) values[i] = samples[i].residual_px[axis];
    const auto middle = values.begin() + values.size() / 2;
    std::nth_element(values.begin(), middle, values.end());
    median[axis] = *middle;
  }
  return median;
}

class BumpChecker {
 public:
  BumpChecker(const Rig& rig, const std::vector<CameraChange>& known, const std::vector<int>& skip,
              const std::vector<CameraCentroids>& centroids,
              const std::vector<std::vector<FramePoint>>& frames, const BumpCheckOptions& options)
      : rig_(rig),
        known_(known),
        skip_(skip),
        centroids_(centroids),
        frames_(frames),
        options_(options) {
    epochs_ = {{0, RigAtFrame(rig, known, 0)}};
    for (const CameraChange& change : known)
      epochs_.emplace_back(change.from_frame, RigAtFrame(rig, known, change.from_frame));
  }

  BumpCheckSummary Run();

 private:
  // only_camera >= 0: that camera's samples alone; `exact`: leave-one-out points triangulated
  // again (LeaveOneOutOptions::retriangulate).
  SampleTable Sample(const std::vector<int>& frame_list, int only_camera, bool exact) const;
  // The median residuals of the listed frames (of the points as found, not triangulated again),
  // each frame's samples dropped once its medians are taken: the series holds no samples.
  MedianTable SampleMedians(const std::vector<int>& frame_list, int only_camera) const;
  // The exact first frame of a step found between two sampled frames (exclusive, inclusive].
  int LocateStep(int c, int after_frame, int at_frame, const SeriesStep& step) const;
  // Re-solves camera c from its samples in [begin, end), starting from `previous`.
  CameraChange Resolve(int c, int begin, int end, const Camera& previous) const;
  // The same beyond the search radius (reconstruct/bump_search.h), from the markers that the
  // other cameras alone triangulated in those frames.
  CameraChange ResolveWide(int c, int begin, int end, const Camera& previous) const;
  // The frames of [begin, end) a re-solve uses (at most max_solve_frames, evenly spread).
  std::vector<int> SolveFrames(int begin, int end) const;
  // Whether a re-solved pose explains the step (BumpCheckOptions::min_inlier_share).
  bool Explained(const CameraChange& change) const {
    return change.inlier_share >= options_.min_inlier_share &&
           change.image_move_px >= 0.5 * options_.steps.min_shift;
  }
  // The steps in camera c's series of sampled medians, and the frames of the series.
  std::vector<SeriesStep> FindCameraSteps(int c, std::vector<int>* series_frames,
                                          double* noise_floor_px) const;
  // The steps placed at their frames and re-solved: the changes a pose explains (appended to
  // `repaired`) and those it does not (`unrepaired`).
  void RepairSteps(int c, const std::vector<SeriesStep>& steps,
                   const std::vector<int>& series_frames, std::vector<CameraChange>* repaired,
                   std::vector<CameraChange>* unrepaired) const;
  const Rig& RigAt(int frame) const {
    return std::find_if(epochs_.rbegin(), epochs_.rend(),
                        [frame](const auto& e) { return e.first <= frame; })
        ->second;
  }
  // The first frame from which camera c's leave-one-out matches vanish for at least
  // steps.min_segment sampled frames in which the others see markers, after as many with them:
  // a move beyond the search radius leaves no centroid within it, hence no residual series and
  // no step to find. nullopt: none.
  std::optional<int> LostFrom(int c) const;
  // The first camera (not skipped) whose matches vanish and whose wide search (6a) explains it:
  // its change appended to `repaired`. Candidates that no pose explains are dropped silently (a
  // camera that simply sees no marker for a while).
  void RepairLostCamera(std::vector<CameraChange>* repaired) const;
  // The first frame after `frame` at which camera c has a known change (else the take's end).
  int NextKnownChange(int c, int frame) const;

  const Rig& rig_;
  const std::vector<CameraChange>& known_;
  const std::vector<int>& skip_;
  std::vector<std::pair<int, Rig>> epochs_;  // the rig from each known change on
  const std::vector<CameraCentroids>& centroids_;
  const std::vector<std::vector<FramePoint>>& frames_;
  const BumpCheckOptions& options_;
  std::vector<int> sampled_;  // the sampled frames
  MedianTable medians_;       // their median residuals
};

SampleTable BumpChecker::Sample(const std::vector<int>& frame_list, int only_camera,
                                bool exact) const {
  LeaveOneOutOptions leave_one_out = options_.leave_one_out;
  leave_one_out.retriangulate = exact;
  const int n = static_cast<int>(rig_.cameras.size());
  SampleTable table(n, std::vector<std::vector<LeaveOneOutSample>>(frame_list.size()));
  const long jobs = static_cast<long>(frame_list.size());
  ParallelFor(jobs, ThreadCount(options_.num_threads, jobs / 16), [&](long i, int) {
    const int f = frame_list[i];
    std::vector<const std::vector<Centroid>*> views(n);
    for (int c = 0; c < n; ++c) views[c] = &centroids_[c].frames[f];
    std::vector<std::vector<LeaveOneOutSample>> samples =
        LeaveOneOutResiduals(RigAt(f), f, views, frames_[f], leave_one_out, only_camera);
    for (int c = 0; c < n; ++c) table[c][i] = std::move(samples[c]);
  });
  return table;
}

MedianTable BumpChecker::SampleMedians(const std::vector<int>& frame_list, int only_camera) const {
  LeaveOneOutOptions leave_one_out = options_.leave_one_out;
  leave_one_out.retriangulate = false;
  const int n = static_cast<int>(rig_.cameras.size());
  MedianTable table(n, std::vector<std::optional<Eigen::Vector2d>>(frame_list.size()));
  const long jobs = static_cast<long>(frame_list.size());
  const int threads = ThreadCount(options_.num_threads, jobs / 16);
  // Per thread, reused from frame to frame: the frame's samples (only their medians are kept) and
  // the leave-one-out buffers.
  struct Scratch {
    std::vector<const std::vector<Centroid>*> views;
    std::vector<std::vector<LeaveOneOutSample>> samples;
    LeaveOneOutBuffers buffers;
  };
  std::vector<Scratch> scratch(threads);
  ParallelFor(jobs, threads, [&](long i, int thread) {
    const int f = frame_list[i];
    Scratch& s = scratch[thread];
    s.views.resize(n);
    for (int c = 0; c < n; ++c) s.views[c] = &centroids_[c].frames[f];
    LeaveOneOutResiduals(RigAt(f), f, s.views, frames_[f], leave_one_out, only_camera, &s.buffers,
                         &s.samples);
    for (int c = 0; c < n; ++c)
      if (only_camera < 0 || c == only_camera)
        table[c][i] = MedianResidual(s.samples[c], options_.min_points);
  });
  return table;
}

int BumpChecker::LocateStep(int c, int after_frame, int at_frame, const SeriesStep& step) const {
  std::vector<int> window;
  for (int f = after_frame + 1; f <= at_frame; ++f) window.push_back(f);
  const std::vector<std::optional<Eigen::Vector2d>> medians = SampleMedians(window, c)[c];
  // Two levels (before, after) fitted to the window: the split with the least squared error.
  int best_frame = at_frame;
  double best_cost = std::numeric_limits<double>::infinity();
  for (size_t s = 0; s < window.size(); ++s) {
    double cost = 0.0;
    for (size_t i = 0; i < window.size(); ++i)
      if (medians[i]) cost += (*medians[i] - (i < s ? step.before : step.after)).squaredNorm();
    if (cost < best_cost) {
      best_cost = cost;
      best_frame = window[s];
    }
  }
  return best_frame;
}

// 2D-3D pairs of camera c from its samples in [begin, end): the samples' own matches, or (with a
// camera given) its centroids matched again to the projections through that camera's pose.
void CollectPairs(const SampleTable& table, const std::vector<int>& sampled, int c, int begin,
                  int end, const Camera* rematch, const std::vector<CameraCentroids>& centroids,
                  double radius_px, double ambiguity_ratio, std::vector<Eigen::Vector3d>* points,
                  std::vector<Eigen::Vector2d>* pixels) {
  points->clear();
  pixels->clear();
  for (size_t i = 0; i < sampled.size(); ++i) {
    if (sampled[i] < begin || sampled[i] >= end) continue;
    for (const LeaveOneOutSample& sample : table[c][i]) {
      Eigen::Vector2d pixel = sample.observed_px;
      if (rematch) {
        const std::optional<Eigen::Vector2d> projected = rematch->Project(sample.point_in_world);
        if (!projected) continue;
        const std::vector<Centroid>& own = centroids[c].frames[sample.frame];
        const int k = UnambiguousNearest(own, *projected, radius_px, ambiguity_ratio);
        if (k < 0) continue;
        pixel = own[k].pixel;
      }
      points->push_back(sample.point_in_world);
      pixels->push_back(pixel);
    }
  }
}

// How far the points' images move from camera a to camera b, pixels (mean).
double MeanImageMove(const Camera& a, const Camera& b, const std::vector<Eigen::Vector3d>& points) {
  double sum = 0.0;
  int n = 0;
  for (const Eigen::Vector3d& point : points) {
    const std::optional<Eigen::Vector2d> from = a.Project(point);
    const std::optional<Eigen::Vector2d> to = b.Project(point);
    if (!from || !to) continue;
    sum += (*to - *from).norm();
    ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

int BumpChecker::NextKnownChange(int c, int frame) const {
  int next = static_cast<int>(frames_.size());
  for (const CameraChange& change : known_)
    if (change.camera == c && change.from_frame > frame) next = std::min(next, change.from_frame);
  return next;
}

std::vector<int> BumpChecker::SolveFrames(int begin, int end) const {
  std::vector<int> frames;
  const int count = end - begin;
  const int used = std::min(count, options_.max_solve_frames);
  for (int i = 0; i < used; ++i)
    frames.push_back(begin + static_cast<int>(static_cast<long>(i) * count / used));
  return frames;
}

// The change of camera `c` from `begin` on: from `previous` to `camera`, solved from `points` by
// `summary` (and `intrinsics` when they were re-solved).
CameraChange ChangeOf(const Camera& previous, const Camera& camera, int c, int begin,
                      const std::vector<Eigen::Vector3d>& points, const ResectionSummary& summary,
                      const std::optional<IntrinsicsResectionSummary>& intrinsics,
                      double inlier_share) {
  CameraChange change;
  change.camera = c;
  change.name = camera.name;
  change.from_frame = begin;
  change.cam_from_world = camera.cam_from_world;
  if (intrinsics) {
    change.lens = LensOf(camera);
    change.intrinsics = *intrinsics;
    change.focal_change_percent =
        50.0 * (camera.fx() / previous.fx() + camera.fy() / previous.fy()) - 100.0;
  }
  change.turn_deg =
      AngularDistance(previous.cam_from_world.rotation, camera.cam_from_world.rotation) * 180.0 /
      M_PI;
  change.shift_mm = 1000.0 * (camera.CenterInWorld() - previous.CenterInWorld()).norm();
  change.points = summary.points;
  change.inlier_share = inlier_share;
  change.image_move_px = MeanImageMove(previous, camera, points);
  change.rms_px = summary.rms_px;
  return change;
}

// Two passes of the intrinsics' re-solve (reconstruct/intrinsics_resection.h), each from the
// pairs `collect` matches through the camera as it is; nullopt (and the camera untouched) when
// the first cannot solve.
std::optional<IntrinsicsResectionSummary> RefineIntrinsics(
    const BumpCheckOptions& options, const Camera& previous,
    const std::function<void(const Camera&, std::vector<Eigen::Vector3d>*,
                             std::vector<Eigen::Vector2d>*)>& collect,
    Camera* camera) {
  // Each pass starts from the last rotation and the centre before the step: a fit with the centre
  // free mimics a focal change by a move along the optical axis, so the fixed-centre fits of the
  // re-solve must start where the centre was; it frees the centre itself when the data say it
  // moved.
  const auto at_previous_centre = [&](Camera c) {
    c.cam_from_world.translation = -(c.cam_from_world.rotation * previous.CenterInWorld());
    return c;
  };
  Camera start = *camera;
  std::optional<IntrinsicsResectionSummary> out;
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> pixels;
  for (int pass = 0; pass < 2; ++pass) {
    collect(start, &points, &pixels);
    IntrinsicsResectionSummary summary;
    const Camera solved = ResectCameraAndIntrinsics(
        at_previous_centre(start), points, pixels, options.resection, options.intrinsics, &summary);
    if (!summary.pose.solved) break;
    start = solved;
    out = summary;
  }
  if (out) *camera = start;
  return out;
}

CameraChange BumpChecker::ResolveWide(int c, int begin, int end, const Camera& previous) const {
  Camera camera = previous;
  std::vector<SearchFrame> frames;
  std::vector<Eigen::Vector3d> points;  // all of them, for the image movement
  for (const int f : SolveFrames(begin, end)) {
    SearchFrame& frame = frames.emplace_back();
    frame.centroids = &centroids_[c].frames[f];
    for (const FramePoint& point : frames_[f]) {
      bool seen_by_c = false;
      for (const auto& view : point.views) seen_by_c = seen_by_c || view.first == c;
      if (seen_by_c || point.num_views() < 2) continue;
      frame.points.push_back(point.position);
      points.push_back(point.position);
    }
  }
  WideSearchSummary wide;
  const WideSearchOptions& search = options_.wide_search;
  camera.cam_from_world = WideSearchResection(camera, frames, search, options_.resection, &wide);
  std::optional<IntrinsicsResectionSummary> intrinsics;
  if (wide.found && options_.resolve_intrinsics) {
    const auto collect = [&](const Camera& through, std::vector<Eigen::Vector3d>* p,
                             std::vector<Eigen::Vector2d>* u) {
      MatchPairs(through, frames, search.second_radius_px, search.ambiguity_ratio, p, u);
    };
    intrinsics = RefineIntrinsics(options_, previous, collect, &camera);
    if (intrinsics) {
      std::vector<Eigen::Vector3d> p;
      std::vector<Eigen::Vector2d> u;
      wide.matched =
          MatchPairs(camera, frames, search.second_radius_px, search.ambiguity_ratio, &p, &u);
      wide.resection = intrinsics->pose;
    }
  }
  const double share =
      wide.found && wide.centroids > 0 ? static_cast<double>(wide.matched) / wide.centroids : 0.0;
  return ChangeOf(previous, camera, c, begin, points, wide.resection, intrinsics, share);
}

CameraChange BumpChecker::Resolve(int c, int begin, int end, const Camera& previous) const {
  Camera camera = previous;
  const std::vector<int> frames = SolveFrames(begin, end);
  const SampleTable table = Sample(frames, c, true);
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> pixels;
  const double ratio = options_.leave_one_out.ambiguity_ratio;
  const double radius = options_.rematch_radius_px;
  // The camera's centroids matched again within the rematch radius of the projections through
  // `through`.
  const auto collect = [&](const Camera& through, std::vector<Eigen::Vector3d>* p,
                           std::vector<Eigen::Vector2d>* u) {
    CollectPairs(table, frames, c, begin, end, &through, centroids_, radius, ratio, p, u);
  };
  CollectPairs(table, frames, c, begin, end, nullptr, centroids_, 0.0, ratio, &points, &pixels);
  ResectionSummary summary;
  camera.cam_from_world = ResectCamera(camera, points, pixels, options_.resection, &summary);
  size_t samples = 0;
  for (const std::vector<LeaveOneOutSample>& frame : table[c]) samples += frame.size();
  double inlier_share = 0.0;
  std::optional<IntrinsicsResectionSummary> intrinsics;
  if (summary.solved) {
    collect(camera, &points, &pixels);
    camera.cam_from_world = ResectCamera(camera, points, pixels, options_.resection, &summary);
    if (summary.solved && options_.resolve_intrinsics) {
      intrinsics = RefineIntrinsics(options_, previous, collect, &camera);
      if (intrinsics) summary = intrinsics->pose;
    }
    // The share of the markers the final camera matches (the same test as the pairs just used).
    collect(camera, &points, &pixels);
    if (summary.solved && samples > 0)
      inlier_share = static_cast<double>(points.size()) / static_cast<double>(samples);
  }
  return ChangeOf(previous, camera, c, begin, points, summary, intrinsics, inlier_share);
}

std::vector<SeriesStep> BumpChecker::FindCameraSteps(int c, std::vector<int>* series_frames,
                                                     double* noise_floor_px) const {
  // The series over the frames where the camera saw enough markers.
  std::vector<Eigen::Vector2d> series;
  const std::vector<std::optional<Eigen::Vector2d>>& medians = medians_[c];
  for (size_t i = 0; i < medians.size(); ++i)
    if (medians[i]) {
      series.push_back(*medians[i]);
      series_frames->push_back(sampled_[i]);
    }
  const Eigen::Vector2d sigma = SeriesNoiseFloor(series, options_.min_sigma_px);
  *noise_floor_px = sigma.norm();
  return FindSteps(series, sigma, options_.steps);
}

void BumpChecker::RepairSteps(int c, const std::vector<SeriesStep>& steps,
                              const std::vector<int>& series_frames,
                              std::vector<CameraChange>* repaired,
                              std::vector<CameraChange>* unrepaired) const {
  std::vector<int> starts;
  for (const SeriesStep& step : steps)
    starts.push_back(LocateStep(c, series_frames[step.index - 1], series_frames[step.index], step));
  std::vector<CameraChange> timeline = known_;  // the poses so far, repaired ones added
  for (size_t s = 0; s < steps.size(); ++s) {
    int end = NextKnownChange(c, starts[s]);
    if (s + 1 < starts.size()) end = std::min(end, starts[s + 1]);
    const Camera previous = RigAtFrame(rig_, timeline, starts[s] - 1).cameras[c];
    CameraChange change = Resolve(c, starts[s], end, previous);
    bool explained = Explained(change);
    if (!explained && options_.wide_search.enabled) {
      // Beyond the search radius, perhaps: the wide search from the others' markers.
      CameraChange wide = ResolveWide(c, starts[s], end, previous);
      explained = Explained(wide);
      if (explained) change = wide;
    }
    change.step_px = steps[s].after - steps[s].before;
    change.z = steps[s].z;
    if (explained) timeline.push_back(change);
    (explained ? repaired : unrepaired)->push_back(change);
  }
}

std::optional<int> BumpChecker::LostFrom(int c) const {
  const std::vector<std::optional<Eigen::Vector2d>>& medians = medians_[c];
  const int need = options_.steps.min_segment;
  const int count = static_cast<int>(medians.size());
  int present = 0;  // sampled frames with a median so far
  for (int j = 0; j + need <= count; ++j) {
    if (medians[j]) {
      ++present;
      continue;
    }
    if (present < need || !medians[j - 1]) continue;
    bool lost = true;  // `need` sampled frames without a median, the others seeing markers in each
    for (int k = j; k < j + need && lost; ++k) {
      int points = 0;
      for (const FramePoint& point : frames_[sampled_[k]]) points += point.num_views() >= 2;
      lost = !medians[k] && points >= options_.min_points;
    }
    if (!lost) continue;
    // The first frame since the last sampled one with a median where the camera matches too few.
    std::vector<int> window;
    for (int f = sampled_[j - 1] + 1; f <= sampled_[j]; ++f) window.push_back(f);
    const SampleTable table = Sample(window, c, false);
    for (size_t i = 0; i < window.size(); ++i)
      if (static_cast<int>(table[c][i].size()) < options_.min_points) return window[i];
    return sampled_[j];
  }
  return std::nullopt;
}

void BumpChecker::RepairLostCamera(std::vector<CameraChange>* repaired) const {
  for (int c = 0; c < static_cast<int>(rig_.cameras.size()); ++c) {
    if (std::find(skip_.begin(), skip_.end(), c) != skip_.end()) continue;
    const std::optional<int> from = LostFrom(c);
    if (!from) continue;
    const Camera previous = RigAtFrame(rig_, known_, *from - 1).cameras[c];
    CameraChange change = ResolveWide(c, *from, NextKnownChange(c, *from), previous);
    if (!Explained(change)) continue;  // no move explains it (the camera saw nothing there)
    change.lost_views = true;
    repaired->push_back(change);
    return;
  }
}

BumpCheckSummary BumpChecker::Run() {
  const auto start = std::chrono::steady_clock::now();
  const int n = static_cast<int>(rig_.cameras.size());
  const int num_frames = static_cast<int>(frames_.size());
  for (int f = 0; f < num_frames; f += options_.frame_stride) sampled_.push_back(f);
  medians_ = SampleMedians(sampled_, -1);
  BumpCheckSummary summary;
  summary.ran = true;
  summary.rounds = 1;
  summary.frames_sampled = static_cast<int>(sampled_.size());
  summary.noise_floor_px.assign(n, 0.0);
  // The camera with the most significant step is repaired (or found unrepairable) this round.
  int best = -1;
  double best_z = 0.0;
  std::vector<SeriesStep> best_steps;
  std::vector<int> best_frames;
  for (int c = 0; c < n; ++c) {
    std::vector<int> series_frames;
    std::vector<SeriesStep> steps = FindCameraSteps(c, &series_frames, &summary.noise_floor_px[c]);
    if (std::find(skip_.begin(), skip_.end(), c) != skip_.end()) continue;
    for (const SeriesStep& step : steps)
      if (step.z > best_z) {
        best = c;
        best_z = step.z;
        best_steps = steps;
        best_frames = series_frames;
      }
  }
  if (best >= 0) RepairSteps(best, best_steps, best_frames, &summary.changes, &summary.unrepaired);
  if (best < 0 && options_.wide_search.enabled) RepairLostCamera(&summary.changes);
  if (options_.defer_beside_repair && !summary.changes.empty()) {
    summary.deferred = std::move(summary.unrepaired);
    summary.unrepaired.clear();
  }
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace

BumpCheckSummary CheckBumpedCameras(const Rig& rig, const std::vector<CameraChange>& known,
                                    const std::vector<int>& skip,
                                    const std::vector<CameraCentroids>& centroids,
                                    const std::vector<std::vector<FramePoint>>& frames,
                                    const BumpCheckOptions& options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  CheckArgument(centroids.size() == rig.cameras.size(),
                "CheckBumpedCameras: one centroid list per rig camera is needed");
  for (const CameraCentroids& camera : centroids)
    CheckArgument(camera.frames.size() == frames.size(),
                  "CheckBumpedCameras: every camera needs one centroid list per frame");
  if (!options.enabled) return {};
  BumpChecker checker(rig, known, skip, centroids, frames, options);
  return checker.Run();
}

}  // namespace hamilton
