#pragma once
// Marker trajectories from a file whose kind comes from its extension: .c3d (core/io/c3d.h
// ReadC3dTrajectories) or .trc (core/io/trc.h ReadTrc), in any letter case.

#include <filesystem>

#include "core/trajectories.h"

namespace hamilton {

// Throws InputError naming the file for another extension, and whatever the reader throws.
MarkerTrajectories ReadMarkerTrajectories(const std::filesystem::path& path);

// The same, without a C3D's model outputs (Plug-in Gait's angles, forces, segment frames, centre of
// mass: core/io/c3d_point_kinds.h): what a lab's labelled trial holds as markers.
MarkerTrajectories ReadMarkersOnly(const std::filesystem::path& path);

}  // namespace hamilton
