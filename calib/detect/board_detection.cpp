#include "calib/detect/board_detection.h"

#include <algorithm>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace hamilton {

std::vector<CornerObservation> BoardDetection::ToCornerObservations() const {
  std::vector<CornerObservation> corners;
  corners.reserve(corner_ids.size());
  for (size_t i = 0; i < corner_ids.size(); ++i) corners.push_back({corner_ids[i], pixels[i]});
  return corners;
}

void SortCornersById(BoardDetection* detection) {
  std::vector<size_t> order(detection->corner_ids.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return detection->corner_ids[a] < detection->corner_ids[b];
  });
  std::vector<int> ids;
  std::vector<Eigen::Vector2d> pixels;
  for (const size_t i : order) {
    if (!ids.empty() && ids.back() == detection->corner_ids[i]) continue;  // keep ids unique
    ids.push_back(detection->corner_ids[i]);
    pixels.push_back(detection->pixels[i]);
  }
  detection->corner_ids = std::move(ids);
  detection->pixels = std::move(pixels);
}

}  // namespace hamilton
