#include "reconstruct/session_records.h"

#include <filesystem>

#include "core/io/fills_csv.h"
#include "core/io/labels_csv.h"
#include "core/io/reconstruction_toml.h"
#include "core/io/rig_changes_toml.h"
#include "reconstruct/reconstruction_figures.h"

namespace hamilton {

void WriteReconstructionRecords(const SessionPaths& paths, const SessionConfig& session,
                                const Rig& rig, ReconstructSummary* summary) {
  summary->c3d_path = paths.markers_c3d();
  summary->trc_path = paths.markers_trc();
  summary->fills_path = paths.fills_csv();
  WriteFillsCsv(summary->fills_path, summary->gap_fill.fills);
  summary->labels_path = paths.labels_csv();
  WriteLabelsCsv(summary->labels_path, summary->labels);
  const std::filesystem::path rig_changes = paths.results() / "rig_changes.toml";
  if (summary->bump_check.ran) {
    summary->rig_changes_path = rig_changes;
    WriteRigChangesToml(rig_changes, ToRigChanges(rig, summary->bump_check.changes),
                        "cameras that moved during the capture, found by hamilton reconstruct;\n"
                        "rig.toml is unchanged (docs/bumped_cameras.md)");
  } else {
    std::filesystem::remove(rig_changes);  // a stale result of an earlier run with the check on
  }
  summary->figures_path = paths.results() / "reconstruction.toml";
  WriteReconstructionToml(summary->figures_path,
                          ToReconstructionFigures(*summary, session.cameras, session.rate_hz));
}

}  // namespace hamilton
