#pragma once
// The figures of a reconstruction as results/reconstruction.toml keeps them
// (core/io/reconstruction_toml.h), from the stage's summary.

#include <string>
#include <vector>

#include "core/io/reconstruction_toml.h"
#include "reconstruct/reconstruct_session.h"

namespace hamilton {

// camera_names[c] names rig camera c of the summary. Throws std::invalid_argument when the
// summary's per-camera figures do not have one entry per name.
ReconstructionFigures ToReconstructionFigures(const ReconstructSummary& summary,
                                              const std::vector<std::string>& camera_names,
                                              double rate_hz);

}  // namespace hamilton
