#pragma once
// Gap filling in a session (`hamilton reconstruct` and `hamilton run`), from session.toml's [fill]
// table (docs/gap_filling.md, docs/formats.md): its methods tried in their order for every gap,
// each up to its longest gap. Two passes, because the model method needs the solver and
// reconstruct must not include solve:
//   1. reconstruct fills with every step but `model`, which it cannot run (a model step there
//      fills nothing and the gap goes on to the next step);
//   2. `hamilton run`, after solve, when [fill] lists `model` and the session has a skeleton.toml:
//      results/markers.c3d (else .trc) with the first pass's fills (results/fills.csv) taken out,
//      i.e. the measured samples alone, the take solved from them (solve/model_fill.h), and every
//      gap filled again with all the steps in their order, the model's among them; then
//      results/markers.c3d, markers.trc and fills.csv rewritten (each atomically) and the fill
//      counts of results/reconstruction.toml updated.
// The result is what one pass with the model at hand gives: no filled sample feeds another fill
// or the model's IK. It spans two stages, so it lives with the program, as a library tests call.

#include <filesystem>

#include "core/session.h"
#include "reconstruct/gap_fill.h"
#include "solve/model_fill.h"

namespace hamilton {

// The [fill] steps at the session's frame rate (none when the table is absent). InputError
// naming session.toml and [fill].method for an unknown method or [fill].max_gap_s for a gap
// shorter than one frame.
GapFillOptions SessionGapFillOptions(const SessionConfig& session,
                                     const std::filesystem::path& session_toml);

// True when a step of `options` is the model's.
bool HasModelStep(const GapFillOptions& options);

// The session's markers `t` after their gaps were filled again (`s`): results/markers.c3d,
// markers.trc and fills.csv rewritten (atomically), and reconstruction.toml's fill counts and
// coverage updated when the file exists.
void WriteRefilledMarkers(const SessionPaths& paths, const MarkerTrajectories& t,
                          const GapFillSummary& s);

struct SessionModelFillSummary {
  GapFillSummary gap_fill;  // every fill of the take (the first pass's recomputed)
  int first_pass_runs = 0;  // rows of fills.csv taken out before filling again
  ModelPositions model;     // the IK of the measured samples
  std::filesystem::path markers_path;
};

// Pass 2 above on the session `dir` with `options` (SessionGapFillOptions). InputError naming
// the file for a session without skeleton.toml or markers, or a fills.csv row naming a marker or
// frames the markers do not have.
SessionModelFillSummary FillSessionGapsWithModel(const std::filesystem::path& dir,
                                                 const GapFillOptions& options,
                                                 const SolveProgress& progress = {});

}  // namespace hamilton
