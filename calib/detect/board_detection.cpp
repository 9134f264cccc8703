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

cv::Mat ToGrey8(const cv::Mat& image) {
  CheckArgument(!image.empty(), "ToGrey8: empty image");
  CheckArgument(image.depth() == CV_8U || image.depth() == CV_16U,
                "ToGrey8: needs an 8- or 16-bit image");
  cv::Mat grey;
  switch (image.channels()) {
    case 1:
      grey = image;
      break;
    case 3:
      cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
      break;
    case 4:
      cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
      break;
    default:
      CheckArgument(false, "ToGrey8: needs 1, 3 or 4 channels");
  }
  if (grey.depth() == CV_16U) {
    cv::Mat scaled;
    grey.convertTo(scaled, CV_8U, 1.0 / 257.0);
    grey = scaled;
  }
  return grey;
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
