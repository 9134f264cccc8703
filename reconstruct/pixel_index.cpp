#include "reconstruct/pixel_index.h"

#include <algorithm>

namespace hamilton {

void PixelIndex::Build(const std::vector<Eigen::Vector2d>& pixels) {
  pixels_ = &pixels;
  order_.clear();
  for (size_t k = 0; k < pixels.size(); ++k)
    if (pixels[k].allFinite()) order_.push_back(static_cast<int>(k));
  std::sort(order_.begin(), order_.end(),
            [&](int i, int j) { return pixels[i].x() < pixels[j].x(); });
  xs_.resize(order_.size());
  for (size_t k = 0; k < order_.size(); ++k) xs_[k] = pixels[order_[k]].x();
}

int PixelIndex::Nearest(const Eigen::Vector2d& query, double radius, int* count) const {
  const double radius2 = radius * radius;
  double best = radius2;
  int best_index = -1, within = 0;
  const auto first = std::lower_bound(xs_.begin(), xs_.end(), query.x() - radius);
  for (auto it = first; it != xs_.end() && *it <= query.x() + radius; ++it) {
    const int k = order_[it - xs_.begin()];
    const double d2 = ((*pixels_)[k] - query).squaredNorm();
    if (d2 <= radius2) ++within;
    if (d2 < best || (d2 == best && k > best_index)) {
      best = d2;
      best_index = k;
    }
  }
  if (count) *count = within;
  return best_index;
}

}  // namespace hamilton
