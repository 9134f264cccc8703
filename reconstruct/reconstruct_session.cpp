#include "reconstruct/reconstruct_session.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>

#include "core/error.h"
#include "core/io/c3d.h"
#include "core/io/text_io.h"
#include "core/io/trc.h"
#include "core/parallel.h"
#include "core/session.h"
#include "reconstruct/label_confidence.h"
#include "reconstruct/session_records.h"
#include "reconstruct/undistort.h"

namespace hamilton {

std::string ReconstructOptions::Check() const {
  for (const std::string& problem :
       {reflections.Check(), correspondence.Check(), ghosts.Check(), tracking.Check(),
        track_rays.Check(), labelling.Check(), swaps.Check(), linking.Check(), smoothing.Check(),
        gap_fill.Check(), images.Check(), bump_check.Check(), predicted_matching.Check()})
    if (!problem.empty()) return problem;
  if (num_threads < 0) return "num_threads must not be negative";
  return "";
}

namespace {

// A rig valid from a frame on, with what the correspondence computes of it once.
struct RigEpoch {
  RigEpoch(int from, Rig r)
      : from_frame(from), rig(std::move(r)), geometry(ComputeRigGeometry(rig)), undistorter(rig) {}
  int from_frame = 0;
  Rig rig;
  RigGeometry geometry;
  RigUndistorter undistorter;
};

// The points of frames [first, last) in order, each with the rig valid in it (the last epoch
// starting at or before it), ghosts dropped (ghosts_per_frame[f]: how many in frame f): the
// predicted matcher from a fresh start, or the full matcher on every frame. `on_frame` is called
// after each frame.
PredictedMatchingSummary FindStretchPoints(const std::vector<RigEpoch>& epochs,
                                           const std::vector<CameraCentroids>& centroids, int first,
                                           int last, const ReconstructOptions& options,
                                           const std::function<void()>& on_frame,
                                           std::vector<std::vector<FramePoint>>* frames,
                                           std::vector<int>* ghosts_per_frame) {
  PredictedMatcher matcher(options.correspondence, options.ghosts, options.predicted_matching);
  FullMatcher full_matcher;  // without predictions: the full matcher on every frame
  FrameViews views;          // reused from frame to frame
  std::vector<const std::vector<Centroid>*> lists(centroids.size());
  for (int f = first; f < last; ++f) {
    size_t e = epochs.size() - 1;
    while (e > 0 && epochs[e].from_frame > f) --e;
    const RigEpoch& epoch = epochs[e];
    for (size_t c = 0; c < centroids.size(); ++c) lists[c] = &centroids[c].frames[f];
    epoch.undistorter.Undistort(lists, &views);
    if (options.predicted_matching.enabled) {
      (*frames)[f] = matcher.Next(epoch.rig, epoch.geometry, views, &(*ghosts_per_frame)[f]);
    } else {
      (*frames)[f] = full_matcher.Find(epoch.rig, epoch.geometry, views, options.correspondence);
      (*ghosts_per_frame)[f] =
          DropGhostPoints(epoch.rig, epoch.geometry, options.ghosts, &(*frames)[f]);
    }
    on_frame();
  }
  return matcher.summary();
}

// Correspondence of frames [first_frame, frames->size()), in stretches on several threads (the
// stretches, not the threads, decide the result), each frame with the rig valid in it (`changes`:
// cameras that moved), then the ghost points dropped (ghosts_per_frame[f]: how many in frame f);
// progress from the calling thread.
PredictedMatchingSummary FindAllPoints(const Rig& base_rig,
                                       const std::vector<CameraChange>& changes,
                                       const std::vector<CameraCentroids>& centroids,
                                       int first_frame, const ReconstructOptions& options,
                                       const ReconstructProgress& progress,
                                       std::vector<std::vector<FramePoint>>* frames,
                                       std::vector<int>* ghosts_per_frame) {
  const int num_frames = static_cast<int>(frames->size()) - first_frame;
  // One rig per stretch between changes: frame f uses the last one starting at or before it.
  std::vector<RigEpoch> epochs;
  epochs.emplace_back(0, RigAtFrame(base_rig, changes, 0));
  for (const CameraChange& change : changes)
    epochs.emplace_back(change.from_frame, RigAtFrame(base_rig, changes, change.from_frame));
  // The full matcher has no state from frame to frame: 16 frames a job, as many as pay for a
  // thread.
  const int stretch =
      options.predicted_matching.enabled ? options.predicted_matching.stretch_frames : 16;
  const long jobs = (num_frames + stretch - 1) / stretch;
  std::vector<PredictedMatchingSummary> summaries(jobs);
  std::atomic<int> done{0};
  int last_reported = 0;
  ParallelFor(jobs, ThreadCount(options.num_threads, jobs), [&](long job, int thread) {
    const int first = first_frame + static_cast<int>(job) * stretch;
    const int last = std::min(first + stretch, first_frame + num_frames);
    // Progress from the calling thread (thread 0) alone, about every 1 %.
    const auto on_frame = [&] {
      const int count = ++done;
      if (thread == 0 && progress && count - last_reported >= std::max(1, num_frames / 100)) {
        last_reported = count;
        progress("correspondence", static_cast<double>(count) / num_frames);
      }
    };
    summaries[job] = FindStretchPoints(epochs, centroids, first, last, options, on_frame, frames,
                                       ghosts_per_frame);
  });
  if (progress) progress("correspondence", 1.0);
  PredictedMatchingSummary summary;
  for (const PredictedMatchingSummary& s : summaries) summary.Add(s);
  return summary;
}

// Rounds of the bumped-camera check (reconstruct/bump_check.h): each repairs the camera with the
// most significant step, and the frames from its first change on are found again with the poses
// valid in them, until a round finds nothing.
BumpCheckSummary CheckAndRepairBumps(const Rig& rig, const std::vector<CameraCentroids>& centroids,
                                     const ReconstructOptions& options,
                                     const ReconstructProgress& progress,
                                     std::vector<std::vector<FramePoint>>* frames,
                                     std::vector<int>* ghosts_per_frame) {
  const auto start = std::chrono::steady_clock::now();
  BumpCheckOptions bump_check = options.bump_check;
  if (bump_check.num_threads == 0) bump_check.num_threads = options.num_threads;
  BumpCheckSummary summary;
  std::vector<int> skip;  // cameras with an unrepaired step: not looked at again
  for (int round = 0; round < bump_check.max_rounds; ++round) {
    if (progress) progress("bump check", static_cast<double>(round) / bump_check.max_rounds);
    const BumpCheckSummary found =
        CheckBumpedCameras(rig, summary.changes, skip, centroids, *frames, bump_check);
    for (const CameraChange& step : found.unrepaired) {
      summary.unrepaired.push_back(step);
      skip.push_back(step.camera);
    }
    if (round == 0) {  // the noise floors as the take was before any repair
      summary.ran = true;
      summary.frames_sampled = found.frames_sampled;
      summary.noise_floor_px = found.noise_floor_px;
    }
    summary.rounds = round + 1;
    if (found.changes.empty() && found.unrepaired.empty()) break;  // nothing (more) moved
    if (found.changes.empty()) continue;  // the camera found is skipped from now on
    summary.changes.insert(summary.changes.end(), found.changes.begin(), found.changes.end());
    std::stable_sort(
        summary.changes.begin(), summary.changes.end(),
        [](const CameraChange& a, const CameraChange& b) { return a.from_frame < b.from_frame; });
    FindAllPoints(rig, summary.changes, centroids, found.changes.front().from_frame, options,
                  progress, frames, ghosts_per_frame);
  }
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

uint8_t CameraMask(const FramePoint& point) {
  uint8_t mask = 0;
  for (const auto& [camera, centroid] : point.views)
    if (camera < 7) mask |= static_cast<uint8_t>(1u << camera);
  return mask;
}

std::string Numbered(char prefix, int i) {
  char name[16];
  std::snprintf(name, sizeof(name), "%c%03d", prefix, i);
  return name;
}

// Writes the samples of `track_ids` into column m, counting them per frame in *counts (if given).
void WriteColumn(const std::vector<std::vector<FramePoint>>& frames,
                 const std::vector<Track>& tracks, const std::vector<int>& track_ids, int m,
                 MarkerTrajectories* out, std::vector<FramePointCounts>* counts) {
  for (int t : track_ids) {
    const Track& track = tracks[t];
    for (int f = track.first_frame; f <= track.last_frame(); ++f) {
      if (!track.Has(f)) continue;
      const FramePoint& p = frames[f][track.PointAt(f)];
      // C3D's residual: > 0 for a measured sample, in metres here.
      const float residual = std::max(1e-7f, static_cast<float>(p.rms_ray_distance_m));
      out->Set(f, m, p.position, residual, CameraMask(p));
      if (counts != nullptr) ++(*counts)[f].samples;
    }
  }
}

// The tracks no label took, one per column ("U001", ...), smoothed as the output is.
MarkerTrajectories UnlabelledTracks(const std::vector<std::vector<FramePoint>>& frames,
                                    const std::vector<Track>& tracks,
                                    const std::vector<std::vector<int>>& unlabelled, double rate_hz,
                                    const SmoothingOptions& smoothing) {
  MarkerTrajectories out;
  out.rate_hz = rate_hz;
  for (size_t u = 0; u < unlabelled.size(); ++u) out.labels.push_back(Numbered('U', u + 1));
  out.Resize(static_cast<int>(frames.size()));
  for (size_t u = 0; u < unlabelled.size(); ++u)
    WriteColumn(frames, tracks, unlabelled[u], static_cast<int>(u), &out, nullptr);
  SmoothTrajectories(&out, smoothing);
  return out;
}

// The label of every track: one subject without a prefix as ever (reconstruct/labelling.h),
// several each labelling its own (reconstruct/subject_labelling.h); labels index
// combined.markers.
std::vector<int> LabelAllTracks(const std::vector<PrefixedSkeleton>& subjects,
                                const Skeleton& combined,
                                const std::vector<std::vector<FramePoint>>& frames,
                                const std::vector<Track>& tracks, double rate_hz,
                                const ReconstructOptions& options, ReconstructSummary* s) {
  if (subjects.size() == 1 && subjects.front().prefix.empty())
    return LabelTracks(combined, frames, tracks, rate_hz, options.labelling, &s->labelling);
  const std::vector<int> labels =
      LabelSubjectTracks(subjects, frames, tracks, rate_hz, options.labelling, options.num_threads,
                         &s->subject_labelling);
  s->labelling = s->subject_labelling.subjects.front();
  s->labelling.labelled_tracks =
      static_cast<int>(std::count_if(labels.begin(), labels.end(), [](int l) { return l >= 0; }));
  s->labelling.unlabelled_tracks = static_cast<int>(tracks.size()) - s->labelling.labelled_tracks;
  return labels;
}

// The skeletons that label the take: DIR/skeleton.toml (no prefix), or with [[subject]] tables
// every subject's skeleton file that exists, with its prefix.
std::vector<PrefixedSkeleton> SessionSkeletons(const SessionPaths& paths,
                                               const SessionConfig& session) {
  std::vector<PrefixedSkeleton> subjects;
  if (session.subjects.empty()) {
    if (std::filesystem::exists(paths.skeleton_toml()))
      subjects.push_back({"", ReadSkeletonToml(paths.skeleton_toml())});
    return subjects;
  }
  for (const SessionSubject& subject : session.subjects)
    if (std::filesystem::exists(paths.subject_skeleton(subject)))
      subjects.push_back({subject.prefix, ReadSkeletonToml(paths.subject_skeleton(subject))});
  return subjects;
}

// results/unlabelled.c3d with the tracks no label took; none: no file (a stale one removed).
void WriteUnlabelledTracks(const std::filesystem::path& path, MarkerTrajectories* unlabelled) {
  if (unlabelled->num_markers() == 0) {
    std::filesystem::remove(path);
    return;
  }
  unlabelled->first_frame = 0;
  WriteC3dTrajectories(path, *unlabelled);
}

}  // namespace

MarkerTrajectories Reconstruct(const Rig& rig, const std::vector<CameraCentroids>& centroids,
                               double rate_hz, const Skeleton* skeleton,
                               const ReconstructOptions& options, ReconstructSummary* summary,
                               const ReconstructProgress& progress) {
  std::vector<PrefixedSkeleton> subjects;
  if (skeleton) subjects.push_back({"", *skeleton});
  return Reconstruct(rig, centroids, rate_hz, subjects, options, summary, progress);
}

MarkerTrajectories Reconstruct(const Rig& rig, const std::vector<CameraCentroids>& centroids,
                               double rate_hz, const std::vector<PrefixedSkeleton>& subjects,
                               const ReconstructOptions& options, ReconstructSummary* summary,
                               const ReconstructProgress& progress) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  CheckArgument(rate_hz > 0.0, "Reconstruct: rate_hz must be positive");
  CheckArgument(centroids.size() == rig.cameras.size(),
                "Reconstruct: one centroid list per rig camera is needed");
  const auto start = std::chrono::steady_clock::now();
  const int num_frames = centroids.empty() ? 0 : static_cast<int>(centroids[0].frames.size());
  for (const CameraCentroids& c : centroids)
    CheckArgument(static_cast<int>(c.frames.size()) == num_frames,
                  "Reconstruct: every camera needs the same number of frames");
  ReconstructSummary s;
  s.frames = num_frames;
  s.cameras = static_cast<int>(rig.cameras.size());

