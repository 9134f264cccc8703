#pragma once
// results/rig_changes.toml (DESIGN.md): the cameras found to move during a capture, one
// `[[change]]` table each with `camera`, `from_frame` (the first frame, counted from 0, taken
// with the new pose) and the new `rotation` (Rodrigues vector of cam_from_world, radians) and
// `translation` (cam_from_world, metres), rig.toml's keys and convention; optionally rig.toml's
// `matrix` and `distortions` (core/io/intrinsics_toml.h) when the camera's intrinsics were
// re-solved too (without them the camera keeps rig.toml's intrinsics). No `[[change]]` table:
// nothing moved. A synthetic session's truth/bumps.toml uses the same layout (the true poses
// after each bump). Written atomically; rig.toml itself is never changed.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/io/intrinsics_toml.h"
#include "core/rigid3.h"

namespace hamilton {

struct RigChange {
  std::string camera;      // the camera's name in rig.toml
  int from_frame = 0;      // first frame with the new pose
  Rigid3d cam_from_world;  // the new pose
  // The re-solved intrinsics (`matrix`, `distortions`); nullopt: rig.toml's.
  std::optional<LensParameters> lens;
};

// `header` is written as comment lines at the top (may be empty). Throws std::invalid_argument
// for an empty camera name, a negative frame, non-finite poses or intrinsics (or non-positive
// focal lengths); std::runtime_error on I/O
// failure. Changes are written in the given order.
void WriteRigChangesToml(const std::filesystem::path& path, const std::vector<RigChange>& changes,
                         const std::string& header = "");

// Throws InputError naming the file and the key ("[[change]] 2.from_frame") for a malformed
// file. An empty file reads as no change.
std::vector<RigChange> ReadRigChangesToml(const std::filesystem::path& path);

}  // namespace hamilton
