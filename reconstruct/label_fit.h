#pragma once
// How well a 3D point fits a label, measured by the rigidity of the label's segment: the markers of
// one segment keep their distances (the skeleton's rest pose gives them), so a point that carries
// label l must lie at l's rest distance from every other marker of l's segment seen in the same
// frame. The mismatch is the RMS of the differences, metres. It needs no prediction and does not
// degrade with time, so the swap detector (reconstruct/swap_repair.h) and the label confidence
// (reconstruct/label_confidence.h) both use it.

#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/skeleton.h"
#include "core/trajectories.h"

namespace hamilton {

class LabelFit {
 public:
  // Column m of the trajectories that the methods read is skeleton.markers[m].
  explicit LabelFit(const Skeleton& skeleton);

  int num_labels() const { return static_cast<int>(mates_.size()); }
  // The other markers of label's segment with their rest distances (metres).
  const std::vector<std::pair<int, double>>& Mates(int label) const { return mates_[label]; }

  // RMS mismatch (metres) of point `p` as label `label` in frame `frame` of `trajectories`:
  // over the label's segment mates valid in that frame, other than columns skip_a and skip_b
  // (-1: none). nullopt when no mate is valid.
  std::optional<double> Mismatch(const MarkerTrajectories& trajectories, int frame, int label,
                                 const Eigen::Vector3d& p, int skip_a = -1, int skip_b = -1) const;

 private:
  // mates_[label]: the other markers of its segment with their rest distances (metres).
  std::vector<std::vector<std::pair<int, double>>> mates_;
};

}  // namespace hamilton
