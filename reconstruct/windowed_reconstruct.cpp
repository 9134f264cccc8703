#include "reconstruct/windowed_reconstruct.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.h"

namespace hamilton {

std::string WindowOptions::Check() const {
  if (!(window_s > 0.0 && window_s <= 1e6)) return "window_s must be in (0, 1e6] seconds";
  if (!(overlap_s >= 0.0 && overlap_s <= window_s))
    return "overlap_s must be in [0, window_s] seconds";
  return "";
}

int WindowOptions::WindowFrames(double rate_hz) const {
  return std::max(1, static_cast<int>(std::lround(window_s * rate_hz)));
}

int WindowOptions::OverlapFrames(double rate_hz) const {
  return static_cast<int>(std::lround(overlap_s * rate_hz));
}

namespace {

// The point counts of the cores, each frame once.
struct PointTotals {
  long points = 0, views = 0, samples = 0;
  double residual = 0.0;
  long valid = 0, slots = 0;  // output samples present / all, over the cores
};

// The window's events (frames in window frames) in its core: an event seen by two windows, in
// one's core and the other's overlap, is counted once, by the window whose core holds it (a track
// that crosses a boundary by the window where it starts).
int CountInCore(const std::vector<int>& frames, int core_offset, int core_frames) {
  return static_cast<int>(std::count_if(frames.begin(), frames.end(), [&](int f) {
    return f >= core_offset && f < core_offset + core_frames;
  }));
}

void AddCounts(const ReconstructSummary& w, int core_offset, int core_frames,
               ReconstructSummary* total, PointTotals* points) {
  for (int f = core_offset; f < core_offset + core_frames; ++f) {
    const FramePointCounts& counts = w.frame_points[f];
    points->points += counts.points;
    points->views += counts.views;
    points->residual += counts.residual_px;
    points->samples += counts.samples;
  }
  const auto in_core = [&](const std::vector<int>& frames) {
    return CountInCore(frames, core_offset, core_frames);
  };
  total->track_rays.points_dropped += in_core(w.track_rays.dropped_point_frames);
  total->track_rays.tracks_dropped += in_core(w.track_rays.dropped_track_frames);
  total->track_rays.tracks_split += in_core(w.track_rays.split_frames);
  total->tracks += in_core(w.track_first_frames);
  total->labelled_tracks += in_core(w.labelled_track_first_frames);
  total->swaps_repaired += in_core(w.swap_repair_frames);
  total->gap_fill.gaps_left += in_core(w.gap_fill.left_frames);
}

void AddBumpCheck(const BumpCheckSummary& w, const WindowSpan& span, BumpCheckSummary* total) {
  if (!w.ran) return;
  if (!total->ran) total->noise_floor_px = w.noise_floor_px;  // the first window's
  total->ran = true;
  total->rounds = std::max(total->rounds, w.rounds);
  total->frames_sampled += w.frames_sampled;
  total->seconds += w.seconds;
  for (const CameraChange& c : WindowChangesInCore(w.changes, span)) total->changes.push_back(c);
  for (const CameraChange& c : WindowChangesInCore(w.unrepaired, span))
    total->unrepaired.push_back(c);
}

// The fills' counts from the stitched records.
void CountFills(GapFillSummary* fill) {
  fill->gaps_filled = static_cast<int>(fill->fills.size());
  fill->samples_filled = 0;
  for (int& n : fill->gaps_by_method) n = 0;
  for (int& n : fill->samples_by_method) n = 0;
  for (const FillRecord& r : fill->fills) {
    const int samples = r.last_frame - r.first_frame + 1;
    fill->samples_filled += samples;
    FillMethod method;
    if (!ParseFillMethod(r.method, &method)) continue;
    ++fill->gaps_by_method[static_cast<int>(method)];
    fill->samples_by_method[static_cast<int>(method)] += samples;
  }
}

void Finalise(const PointTotals& p, ReconstructSummary* s) {
  const double points = static_cast<double>(p.points);
  s->points_per_frame = s->frames > 0 ? points / s->frames : 0.0;
  s->mean_views_per_point = p.points > 0 ? static_cast<double>(p.views) / points : 0.0;
  s->mean_residual_px = p.points > 0 ? p.residual / points : 0.0;
  s->labelled_share = p.points > 0 ? static_cast<double>(p.samples) / points : 0.0;
  s->coverage = p.slots > 0 ? static_cast<double>(p.valid) / p.slots : 0.0;
  CountFills(&s->gap_fill);
}

// Each camera's centroids in frames [first, first + count).
std::vector<long> CountCentroids(const std::vector<CameraCentroids>& centroids, int first,
                                 int count) {
  std::vector<long> n(centroids.size(), 0);
  for (size_t c = 0; c < centroids.size(); ++c)
    for (int f = first; f < first + count; ++f)
      n[c] += static_cast<long>(centroids[c].frames[f].size());
  return n;
}

// Adds a window core's per-camera centroids read and masked to the take's.
void AddCentroidCounts(const std::vector<long>& read, const std::vector<long>& kept,
                       ReconstructSummary* total) {
  std::vector<long>& masked = total->reflections.camera_masked_centroids;
  total->camera_centroids.resize(read.size(), 0);
  masked.resize(read.size(), 0);
  for (size_t c = 0; c < read.size(); ++c) {
    total->camera_centroids[c] += read[c];
    total->centroids += read[c];
    masked[c] += read[c] - kept[c];
    total->reflections.masked_centroids += read[c] - kept[c];
  }
}

// The ghosts of a window's core frames (the overlap's are the neighbouring cores').
void AddCoreGhosts(const std::vector<int>& window_ghosts, int core_offset, int core_frames,
                   ReconstructSummary* total) {
  for (int f = core_offset; f < core_offset + core_frames; ++f) {
    const int ghosts = f < static_cast<int>(window_ghosts.size()) ? window_ghosts[f] : 0;
    total->ghosts_per_frame.push_back(ghosts);
    total->ghost_points += ghosts;
  }
}

// The first pass: the static reflections of the whole take, a window's core at a time.
std::vector<ReflectionMask> TakeReflectionMasks(const Rig& rig, int num_frames,
                                                const std::vector<WindowSpan>& spans,
                                                const OpenCentroids& open,
                                                const CaptureReflectionOptions& options,
                                                CaptureReflectionSummary* summary) {
  std::vector<ReflectionMask> spots(rig.cameras.size());
  if (!options.enabled) return spots;
  std::vector<StaticSpotGrid> grids(rig.cameras.size(), StaticSpotGrid(options.mask));
  const CentroidRange read = open();
  for (const WindowSpan& span : spans) {
    const std::vector<CameraCentroids> core =
        read(span.core_first, span.core_frames(), span.core_end);
    for (size_t c = 0; c < grids.size(); ++c) grids[c].Add(span.core_first, core[c]);
  }
  for (size_t c = 0; c < grids.size(); ++c) spots[c] = grids[c].Mask(num_frames);
  return MasksFromStaticSpots(rig, spots, options, summary);
}

void ApplyMasksInPlace(const std::vector<ReflectionMask>& masks,
                       std::vector<CameraCentroids>* centroids) {
  for (size_t c = 0; c < centroids->size(); ++c)
    if (!masks[c].centers.empty())
      for (std::vector<Centroid>& frame : (*centroids)[c].frames) frame = masks[c].Apply(frame);
}

void CountSamples(const MarkerTrajectories& chunk, PointTotals* p) {
  for (float r : chunk.residuals) p->valid += r >= 0.0f ? 1 : 0;
  p->slots += static_cast<long>(chunk.residuals.size());
}

}  // namespace

ReconstructSummary ReconstructWindowed(const Rig& rig, int num_frames, double rate_hz,
                                       const Skeleton& skeleton, const OpenCentroids& centroids,
                                       const TrajectoryChunkSink& sink,
                                       const ReconstructOptions& options,
                                       const WindowOptions& window,
                                       const ReconstructProgress& progress) {
  const std::string problem = window.Check();
  CheckArgument(problem.empty(), "WindowOptions: " + problem);
  CheckArgument(!skeleton.markers.empty() && options.drop_unlabelled,
                "ReconstructWindowed: needs a marker set and drop_unlabelled (fixed columns)");
  CheckArgument(rate_hz > 0.0 && num_frames >= 0,
                "ReconstructWindowed: need rate_hz > 0, num_frames >= 0");
  const auto start = std::chrono::steady_clock::now();
  const std::vector<WindowSpan> spans =
      TakeWindows(num_frames, window.WindowFrames(rate_hz), window.OverlapFrames(rate_hz));
  ReconstructSummary total;
  total.frames = num_frames;
  total.cameras = static_cast<int>(rig.cameras.size());
  total.labelled = true;
  if (progress) progress("reflections", 0.0);
  const std::vector<ReflectionMask> masks = TakeReflectionMasks(
      rig, num_frames, spans, centroids, options.reflections, &total.reflections);
  ReconstructOptions window_options = options;
  window_options.reflections.enabled = false;  // masked with the take's masks instead
  PointTotals points;
  const CentroidRange read = centroids();
  for (size_t k = 0; k < spans.size(); ++k) {
    const WindowSpan& span = spans[k];
    if (progress) progress("windows", static_cast<double>(k) / spans.size());
    const int next_first = k + 1 < spans.size() ? spans[k + 1].read_first : num_frames;
    std::vector<CameraCentroids> window_centroids =
        read(span.read_first, span.read_end - span.read_first, next_first);
    const int core_offset = span.core_first - span.read_first;
    const std::vector<long> core_read =
        CountCentroids(window_centroids, core_offset, span.core_frames());
    ApplyMasksInPlace(masks, &window_centroids);  // one copy of the window, not two
    AddCentroidCounts(core_read, CountCentroids(window_centroids, core_offset, span.core_frames()),
                      &total);
    const Rig window_rig = RigAtFrame(rig, total.bump_check.changes, span.read_first);
    ReconstructSummary w;
    const MarkerTrajectories out =
        Reconstruct(window_rig, window_centroids, rate_hz, &skeleton, window_options, &w);
    if (k == 0) total.labelling = w.labelling;
    AddCounts(w, core_offset, span.core_frames(), &total, &points);
    AddCoreGhosts(w.ghosts_per_frame, core_offset, span.core_frames(), &total);
    AddBumpCheck(w.bump_check, span, &total.bump_check);
    AppendWindowLabels(w.labels, span, &total.labels);
    AppendWindowFills(w.gap_fill.fills, span, &total.gap_fill.fills);
    MarkerTrajectories chunk = SliceFrames(out, core_offset, span.core_frames());
    chunk.first_frame = span.core_first;
    CountSamples(chunk, &points);
    total.markers = chunk.num_markers();
    sink(chunk);
  }
  Finalise(points, &total);
  total.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  total.frames_per_second = total.seconds > 0.0 ? num_frames / total.seconds : 0.0;
  if (progress) progress("windows", 1.0);
  return total;
}

}  // namespace hamilton
