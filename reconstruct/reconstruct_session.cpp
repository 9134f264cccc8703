#include "reconstruct/reconstruct_session.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>

#include "core/error.h"
#include "core/io/c3d.h"
#include "core/io/fills_csv.h"
#include "core/io/text_io.h"
#include "core/io/trc.h"
#include "core/parallel.h"
#include "core/session.h"
#include "reconstruct/undistort.h"

namespace hamilton {

std::string ReconstructOptions::Check() const {
  for (const std::string& problem :
       {correspondence.Check(), tracking.Check(), labelling.Check(), linking.Check(),
        smoothing.Check(), gap_fill.Check(), images.Check()})
    if (!problem.empty()) return problem;
  if (num_threads < 0) return "num_threads must not be negative";
  return "";
}

namespace {

// Correspondence of every frame, on several threads; progress from the calling thread.
std::vector<std::vector<FramePoint>> FindAllPoints(const Rig& rig,
                                                   const std::vector<CameraCentroids>& centroids,
                                                   int num_frames,
                                                   const ReconstructOptions& options,
                                                   const ReconstructProgress& progress) {
  std::vector<std::vector<FramePoint>> frames(num_frames);
  std::atomic<int> done{0};
  int last_reported = 0;
  // At least 16 frames a thread: fewer do not pay for starting one.
  const int threads = ThreadCount(options.num_threads, num_frames / 16);
  const RigGeometry geometry = ComputeRigGeometry(rig);  // once for the take
  ParallelFor(num_frames, threads, [&](long f, int thread) {
    std::vector<const std::vector<Centroid>*> views(rig.cameras.size());
    for (size_t c = 0; c < rig.cameras.size(); ++c) views[c] = &centroids[c].frames[f];
    frames[f] =
        FindCorrespondences(rig, geometry, UndistortFrame(rig, views), options.correspondence);
    const int count = ++done;
    // Progress from the calling thread (thread 0) alone, about every 1 %.
    if (thread == 0 && progress && count - last_reported >= std::max(1, num_frames / 100)) {
      last_reported = count;
      progress("correspondence", static_cast<double>(count) / num_frames);
    }
  });
  if (progress) progress("correspondence", 1.0);
  return frames;
}

uint8_t CameraMask(const FramePoint& point) {
  uint8_t mask = 0;
  for (const auto& [camera, centroid] : point.views)
    if (camera < 7) mask |= static_cast<uint8_t>(1u << camera);
  return mask;
}

// Writes the samples of `track_ids` into column m.
void WriteColumn(const std::vector<std::vector<FramePoint>>& frames,
                 const std::vector<Track>& tracks, const std::vector<int>& track_ids, int m,
                 MarkerTrajectories* out, long* samples) {
  for (int t : track_ids) {
    const Track& track = tracks[t];
    for (int f = track.first_frame; f <= track.last_frame(); ++f) {
      if (!track.Has(f)) continue;
      const FramePoint& p = frames[f][track.PointAt(f)];
      // C3D's residual: > 0 for a measured sample, in metres here.
      const float residual = std::max(1e-7f, static_cast<float>(p.rms_ray_distance_m));
      out->Set(f, m, p.position, residual, CameraMask(p));
      ++*samples;
    }
  }
}

std::string Numbered(char prefix, int i) {
  char name[16];
  std::snprintf(name, sizeof(name), "%c%03d", prefix, i);
  return name;
}

}  // namespace

MarkerTrajectories Reconstruct(const Rig& rig, const std::vector<CameraCentroids>& centroids,
                               double rate_hz, const Skeleton* skeleton,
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

  const std::vector<std::vector<FramePoint>> frames =
      FindAllPoints(rig, centroids, num_frames, options, progress);
  if (progress) progress("tracking", 0.0);
  TrackingSummary tracking_summary;
  const std::vector<Track> tracks =
      TrackPoints(frames, rate_hz, options.tracking, &tracking_summary);
  s.tracks = tracking_summary.tracks;

  MarkerTrajectories out;
  out.rate_hz = rate_hz;
  long samples = 0;
  const bool labelled = skeleton && !skeleton->markers.empty();
  if (labelled) {
    if (progress) progress("labelling", 0.0);
    const std::vector<int> labels =
        LabelTracks(*skeleton, frames, tracks, rate_hz, options.labelling, &s.labelling);
    s.labelled_tracks = s.labelling.labelled_tracks;
    std::vector<std::vector<int>> columns(skeleton->markers.size());
    std::vector<std::vector<int>> unlabelled;
    for (size_t t = 0; t < tracks.size(); ++t) {
      if (labels[t] >= 0) {
        columns[labels[t]].push_back(static_cast<int>(t));
      } else if (!options.drop_unlabelled &&
                 tracks[t].NumObserved() >= options.labelling.min_track_frames) {
        unlabelled.push_back({static_cast<int>(t)});
      }
    }
    for (const MarkerAttachment& m : skeleton->markers) out.labels.push_back(m.name);
    for (size_t u = 0; u < unlabelled.size(); ++u) out.labels.push_back(Numbered('U', u + 1));
    out.Resize(num_frames);
    for (size_t m = 0; m < columns.size(); ++m)
      WriteColumn(frames, tracks, columns[m], static_cast<int>(m), &out, &samples);
    for (size_t u = 0; u < unlabelled.size(); ++u)
      WriteColumn(frames, tracks, unlabelled[u], static_cast<int>(columns.size() + u), &out,
                  &samples);
  } else {
    if (progress) progress("linking", 0.0);
    const std::vector<std::vector<int>> columns =
        LinkTracks(frames, tracks, rate_hz, options.linking);
    for (size_t m = 0; m < columns.size(); ++m) out.labels.push_back(Numbered('M', m + 1));
    out.Resize(num_frames);
    for (size_t m = 0; m < columns.size(); ++m)
      WriteColumn(frames, tracks, columns[m], static_cast<int>(m), &out, &samples);
  }
  SmoothTrajectories(&out, options.smoothing);
  s.gap_fill = FillGaps(&out, options.gap_fill);

  long points = 0, views = 0;
  double residual_sum = 0.0;
  for (const std::vector<FramePoint>& frame : frames)
    for (const FramePoint& p : frame) {
      ++points;
      views += p.num_views();
      residual_sum += p.rms_px;
    }
  for (const CameraCentroids& camera : centroids)
    for (const std::vector<Centroid>& frame : camera.frames) s.centroids += frame.size();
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
  std::optional<Skeleton> skeleton;
  if (std::filesystem::exists(paths.skeleton_toml()))
    skeleton = ReadSkeletonToml(paths.skeleton_toml());

  ReconstructSummary summary;
  MarkerTrajectories trajectories =
      Reconstruct(rig, centroids, session.rate_hz, skeleton ? &*skeleton : nullptr, options,
                  &summary, progress);
  summary.images = images;  // Reconstruct fills the rest of the summary
  trajectories.first_frame = 0;
  std::filesystem::create_directories(paths.results());
  summary.c3d_path = paths.markers_c3d();
  summary.trc_path = paths.markers_trc();
  WriteC3dTrajectories(summary.c3d_path, trajectories);
  WriteTrc(summary.trc_path, trajectories);
  summary.fills_path = paths.fills_csv();
  WriteFillsCsv(summary.fills_path, summary.gap_fill.fills);
  return summary;
}

}  // namespace hamilton