  const std::vector<ReflectionMask> masks =
      FindCaptureReflections(rig, centroids, options.reflections, &s.reflections);
  std::vector<CameraCentroids> masked_copy;  // only when a mask holds a spot
  const std::vector<CameraCentroids>& masked =
      MaskedCentroids(centroids, masks, &masked_copy, &s.reflections);
  std::vector<std::vector<FramePoint>> frames(num_frames);
  std::vector<int> ghosts_per_frame(num_frames, 0);
  s.predicted_matching =
      FindAllPoints(rig, {}, masked, 0, options, progress, &frames, &ghosts_per_frame);
  if (options.bump_check.enabled)
    s.bump_check = CheckAndRepairBumps(rig, masked, options, progress, &frames, &ghosts_per_frame);
  s.ghost_points = 0;
  for (int g : ghosts_per_frame) s.ghost_points += g;
  s.ghosts_per_frame = ghosts_per_frame;
  if (progress) progress("tracking", 0.0);
  TrackingSummary tracking_summary;
  const std::vector<Track> tracked =
      TrackPoints(frames, rate_hz, options.tracking, &tracking_summary);
  for (const Track& t : tracked) s.track_first_frames.push_back(t.first_frame);
  const std::vector<Track> tracks =
      ApplyTrackRayRules(tracked, frames, options.track_rays, &s.track_rays);
  s.tracks = tracking_summary.tracks;
  s.frame_points.assign(num_frames, FramePointCounts{});

