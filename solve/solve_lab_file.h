#pragma once
// `hamilton solve MOTION.c3d|.trc --skeleton skeleton.toml --out DIR`: a lab's labelled trial
// solved with a calibrated subject. Writes DIR/angles.csv (core/io/angles_csv.h) and
// DIR/solved.c3d: the model's markers, the joint centres as virtual points and the angles as
// POINT entries listed in POINT:ANGLES (degrees in the point's numbers), as Vicon writes them.
//
// The trial streams (docs/streaming.md): a first pass reads it a chunk of frames at a time for
// what needs the whole trial (its frame count, the progression frame, the mislabel check, the
// largest residual that sets solved.c3d's POINT:SCALE); a second pass reads it again, solves each
// chunk and appends its rows and frames to the two files. Memory depends on the chunk, not on the
// trial; the files are byte for byte those of the trial solved whole (SolveCgm1Direct or
// SolveCgm1Ik, SolvedC3d, WriteAnglesCsv, WriteC3d), whatever the chunk.

#include <filesystem>
#include <string>
#include <vector>

#include "core/io/c3d.h"
#include "solve/cgm1_direct.h"
#include "solve/mislabel_check.h"
#include "solve/solve_take.h"

namespace hamilton {

struct LabSolveOptions {
  std::string method = "direct";  // "direct" (Plug-in Gait's per-frame frames) or "ik"
  SolveOptions ik;                // IK mode: the quaternion IK's options (solve/solve_take.h)
  MislabelCheckOptions mislabel;  // markers whose label jumps to another segment: warnings
  int chunk_frames = 2400;        // frames read, solved and written at a time (>= 1)

  std::string Check() const;
};

struct LabSolveSummary {
  std::string model;
  std::string method;
  SolveSummary ik;  // IK mode only
  Cgm1DirectSummary direct;
  std::filesystem::path angles_path;
  std::filesystem::path solved_path;
  // Markers that look mislabelled for a stretch (checked against the calibrated rigid skeleton;
  // none when the skeleton.toml has no rigid skeleton), and their warning lines.
  std::vector<SuspectLabel> suspect_labels;
  std::string warnings;
  std::string Format() const;
};

// InputError (exit 2) for a skeleton.toml without a calibrated model (or, for "ik", without its
// rigid skeleton), or labels matching none of the model's markers. Nothing is renamed over the
// outputs before the whole trial is solved.
LabSolveSummary SolveLabFile(const std::filesystem::path& motion,
                             const std::filesystem::path& skeleton,
                             const std::filesystem::path& out_dir,
                             const LabSolveOptions& options = {});

// The C3D of solved.c3d (markers in metres; points; angles in degrees) of a trial solved whole,
// exposed for tests.
C3dFile SolvedC3d(const Model& model, const MarkerTrajectories& markers,
                  const Cgm1Kinematics& result);

// The trial's model markers (the others dropped), then the joint centres, then the angles (as
// metres that C3dFromTrajectories writes as the degrees' numbers): solved.c3d's points of the
// frames of `markers` (a chunk of the trial) and `result` (their kinematics, frames numbered from
// 0).
MarkerTrajectories SolvedPoints(const Model& model, const MarkerTrajectories& markers,
                                const Cgm1Kinematics& result);

}  // namespace hamilton
