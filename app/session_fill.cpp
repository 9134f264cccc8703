#include "app/session_fill.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/io/c3d.h"
#include "core/io/fills_csv.h"
#include "core/io/markers_io.h"
#include "core/io/reconstruction_toml.h"
#include "core/io/trc.h"

namespace hamilton {

namespace fs = std::filesystem;

GapFillOptions SessionGapFillOptions(const SessionConfig& session, const fs::path& session_toml) {
  GapFillOptions options;
  if (!session.fill) return options;
  const SessionFill& fill = *session.fill;
  const std::string file = session_toml.string();
  for (size_t i = 0; i < fill.methods.size(); ++i) {
    FillStep step;
    CheckInput(
        ParseFillMethod(fill.methods[i], &step.method), file, "[fill].method",
        "unknown method '" + fill.methods[i] + "' (spline, quintic, pattern, rigid or model)");
    const double seconds = fill.max_gap_s.size() == 1 ? fill.max_gap_s[0] : fill.max_gap_s[i];
    step.max_gap_frames = static_cast<int>(std::lround(seconds * session.rate_hz));
    CheckInput(step.max_gap_frames >= 1, file, "[fill].max_gap_s",
               std::to_string(seconds) + " s is shorter than one frame at " +
                   std::to_string(session.rate_hz) + " Hz");
    options.steps.push_back(step);
  }
  return options;
}

bool HasModelStep(const GapFillOptions& options) {
  return std::any_of(options.steps.begin(), options.steps.end(),
                     [](const FillStep& s) { return s.method == FillMethod::kModel; });
}

namespace {

// The first pass's fills (fills.csv rows) taken out of `t`: its measured samples alone.
void RemoveFills(const std::vector<FillRecord>& fills, const fs::path& fills_path,
                 MarkerTrajectories* t) {
  for (const FillRecord& record : fills) {
    const auto it = std::find(t->labels.begin(), t->labels.end(), record.marker);
    const int first = record.first_frame - t->first_frame;
    const int last = record.last_frame - t->first_frame;
    CheckInput(it != t->labels.end() && first >= 0 && last < t->num_frames, fills_path.string(),
               record.marker,
               "the fill of frames " + std::to_string(record.first_frame) + ".." +
                   std::to_string(record.last_frame) + " is not in the session's markers");
    const int m = static_cast<int>(it - t->labels.begin());
    for (int f = first; f <= last; ++f)
      t->Set(f, m, Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()), -1.0f);
  }
}

// reconstruction.toml's fill counts and coverage after `t` was filled again (`s`), when the file
// exists.
void UpdateReconstructionFillFigures(const fs::path& path, const MarkerTrajectories& t,
                                     const GapFillSummary& s) {
  if (!fs::exists(path)) return;
  ReconstructionFigures figures = ReadReconstructionToml(path);
  figures.gaps_filled = s.gaps_filled;
  figures.samples_filled = s.samples_filled;
  const long valid =
      std::count_if(t.residuals.begin(), t.residuals.end(), [](float r) { return r >= 0.0f; });
  figures.coverage = t.residuals.empty() ? 0.0 : static_cast<double>(valid) / t.residuals.size();
  WriteReconstructionToml(path, figures);
}

}  // namespace

void WriteRefilledMarkers(const SessionPaths& paths, const MarkerTrajectories& t,
                          const GapFillSummary& s) {
  WriteC3dTrajectories(paths.markers_c3d(), t);
  WriteTrc(paths.markers_trc(), t);
  WriteFillsCsv(paths.fills_csv(), s.fills);
  UpdateReconstructionFillFigures(paths.results() / "reconstruction.toml", t, s);
}

SessionModelFillSummary FillSessionGapsWithModel(const fs::path& dir, const GapFillOptions& options,
                                                 const SolveProgress& progress) {
  const SessionPaths paths(dir);
  CheckInput(fs::exists(paths.skeleton_toml()), paths.skeleton_toml().string(), "",
             "the model gap fill needs the subject's skeleton.toml");
  SessionModelFillSummary summary;
  summary.markers_path = paths.markers();
  CheckInput(fs::exists(summary.markers_path), summary.markers_path.string(), "",
             "no markers to fill (run hamilton reconstruct first)");
  MarkerTrajectories t = ReadMarkerTrajectories(summary.markers_path);
  const std::vector<FillRecord> first_pass =
      fs::exists(paths.fills_csv()) ? ReadFillsCsv(paths.fills_csv()) : std::vector<FillRecord>{};
  RemoveFills(first_pass, paths.fills_csv(), &t);
  summary.first_pass_runs = static_cast<int>(first_pass.size());
  summary.model = SolveModelPositions(paths.skeleton_toml(), t, progress);
  summary.gap_fill = FillGaps(&t, options, &summary.model.positions);
  WriteRefilledMarkers(paths, t, summary.gap_fill);
  return summary;
}

}  // namespace hamilton
