#pragma once
// The cameras' first extrinsics: a graph whose edges count the board views two cameras share, its
// maximum spanning tree (most shared views first), and relative poses averaged over the shared
// views and chained from a root camera.

#include <map>
#include <vector>

#include "calib/pose_averaging.h"
#include "core/rigid3.h"

namespace hamilton {

// cam_from_board[camera][frame]: board poses from each camera's own views (kFloorFrame included:
// the floor board is a shared view too).
using BoardPosesPerCamera = std::vector<std::map<int, Rigid3d>>;

struct CameraGraph {
  // shared_views[a][b]: frames with a pose in both camera a and camera b (symmetric, 0 on the
  // diagonal).
  std::vector<std::vector<int>> shared_views;

  int num_cameras() const { return static_cast<int>(shared_views.size()); }
};

CameraGraph BuildCameraGraph(const BoardPosesPerCamera& cam_from_board);

// The camera with the most shared views in total (lowest index on ties): the root of the tree.
int ChooseRootCamera(const CameraGraph& graph);

struct SpanningTree {
  int root = 0;
  std::vector<int> parent;  // parent[root] = -1; -1 also for cameras the tree does not reach
  std::vector<int> order;   // cameras in the order they joined the tree, root first
  bool Reaches(int camera) const { return camera == root || parent[camera] >= 0; }
};

// Prim's algorithm on the shared-view counts: each step adds the edge with the most shared views
// that reaches a new camera (lowest indices on ties). Edges with no shared view are never used.
SpanningTree MaxSpanningTree(const CameraGraph& graph, int root);

// b_from_a averaged over the frames both cameras saw: the robust mean rotation of
// b_from_board * (a_from_board)^-1, then the component-wise median of the translations
// t_b - R * t_a under that rotation. Requires at least one shared frame.
Rigid3d RelativePose(const std::map<int, Rigid3d>& a_from_board,
                     const std::map<int, Rigid3d>& b_from_board,
                     const PoseAveragingOptions& options);

// cam_from_root for every camera the tree reaches (the identity for the root and for unreached
// cameras: check tree.Reaches), chaining RelativePose along the tree edges.
std::vector<Rigid3d> ChainTreePoses(const SpanningTree& tree,
                                    const BoardPosesPerCamera& cam_from_board,
                                    const PoseAveragingOptions& options);

}  // namespace hamilton
