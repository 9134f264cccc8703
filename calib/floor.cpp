#include "calib/floor.h"

#include "calib/board_views.h"
#include "core/board.h"

namespace hamilton {

std::optional<Rigid3d> RootFromWorldByFloor(const std::vector<Rigid3d>& cam_from_root,
                                            const std::vector<bool>& placed,
                                            const BoardPosesPerCamera& cam_from_board,
                                            const PoseAveragingOptions& options) {
  std::vector<Rigid3d> root_from_board;
  for (size_t c = 0; c < cam_from_board.size(); ++c) {
    if (!placed[c]) continue;
    const auto floor = cam_from_board[c].find(kFloorFrame);
    if (floor == cam_from_board[c].end()) continue;
    root_from_board.push_back(cam_from_root[c].Inverse() * floor->second);
  }
  if (root_from_board.empty()) return std::nullopt;
  // root_from_world = root_from_board * board_from_world.
  return RobustMeanPose(root_from_board, options) * WorldFromFloorBoard().Inverse();
}

}  // namespace hamilton
