#pragma once
// Readers and writers of the small text formats of a session: rig.toml, session.toml,
// skeleton.toml, capture/<camera>.csv, calibration/<camera>.corners.csv and results/joints.csv.
// Formats in ../shared/DESIGN.md and docs/formats.md. Every reader throws InputError naming the
// file and the place (TOML key or CSV line) on bad input; every writer writes atomically
// (core/io/atomic_file.h), printing numbers so that they read back exactly.

#include <filesystem>
#include <string>
#include <vector>

#include "core/centroids.h"
#include "core/rig.h"
#include "core/session.h"
#include "core/skeleton.h"

namespace hamilton {

Rig ReadRigToml(const std::filesystem::path& path);
// The same, with the cameras in the order of `camera_order` (session.toml's list); a listed camera
// missing from the rig is an InputError naming the rig file. Cameras not listed are dropped.
Rig ReadRigToml(const std::filesystem::path& path, const std::vector<std::string>& camera_order);
void WriteRigToml(const std::filesystem::path& path, const Rig& rig);

SessionConfig ReadSessionToml(const std::filesystem::path& path);
void WriteSessionToml(const std::filesystem::path& path, const SessionConfig& session);
// A `[board]` table alone (BOARD.toml of `hamilton calibrate-camera`), or the one of a
// session.toml.
BoardConfig ReadBoardToml(const std::filesystem::path& path);
// Writes a file holding the `[board]` table alone.
void WriteBoardToml(const std::filesystem::path& path, const BoardConfig& board);

Skeleton ReadSkeletonToml(const std::filesystem::path& path);
void WriteSkeletonToml(const std::filesystem::path& path, const Skeleton& skeleton);
// The text WriteSkeletonToml writes ([skeleton], [[segment]], [[marker]]), for files that carry a
// skeleton among other tables (a calibrated subject, docs/models.md). ReadSkeletonToml reads those
// tables and ignores the others.
std::string SkeletonTomlText(const Skeleton& skeleton);

// Header `frame,x,y,radius`; `num_frames` sizes the result (rows past it are an error); 0: one past
// the largest frame in the file.
CameraCentroids ReadCentroidCsv(const std::filesystem::path& path, int num_frames);
void WriteCentroidCsv(const std::filesystem::path& path, const CameraCentroids& centroids);

// Header `frame,corner_id,x,y`. The number of frames is one past the largest frame in the file
// unless `num_frames` > 0.
CameraCorners ReadCornersCsv(const std::filesystem::path& path, int num_frames = 0);
void WriteCornersCsv(const std::filesystem::path& path, const CameraCorners& corners);

// results/joints.csv: header `frame,joint,w,x,y,z`; one row per segment and frame with its rotation
// (relative to the parent, rest = identity), plus one row `frame,root,tx,ty,tz` per frame with the
// root translation in metres (five fields: rows are told apart by their field count).
struct JointsTake {
  std::vector<std::string> segments;  // segment names in skeleton order
  std::vector<SkeletonPose> poses;    // one per frame
};
JointsTake ReadJointsCsv(const std::filesystem::path& path);
void WriteJointsCsv(const std::filesystem::path& path, const JointsTake& take);

}  // namespace hamilton
