#include "report/reconstruction_findings.h"

#include <algorithm>
#include <cmath>

#include "core/rotation/conversions.h"
#include "report/format.h"

namespace hamilton::report {

namespace {

std::string Count(long n) { return std::to_string(n); }

std::string Percent(double share) { return Format("%.2f %%", 100.0 * share); }

// n of total as "n (p %)"; "n" alone when total is 0.
std::string CountOf(long n, long total) {
  if (total <= 0) return Count(n);
  return Count(n) + " (" + Format("%.3f %%", 100.0 * n / total) + ")";
}

}  // namespace

Table FindingsTable(const ReconstructionFigures& f) {
  const long points = std::lround(f.points_per_frame * f.frames);
  Table table{"What reconstruction found (results/reconstruction.toml)", {"finding", "value"}, {}};
  auto& rows = table.rows;
  rows.push_back({"centroids read", Count(f.centroids)});
  rows.push_back({"static reflections masked", Count(f.reflections) + " spots, " +
                                                   Count(f.masked_centroids) + " centroids; " +
                                                   Count(f.still_markers) + " still markers kept"});
  rows.push_back({"ghost points dropped", CountOf(f.ghost_points, points + f.ghost_points)});
  rows.push_back({"points dropped before a track start", CountOf(f.points_before_start, points)});
  rows.push_back({"triangulated points per frame", Format("%.2f", f.points_per_frame) + " (" +
                                                       Format("%.2f", f.mean_views_per_point) +
                                                       " views each)"});
  rows.push_back({"mean reprojection error", Format("%.3f px", f.mean_residual_px)});
  rows.push_back({"tracks", Count(f.tracks)});
  if (f.labelled) {
    rows.push_back({"labelled tracks", Count(f.labelled_tracks) + " (" + Percent(f.labelled_share) +
                                           " of the points)"});
    rows.push_back({"labelled stretches", Count(f.labelled_stretches)});
    rows.push_back({"swaps repaired", Count(f.swaps_repaired)});
  } else {
    rows.push_back({"labelled", "no (no skeleton.toml): trajectories linked unlabelled"});
  }
  rows.push_back({"markers written",
                  Count(f.markers) + " (" + Percent(f.coverage) + " of the samples present)"});
  rows.push_back(
      {"gaps filled", Count(f.gaps_filled) + " (" + Count(f.samples_filled) + " samples)"});
  rows.push_back({"cameras that moved", Count(f.cameras_moved)});
  rows.push_back({"time", Format("%.3f s", f.seconds) +
                              (f.seconds > 0.0 ? " (" + Format("%.0f", f.frames / f.seconds) +
                                                     " frames per second)"
                                               : "")});
  return table;
}

Table CameraFindingsTable(const ReconstructionFigures& f) {
  Table table{"Reflections per camera (results/reconstruction.toml)",
              {"camera", "centroids", "reflection spots masked", "centroids masked"},
              {}};
  for (const CameraReconstructionFigures& c : f.cameras)
    table.rows.push_back({c.name, Count(c.centroids), std::to_string(c.reflections),
                          CountOf(c.masked_centroids, c.centroids)});
  return table;
}

Chart GhostChart(const ReconstructionFigures& f) {
  Chart chart;
  chart.title = "Ghost points dropped per second";
  chart.unit = "points";
  chart.bars = true;
  chart.names = {"ghost points"};
  chart.series.resize(1);
  for (size_t s = 0; s < f.ghosts_per_second.size(); ++s) {
    chart.time_s.push_back(static_cast<float>(s) + 0.5f);
    chart.series[0].push_back(static_cast<float>(f.ghosts_per_second[s]));
  }
  return chart;
}

Table RigChangesTable(const std::vector<RigChange>& changes, const Rig& rig, double rate_hz) {
  Table table{"Cameras that moved during the capture (results/rig_changes.toml)",
              {"camera", "from frame", "from time", "turn", "centre moved", "focal length"},
              {}};
  for (const RigChange& change : changes) {
    // "kept": the change carries no intrinsics (rig.toml's stay); else fx's change in percent.
    std::string turn = "-", shift = "-", focal = change.lens ? "-" : "kept";
    if (const std::optional<int> c = rig.Find(change.camera)) {
      const Camera& before = rig.cameras[*c];
      turn = Format("%.4f deg", AngularDistance(before.cam_from_world.rotation,
                                                change.cam_from_world.rotation) *
                                    180.0 / M_PI);
      const Eigen::Vector3d after = change.cam_from_world.InverseTranslation();
      shift = Format("%.2f mm", 1000.0 * (after - before.CenterInWorld()).norm());
      if (change.lens)
        focal = Format("%+.3f %%", 100.0 * (change.lens->intrinsics[kFx] / before.fx() - 1.0));
    }
    table.rows.push_back({change.camera, std::to_string(change.from_frame),
                          rate_hz > 0.0 ? Format("%.3f s", change.from_frame / rate_hz) : "-", turn,
                          shift, focal});
  }
  return table;
}

std::string FindingsNote(const ReconstructionFigures& f) {
  return "Reflections: " + Count(f.reflections) + " static spots masked (" +
         Count(f.masked_centroids) + " centroids); ghosts: " + Count(f.ghost_points) +
         " points dropped; " + Count(f.swaps_repaired) + " swaps repaired; " +
         Count(f.cameras_moved) + " cameras moved.";
}

}  // namespace hamilton::report
