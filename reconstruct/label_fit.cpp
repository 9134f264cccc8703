#include "reconstruct/label_fit.h"

#include <cmath>

namespace hamilton {

LabelFit::LabelFit(const Skeleton& skeleton) : mates_(skeleton.markers.size()) {
  const std::vector<Eigen::Vector3d> rest = MarkerPositions(skeleton, SkeletonPose::Rest(skeleton));
  for (size_t l = 0; l < skeleton.markers.size(); ++l)
    for (size_t r = 0; r < skeleton.markers.size(); ++r)
      if (r != l && skeleton.markers[r].segment == skeleton.markers[l].segment)
        mates_[l].emplace_back(static_cast<int>(r), (rest[l] - rest[r]).norm());
}

std::optional<double> LabelFit::Mismatch(const MarkerTrajectories& trajectories, int frame,
                                         int label, const Eigen::Vector3d& p, int skip_a,
                                         int skip_b) const {
  double sum = 0.0;
  int count = 0;
  for (const auto& [mate, distance] : mates_[label]) {
    if (mate == skip_a || mate == skip_b || !trajectories.Valid(frame, mate)) continue;
    const double e = (p - trajectories.At(frame, mate)).norm() - distance;
    sum += e * e;
    ++count;
  }
  if (count == 0) return std::nullopt;
  return std::sqrt(sum / count);
}

}  // namespace hamilton
