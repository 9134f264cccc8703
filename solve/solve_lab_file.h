#pragma once
// `hamilton solve MOTION.c3d|.trc --skeleton skeleton.toml --out DIR`: a lab's labelled trial
// solved with a calibrated subject. Writes DIR/angles.csv (core/io/angles_csv.h) and
// DIR/solved.c3d: the model's markers, the joint centres as virtual points and the angles as
// POINT entries listed in POINT:ANGLES (degrees in the point's numbers), as Vicon writes them.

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
// rigid skeleton), or labels matching none of the model's markers.
LabSolveSummary SolveLabFile(const std::filesystem::path& motion,
                             const std::filesystem::path& skeleton,
                             const std::filesystem::path& out_dir,
                             const LabSolveOptions& options = {});

// The C3D of solved.c3d (markers in metres; points; angles in degrees), exposed for tests.
C3dFile SolvedC3d(const Model& model, const MarkerTrajectories& markers,
                  const Cgm1Kinematics& result);

}  // namespace hamilton
