#include "calib/camera_graph.h"

#include <algorithm>

#include "core/error.h"

namespace hamilton {

CameraGraph BuildCameraGraph(const BoardPosesPerCamera& cam_from_board) {
  const int n = static_cast<int>(cam_from_board.size());
  CameraGraph graph;
  graph.shared_views.assign(n, std::vector<int>(n, 0));
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      int count = 0;
      for (const auto& [frame, pose] : cam_from_board[a]) count += cam_from_board[b].count(frame);
      graph.shared_views[a][b] = graph.shared_views[b][a] = count;
    }
  return graph;
}

int ChooseRootCamera(const CameraGraph& graph) {
  int best = 0;
  long best_total = -1;
  for (int a = 0; a < graph.num_cameras(); ++a) {
    long total = 0;
    for (int count : graph.shared_views[a]) total += count;
    if (total > best_total) {
      best_total = total;
      best = a;
    }
  }
  return best;
}

SpanningTree MaxSpanningTree(const CameraGraph& graph, int root) {
  const int n = graph.num_cameras();
  CheckArgument(root >= 0 && root < n, "MaxSpanningTree: root out of range");
  SpanningTree tree;
  tree.root = root;
  tree.parent.assign(n, -1);
  std::vector<bool> in_tree(n, false);
  in_tree[root] = true;
  tree.order.push_back(root);
  for (;;) {
    int best_from = -1, best_to = -1, best_count = 0;
    for (int from : tree.order)
      for (int to = 0; to < n; ++to)
        if (!in_tree[to] && graph.shared_views[from][to] > best_count) {
          best_count = graph.shared_views[from][to];
          best_from = from;
          best_to = to;
        }
    if (best_to < 0) break;
    tree.parent[best_to] = best_from;
    in_tree[best_to] = true;
    tree.order.push_back(best_to);
  }
  return tree;
}

Rigid3d RelativePose(const std::map<int, Rigid3d>& a_from_board,
                     const std::map<int, Rigid3d>& b_from_board,
                     const PoseAveragingOptions& options) {
  std::vector<Eigen::Quaterniond> rotations;
  std::vector<const Rigid3d*> a_poses, b_poses;
  for (const auto& [frame, a_pose] : a_from_board) {
    const auto b = b_from_board.find(frame);
    if (b == b_from_board.end()) continue;
    rotations.push_back(b->second.rotation * a_pose.rotation.conjugate());
    a_poses.push_back(&a_pose);
    b_poses.push_back(&b->second);
  }
  CheckArgument(!rotations.empty(), "RelativePose: the cameras share no view");
  std::vector<bool> inliers;
  const Eigen::Quaterniond rotation = RobustMeanRotation(rotations, options, &inliers);
  Eigen::Vector3d translation;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> values;
    for (size_t i = 0; i < rotations.size(); ++i) {
      if (!inliers[i]) continue;
      // b_from_a = b_from_board * board_from_a: t = t_b - R * t_a.
      values.push_back((b_poses[i]->translation - rotation * a_poses[i]->translation)[axis]);
    }
    translation[axis] = Median(values);
  }
  return Rigid3d(rotation, translation);
}

std::vector<Rigid3d> ChainTreePoses(const SpanningTree& tree,
                                    const BoardPosesPerCamera& cam_from_board,
                                    const PoseAveragingOptions& options) {
  std::vector<Rigid3d> cam_from_root(cam_from_board.size());
  for (int camera : tree.order) {
    const int parent = tree.parent[camera];
    if (parent < 0) continue;  // the root (order lists only reached cameras)
    const Rigid3d camera_from_parent =
        RelativePose(cam_from_board[parent], cam_from_board[camera], options);
    cam_from_root[camera] = camera_from_parent * cam_from_root[parent];
  }
  return cam_from_root;
}

}  // namespace hamilton
