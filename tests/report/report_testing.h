#pragma once
// A small session written by hand for the report's tests: 2 cameras, a 3-segment chain with 4
// markers moved by a known motion, its markers (with a gap and a filled run) and joints.csv.

#include <filesystem>

#include "core/io/text_io.h"
#include "core/rig.h"
#include "core/skeleton.h"
#include "core/trajectories.h"

namespace hamilton::testing {

inline constexpr int kReportFrames = 50;
inline constexpr double kReportRateHz = 100.0;

// pelvis (root at z = 1 m) -> thigh (0.4 m below) -> shank (0.4 m below); markers PEL, THI, SHA,
// TOE on pelvis, thigh, shank, shank.
Skeleton ReportSkeleton();
// The thigh turns about x by 30 deg * f / kReportFrames; the root moves 1 cm a frame along x.
JointsTake ReportMotion(const Skeleton& skeleton);
// Model markers of `motion`, residual 0.5 mm; THI missing at frames 10..19, SHA filled (residual 0)
// at frames 30..34; an extra unlabelled marker U001 always at (2, 2, 0).
MarkerTrajectories ReportMarkers(const Skeleton& skeleton, const JointsTake& motion);
Rig ReportRig();

struct ReportSessionFiles {
  bool rig = true, skeleton = true, markers = true, joints = true;
};
// Writes session.toml and the files asked for into `dir`.
void WriteReportSession(const std::filesystem::path& dir, const ReportSessionFiles& files = {});

}  // namespace hamilton::testing
