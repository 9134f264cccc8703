#pragma once
// `hamilton solve DIR`: reads a session's skeleton and labelled markers, solves the IK of the take
// and writes the results, a chunk of frames at a time (docs/streaming.md: memory does not grow
// with the take; the files are those of a whole-take solve, byte for byte).
//
//   in:  DIR/skeleton.toml; DIR/results/markers.c3d, or DIR/results/markers.trc when there is no
//   C3D
//        (positions in Hamilton's Z-up world, read in metres whatever the file's units)
//   out: DIR/results/joints.csv (core/io/text_io.h WriteJointsCsv), DIR/results/motion.bvh
//        (solve/bvh_export.h: centimetres, Y up)

#include <filesystem>

#include "solve/bvh_export.h"
#include "solve/solve_take.h"

namespace hamilton {

struct SolveSessionOptions {
  SolveOptions solve;
  BvhExportOptions bvh;
  bool write_bvh = true;
  // Frames read, solved and written at a time (docs/streaming.md): memory grows with this, not
  // with the take. The outputs do not depend on it.
  int chunk_frames = 2400;

  std::string Check() const;
};

struct SolveSessionSummary {
  std::filesystem::path markers_path;  // the trajectories read
  std::filesystem::path joints_path;   // written
  std::filesystem::path bvh_path;      // written (empty when write_bvh is false)
  SolveSummary solve;
};

// `progress` gets (frames done, frames in the take), the latter 0 when the file does not say
// before its end (a TRC). Throws InputError naming the file for a missing or bad input,
// std::invalid_argument for invalid options, std::runtime_error when a result cannot be written.
SolveSessionSummary SolveSession(const std::filesystem::path& dir,
                                 const SolveSessionOptions& options = {},
                                 const SolveProgress& progress = {});

// One subject of several in the take (docs/two_subjects.md): the columns of the session's markers
// labelled "PREFIX:..." solved with the skeleton at skeleton_path; joints.csv and motion.bvh
// written into out_dir (results/<name>/). Throws as SolveSession.
SolveSessionSummary SolveSessionSubject(const std::filesystem::path& dir,
                                        const std::filesystem::path& skeleton_path,
                                        const std::string& prefix,
                                        const std::filesystem::path& out_dir,
                                        const SolveSessionOptions& options = {},
                                        const SolveProgress& progress = {});

// The trajectories file SolveSession reads in `dir` (results/markers.c3d, else
// results/markers.trc); throws InputError when neither exists.
std::filesystem::path SessionMarkersPath(const std::filesystem::path& dir);

}  // namespace hamilton
