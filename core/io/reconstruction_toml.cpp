// results/reconstruction.toml (core/io/reconstruction_toml.h).
#include "core/io/reconstruction_toml.h"

#include <sstream>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/toml_util.h"

namespace hamilton {

using toml_util::Float;
using toml_util::Quote;
using toml_util::Table;

namespace {

void CheckFigures(const ReconstructionFigures& f) {
  const auto check = [](bool ok, const char* what) {
    CheckArgument(ok, std::string("WriteReconstructionToml: ") + what);
  };
  check(f.rate_hz > 0.0, "rate_hz must be positive");
  check(f.frames >= 0 && f.centroids >= 0 && f.reflections >= 0 && f.still_markers >= 0 &&
            f.masked_centroids >= 0 && f.ghost_points >= 0 && f.points_before_start >= 0 &&
            f.tracks >= 0 && f.labelled_tracks >= 0 && f.labelled_stretches >= 0 &&
            f.swaps_repaired >= 0 && f.markers >= 0 && f.gaps_filled >= 0 &&
            f.samples_filled >= 0 && f.cameras_moved >= 0,
        "counts must be >= 0");
  check(
      f.labelled_share >= 0.0 && f.labelled_share <= 1.0 && f.coverage >= 0.0 && f.coverage <= 1.0,
      "labelled_share and coverage must be in [0, 1]");
  for (const CameraReconstructionFigures& c : f.cameras)
    check(!c.name.empty() && c.centroids >= 0 && c.reflections >= 0 && c.masked_centroids >= 0,
          "every camera needs a name and counts >= 0");
  for (long g : f.ghosts_per_second) check(g >= 0, "ghosts_per_second must be >= 0");
}

std::string Longs(const std::vector<long>& values) {
  std::string out = "[";
  for (size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + std::to_string(values[i]);
  return out + "]";
}

void WriteMain(std::ostream& out, const ReconstructionFigures& f) {
  out << "[reconstruction]\nframes = " << f.frames << "\nrate_hz = " << Float(f.rate_hz)
      << "\ncentroids = " << f.centroids << "\npoints_per_frame = " << Float(f.points_per_frame)
      << "\nmean_views_per_point = " << Float(f.mean_views_per_point)
      << "\nmean_residual_px = " << Float(f.mean_residual_px) << "\nreflections = " << f.reflections
      << "\nstill_markers = " << f.still_markers << "\nmasked_centroids = " << f.masked_centroids
      << "\nghost_points = " << f.ghost_points
      << "\npoints_before_start = " << f.points_before_start << "\ntracks = " << f.tracks
      << "\nlabelled = " << (f.labelled ? "true" : "false")
      << "\nlabelled_tracks = " << f.labelled_tracks
      << "\nlabelled_share = " << Float(f.labelled_share)
      << "\nlabelled_stretches = " << f.labelled_stretches
      << "\nswaps_repaired = " << f.swaps_repaired << "\nmarkers = " << f.markers
      << "\ncoverage = " << Float(f.coverage) << "\ngaps_filled = " << f.gaps_filled
      << "\nsamples_filled = " << f.samples_filled << "\ncameras_moved = " << f.cameras_moved
      << "\nseconds = " << Float(f.seconds)
      << "\nghosts_per_second = " << Longs(f.ghosts_per_second) << "\n";
}

void WriteCamera(std::ostream& out, const CameraReconstructionFigures& c) {
  out << "\n[[camera]]\nname = " << Quote(c.name) << "\ncentroids = " << c.centroids
      << "\nreflections = " << c.reflections << "\nmasked_centroids = " << c.masked_centroids
      << "\n";
}

// A count that must not be negative.
long Count(const Table& table, std::string_view key) {
  const int64_t value = table.Int(key);
  if (value < 0) table.Fail(key, "expected a count >= 0");
  return static_cast<long>(value);
}

double Share(const Table& table, std::string_view key) {
  const double value = table.Double(key);
  if (value < 0.0 || value > 1.0) table.Fail(key, "expected a share in [0, 1]");
  return value;
}

void ReadMain(const Table& t, ReconstructionFigures* f) {
  f->frames = static_cast<int>(Count(t, "frames"));
  f->rate_hz = t.Double("rate_hz");
  if (f->rate_hz <= 0.0) t.Fail("rate_hz", "expected a positive rate");
  f->centroids = Count(t, "centroids");
  f->points_per_frame = t.Double("points_per_frame");
  f->mean_views_per_point = t.Double("mean_views_per_point");
  f->mean_residual_px = t.Double("mean_residual_px");
  f->reflections = static_cast<int>(Count(t, "reflections"));
  f->still_markers = static_cast<int>(Count(t, "still_markers"));
  f->masked_centroids = Count(t, "masked_centroids");
  f->ghost_points = Count(t, "ghost_points");
  f->points_before_start = Count(t, "points_before_start");
  f->tracks = static_cast<int>(Count(t, "tracks"));
  f->labelled = t.Bool("labelled");
  f->labelled_tracks = static_cast<int>(Count(t, "labelled_tracks"));
  f->labelled_share = Share(t, "labelled_share");
  f->labelled_stretches = static_cast<int>(Count(t, "labelled_stretches"));
  f->swaps_repaired = static_cast<int>(Count(t, "swaps_repaired"));
  f->markers = static_cast<int>(Count(t, "markers"));
  f->coverage = Share(t, "coverage");
  f->gaps_filled = static_cast<int>(Count(t, "gaps_filled"));
  f->samples_filled = Count(t, "samples_filled");
  f->cameras_moved = static_cast<int>(Count(t, "cameras_moved"));
  f->seconds = t.Double("seconds");
  for (int64_t g : t.Ints("ghosts_per_second")) {
    if (g < 0) t.Fail("ghosts_per_second", "expected counts >= 0");
    f->ghosts_per_second.push_back(static_cast<long>(g));
  }
}

CameraReconstructionFigures ReadCamera(const Table& t) {
  CameraReconstructionFigures c;
  c.name = t.String("name");
  if (c.name.empty()) t.Fail("name", "expected a camera name");
  c.centroids = Count(t, "centroids");
  c.reflections = static_cast<int>(Count(t, "reflections"));
  c.masked_centroids = Count(t, "masked_centroids");
  return c;
}

}  // namespace

void WriteReconstructionToml(const std::filesystem::path& path,
                             const ReconstructionFigures& figures) {
  CheckFigures(figures);
  std::ostringstream out;
  out << "# hamilton reconstruct: what it found in the capture (docs/formats.md)\n";
  WriteMain(out, figures);
  for (const CameraReconstructionFigures& camera : figures.cameras) WriteCamera(out, camera);
  const std::string text = out.str();
  WriteFileAtomically(path, [&](std::ostream& stream) { stream << text; });
}

ReconstructionFigures ReadReconstructionToml(const std::filesystem::path& path) {
  const std::string file = path.string();
  const toml::table document = toml_util::ParseFile(path);
  const Table root(document, file, "");
  ReconstructionFigures figures;
  ReadMain(root.SubTable("reconstruction"), &figures);
  for (const Table& camera : toml_util::TablesOf(root, "camera"))
    figures.cameras.push_back(ReadCamera(camera));
  return figures;
}

}  // namespace hamilton
