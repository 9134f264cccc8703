#pragma once
// The records a session's reconstruction leaves beside markers.c3d and markers.trc, written the
// same way whether the take went through whole (ReconstructSession) or window by window
// (ReconstructSessionWindowed): results/fills.csv, results/labels.csv, results/rig_changes.toml
// (removed when the bumped-camera check was off, so no stale one stays) and
// results/reconstruction.toml (core/io/reconstruction_toml.h). Sets the summary's paths.

#include "core/rig.h"
#include "core/session.h"
#include "reconstruct/reconstruct_session.h"

namespace hamilton {

// `rig` in session.toml's camera order (the poses the take started with).
void WriteReconstructionRecords(const SessionPaths& paths, const SessionConfig& session,
                                const Rig& rig, ReconstructSummary* summary);

}  // namespace hamilton
