// Summary -> results/reconstruction.toml figures (reconstruct/reconstruction_figures.h).
#include "reconstruct/reconstruction_figures.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace hamilton {

namespace {

// Per-camera values, or zeros when that pass did not run (an empty vector).
template <typename T>
T At(const std::vector<T>& values, size_t c, size_t cameras, const char* what) {
  if (values.empty()) return T{};
  CheckArgument(values.size() == cameras,
                std::string("ToReconstructionFigures: one ") + what + " figure per camera needed");
  return values[c];
}

}  // namespace

ReconstructionFigures ToReconstructionFigures(const ReconstructSummary& s,
                                              const std::vector<std::string>& camera_names,
                                              double rate_hz) {
  ReconstructionFigures f;
  f.frames = s.frames;
  f.rate_hz = rate_hz;
  f.centroids = s.centroids;
  f.points_per_frame = s.points_per_frame;
  f.mean_views_per_point = s.mean_views_per_point;
  f.mean_residual_px = s.mean_residual_px;
  f.reflections = s.reflections.reflections;
  f.still_markers = s.reflections.still_markers;
  f.masked_centroids = s.reflections.masked_centroids;
  f.ghost_points = s.ghost_points;
  f.points_before_start = s.track_rays.points_dropped;
  f.tracks = s.tracks;
  f.labelled = s.labelled;
  f.labelled_tracks = s.labelled_tracks;
  f.labelled_share = s.labelled_share;
  f.labelled_stretches = static_cast<int>(s.labels.size());
  f.swaps_repaired = s.swaps_repaired;
  f.markers = s.markers;
  f.coverage = s.coverage;
  f.gaps_filled = s.gap_fill.gaps_filled;
  f.samples_filled = s.gap_fill.samples_filled;
  f.cameras_moved = static_cast<int>(s.bump_check.changes.size());
  f.seconds = s.seconds;
  const size_t n = camera_names.size();
  for (size_t c = 0; c < n; ++c)
    f.cameras.push_back({camera_names[c], At(s.camera_centroids, c, n, "centroid"),
                         At(s.reflections.camera_reflections, c, n, "reflection"),
                         At(s.reflections.camera_masked_centroids, c, n, "masked-centroid")});
  if (!s.ghosts_per_frame.empty() && rate_hz > 0.0) {
    f.ghosts_per_second.assign(static_cast<size_t>(std::ceil(s.ghosts_per_frame.size() / rate_hz)),
                               0);
    for (size_t frame = 0; frame < s.ghosts_per_frame.size(); ++frame)
      f.ghosts_per_second[std::min(static_cast<size_t>(frame / rate_hz),
                                   f.ghosts_per_second.size() - 1)] += s.ghosts_per_frame[frame];
  }
  return f;
}

}  // namespace hamilton