  MarkerTrajectories out;
  out.rate_hz = rate_hz;
  const std::optional<Skeleton> skeleton =
      subjects.empty() ? std::nullopt : std::optional(CombineSkeletons(subjects));
  const bool labelled = skeleton && !skeleton->markers.empty();
  if (labelled) {
    if (progress) progress("labelling", 0.0);
    const std::vector<int> labels =
        LabelAllTracks(subjects, *skeleton, frames, tracks, rate_hz, options, &s);
    s.labelled_tracks = s.labelling.labelled_tracks;
    std::vector<std::vector<int>> columns(skeleton->markers.size());
    std::vector<std::vector<int>> unlabelled;
    std::vector<LabelStretch> stretches;
    for (size_t t = 0; t < tracks.size(); ++t) {
      if (labels[t] >= 0) {
        columns[labels[t]].push_back(static_cast<int>(t));
        s.labelled_track_first_frames.push_back(tracks[t].first_frame);
        stretches.push_back({labels[t], tracks[t].first_frame, tracks[t].last_frame(), false});
      } else if (tracks[t].NumObserved() >= options.labelling.min_track_frames) {
        unlabelled.push_back({static_cast<int>(t)});
      }
    }
    if (options.drop_unlabelled) {
      s.unlabelled = UnlabelledTracks(frames, tracks, unlabelled, rate_hz, options.smoothing);
      unlabelled.clear();
    }
    for (const MarkerAttachment& m : skeleton->markers) out.labels.push_back(m.name);
    for (size_t u = 0; u < unlabelled.size(); ++u) out.labels.push_back(Numbered('U', u + 1));
    out.Resize(num_frames);
    for (size_t m = 0; m < columns.size(); ++m)
      WriteColumn(frames, tracks, columns[m], static_cast<int>(m), &out, &s.frame_points);
    for (size_t u = 0; u < unlabelled.size(); ++u)
      WriteColumn(frames, tracks, unlabelled[u], static_cast<int>(columns.size() + u), &out,
                  &s.frame_points);
    std::vector<SwapRepair> repairs;
    s.labels = RepairSwapsAndRateLabels(*skeleton, options.swaps, stretches, &out, &repairs);
    s.swaps_repaired = static_cast<int>(repairs.size());
    for (const SwapRepair& r : repairs) s.swap_repair_frames.push_back(r.first_frame);
  } else {
    if (progress) progress("linking", 0.0);
    const std::vector<std::vector<int>> columns =
        LinkTracks(frames, tracks, rate_hz, options.linking);
    for (size_t m = 0; m < columns.size(); ++m) out.labels.push_back(Numbered('M', m + 1));
    out.Resize(num_frames);
    for (size_t m = 0; m < columns.size(); ++m)
      WriteColumn(frames, tracks, columns[m], static_cast<int>(m), &out, &s.frame_points);
  }
  SmoothTrajectories(&out, options.smoothing);
  s.gap_fill = FillGaps(&out, options.gap_fill);

