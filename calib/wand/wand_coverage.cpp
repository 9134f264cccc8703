// WriteWandCoveragePng: where a camera's wand centroids fell.

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "calib/wand/calibrate_wand.h"
#include "core/io/atomic_file.h"

namespace hamilton {

void WriteWandCoveragePng(const std::filesystem::path& path, const Camera& camera,
                          const std::vector<Eigen::Vector2d>& pixels) {
  cv::Mat image(camera.height, camera.width, CV_8UC1, cv::Scalar(0));
  for (const Eigen::Vector2d& p : pixels)
    cv::circle(
        image,
        cv::Point(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))), 2,
        cv::Scalar(255), cv::FILLED);
  cv::rectangle(image, cv::Point(0, 0), cv::Point(camera.width - 1, camera.height - 1),
                cv::Scalar(128));
  std::vector<uchar> png;
  cv::imencode(".png", image, png);
  WriteFileAtomically(
      path,
      [&](std::ostream& out) {
        out.write(reinterpret_cast<const char*>(png.data()),
                  static_cast<std::streamsize>(png.size()));
      },
      true);
}

}  // namespace hamilton
