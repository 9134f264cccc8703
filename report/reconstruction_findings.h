#pragma once
// What reconstruction found in the capture, for the report's Reconstruction section: the figures
// of results/reconstruction.toml (core/io/reconstruction_toml.h) as a table, reflections masked
// per camera, the ghost points dropped over the take as a bar chart, and the cameras that moved
// (results/rig_changes.toml) against their pose in rig.toml.

#include <string>
#include <vector>

#include "core/io/reconstruction_toml.h"
#include "core/io/rig_changes_toml.h"
#include "core/rig.h"
#include "report/report_data.h"

namespace hamilton::report {

// Rows of (finding, value): reflections, ghosts, points before a track start, tracks, labels,
// swaps, coverage, fills, cameras moved, reprojection error, points and views, time.
Table FindingsTable(const ReconstructionFigures& figures);

// Columns: camera, centroids, reflection spots masked, centroids masked (and their share).
Table CameraFindingsTable(const ReconstructionFigures& figures);

// Ghost points dropped in each second of the take (bars at the seconds' middles).
Chart GhostChart(const ReconstructionFigures& figures);

// Columns: camera, from frame, from time, turn and centre shift against rig.toml's pose. A camera
// missing from the rig shows "-" for the turn and shift.
Table RigChangesTable(const std::vector<RigChange>& changes, const Rig& rig, double rate_hz);

// "Reflections: 24 spots masked ...; ghosts: 3 points dropped ...; 0 cameras moved."
std::string FindingsNote(const ReconstructionFigures& figures);

}  // namespace hamilton::report