  long points = 0, views = 0, samples = 0;
  double residual_sum = 0.0;
  for (int f = 0; f < num_frames; ++f) {
    FramePointCounts& counts = s.frame_points[f];
    for (const FramePoint& p : frames[f]) {
      ++counts.points;
      counts.views += p.num_views();
      counts.residual_px += p.rms_px;
      residual_sum += p.rms_px;
    }
    points += counts.points;
    views += counts.views;
    samples += counts.samples;
  }
  for (const CameraCentroids& camera : centroids) {
    s.camera_centroids.push_back(0);
    for (const std::vector<Centroid>& frame : camera.frames)
      s.camera_centroids.back() += frame.size();
    s.centroids += s.camera_centroids.back();
  }
  s.points_per_frame = num_frames > 0 ? static_cast<double>(points) / num_frames : 0.0;
  s.mean_views_per_point = points > 0 ? static_cast<double>(views) / points : 0.0;
  s.mean_residual_px = points > 0 ? residual_sum / points : 0.0;
  s.labelled = labelled;
  s.labelled_share = points > 0 ? static_cast<double>(samples) / points : 0.0;
  s.markers = out.num_markers();
  long valid = 0;
  for (float r : out.residuals)
    if (r >= 0.0f) ++valid;
  s.coverage = out.residuals.empty() ? 0.0 : static_cast<double>(valid) / out.residuals.size();
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  s.frames_per_second = s.seconds > 0.0 ? num_frames / s.seconds : 0.0;
  if (progress) progress("done", 1.0);
  if (summary) *summary = s;
  return out;
}

ReconstructSummary ReconstructSession(const std::filesystem::path& dir,
                                      const ReconstructOptions& options,
                                      const ReconstructProgress& progress) {
  const SessionPaths paths(dir);
  const ImageCentroidSummary images = DetectSessionCentroids(
      dir, options.images,
      progress ? ImageCentroidProgress([&](double f) { progress("blobs", f); })
               : ImageCentroidProgress());
  const SessionConfig session = ReadSessionToml(paths.session_toml());
  const Rig file_rig = ReadRigToml(paths.rig_toml());
  CheckInput(session.rate_hz > 0.0, paths.session_toml().string(), "[session].rate_hz",
             "the frame rate must be positive");
  // The rig in session.toml's camera order.
  Rig rig;
  rig.adjusted = file_rig.adjusted;
  rig.error_px = file_rig.error_px;
  std::vector<CameraCentroids> centroids;
  for (const std::string& name : session.cameras) {
    const std::optional<int> index = file_rig.Find(name);
    CheckInput(index.has_value(), paths.rig_toml().string(), "[" + name + "]",
               "camera '" + name + "' of session.toml is not in the rig");
    rig.cameras.push_back(file_rig.cameras[*index]);
    centroids.push_back(ReadCentroidCsv(paths.capture_csv(name), session.frames));
  }
  // [session].frames = 0: the take is as long as the images detected just now, else as the
  // longest centroid file (cameras with fewer rows have no centroids in the frames they lack).
  if (session.frames == 0) {
    size_t frames = images.cameras.empty() ? 0 : static_cast<size_t>(images.frames);
    if (frames == 0)
      for (const CameraCentroids& camera : centroids)
        frames = std::max(frames, camera.frames.size());
    for (CameraCentroids& camera : centroids) camera.frames.resize(frames);
  }
  CheckInput(rig.cameras.size() >= 2, paths.session_toml().string(), "[session].cameras",
             "reconstruction needs at least two cameras");
  ReconstructSummary summary;
  MarkerTrajectories trajectories =
      Reconstruct(rig, centroids, session.rate_hz, SessionSkeletons(paths, session), options,
                  &summary, progress);
  summary.images = images;  // Reconstruct fills the rest of the summary
  trajectories.first_frame = 0;
  std::filesystem::create_directories(paths.results());
  WriteC3dTrajectories(paths.markers_c3d(), trajectories);
  WriteTrc(paths.markers_trc(), trajectories);
  WriteUnlabelledTracks(paths.unlabelled_c3d(), &summary.unlabelled);
  WriteReconstructionRecords(paths, session, rig, &summary);
  return summary;
}

}  // namespace hamilton
