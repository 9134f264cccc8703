#pragma once
// The world frame from the board lying on the floor (core/board.h's floor convention:
// world_from_board = WorldFromFloorBoard()).

#include <optional>
#include <vector>

#include "calib/camera_graph.h"
#include "calib/pose_averaging.h"
#include "core/rigid3.h"

namespace hamilton {

// root_from_world from the cameras that saw the floor board (their kFloorFrame entry of
// cam_from_board) and their first extrinsics cam_from_root: the robust mean of
// cam_from_root^-1 * cam_from_board over those cameras, composed with the floor convention.
// `placed[c]` says whether camera c has a cam_from_root. nullopt when no placed camera saw the
// floor.
std::optional<Rigid3d> RootFromWorldByFloor(const std::vector<Rigid3d>& cam_from_root,
                                            const std::vector<bool>& placed,
                                            const BoardPosesPerCamera& cam_from_board,
                                            const PoseAveragingOptions& options);

}  // namespace hamilton
