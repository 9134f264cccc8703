#include "synthetic/render/render_util.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/camera.h"
#include "core/parallel.h"

namespace hamilton {

PixelEllipse SphereEllipse(const Camera& camera, const Eigen::Vector3d& in_cam,
                           const Eigen::Vector2d& pixel, double radius_m) {
  const double h = 1e-6 * in_cam.norm();
  Eigen::Matrix<double, 2, 3> jacobian;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d plus = in_cam, minus = in_cam;
    plus[k] += h;
    minus[k] -= h;
    Eigen::Vector2d p, m;
    ProjectPointInCamera(camera.intrinsics.data(), plus.data(), p.data());
    ProjectPointInCamera(camera.intrinsics.data(), minus.data(), m.data());
    jacobian.col(k) = (p - m) / (2.0 * h);
  }
  const Eigen::Vector3d ray = in_cam.normalized();
  Eigen::Vector3d e1 = ray.cross(Eigen::Vector3d::UnitY());
  if (e1.norm() < 1e-6) e1 = ray.cross(Eigen::Vector3d::UnitX());
  e1.normalize();
  const Eigen::Vector3d e2 = ray.cross(e1);
  Eigen::Matrix<double, 3, 2> basis;
  basis << e1, e2;
  PixelEllipse ellipse;
  ellipse.center = pixel;
  ellipse.shape = jacobian * basis * radius_m;
  return ellipse;
}

cv::Mat ComposeFrame(int width, int height, const std::vector<PixelEllipse>& markers,
                     const std::vector<PixelEllipse>& glints, const CaptureRenderOptions& options,
                     uint64_t seed) {
  thread_local cv::Mat signal;
  signal.create(height, width, CV_32F);
  signal.setTo(cv::Scalar(0));
  RenderDiscs(markers, options.marker_level, options.blur_sigma_px, options.supersample, &signal);
  RenderDiscs(glints, options.reflection_level, options.blur_sigma_px, options.supersample,
              &signal);
  return AddNoiseAndQuantize(signal, options.background_level, options.read_noise,
                             options.shot_noise_gain, seed);
}

void RenderDiscs(const std::vector<PixelEllipse>& ellipses, double level, double blur_sigma_px,
                 int supersample, cv::Mat* signal) {
  const cv::Rect image(0, 0, signal->cols, signal->rows);
  const double margin = blur_sigma_px > 0.0 ? std::ceil(4.0 * blur_sigma_px) + 1.0 : 1.0;
  cv::Mat patch;
  for (const PixelEllipse& ellipse : ellipses) {
    const cv::Rect box = EllipseBox(ellipse, margin);
    const cv::Rect inside = box & image;
    if (inside.empty()) continue;
    patch.create(box.height, box.width, CV_32F);
    EllipseCoverage(ellipse, box.tl(), supersample, &patch);
    if (blur_sigma_px > 0.0)
      cv::GaussianBlur(patch, patch, cv::Size(0, 0), blur_sigma_px, blur_sigma_px,
                       cv::BORDER_CONSTANT);
    patch *= level;
    const cv::Mat source = patch(cv::Rect(inside.tl() - box.tl(), inside.size()));
    cv::Mat target = (*signal)(inside);
    cv::max(target, source, target);
  }
}

cv::Mat AddNoiseAndQuantize(const cv::Mat& signal, double background, double read_noise,
                            double shot_gain, uint64_t seed) {
  thread_local cv::Mat noise;  // reused: see RenderCaptureFrame
  noise.create(signal.size(), CV_32F);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat out(signal.size(), CV_8U);
  const float bg = static_cast<float>(background);
  const float read2 = static_cast<float>(read_noise * read_noise);
  const float read = static_cast<float>(read_noise);
  const float gain = static_cast<float>(shot_gain);
  for (int row = 0; row < signal.rows; ++row) {
    const float* s = signal.ptr<float>(row);
    const float* n = noise.ptr<float>(row);
    uint8_t* o = out.ptr<uint8_t>(row);
    for (int col = 0; col < signal.cols; ++col) {
      const float sigma = s[col] > 0.0f ? std::sqrt(read2 + gain * s[col]) : read;
      o[col] = cv::saturate_cast<uint8_t>(bg + s[col] + sigma * n[col]);
    }
  }
  return out;
}

uintmax_t WritePng(const std::filesystem::path& path, const cv::Mat& image, int compression) {
  if (!cv::imwrite(path.string(), image, {cv::IMWRITE_PNG_COMPRESSION, compression}))
    throw std::runtime_error("cannot write " + path.string());
  return std::filesystem::file_size(path);
}

void ParallelWrite(long jobs, int num_threads, const RenderProgress& progress,
                   const std::function<uintmax_t(long)>& job, ImageWriteSummary* summary) {
  std::mutex mutex;
  long done = 0;
  ParallelFor(jobs, num_threads, [&](long i, int) {
    const uintmax_t bytes = job(i);
    std::lock_guard<std::mutex> lock(mutex);
    summary->bytes += bytes;
    ++summary->files;
    ++done;
    if (progress) progress(static_cast<double>(done) / static_cast<double>(jobs));
  });
}

}  // namespace hamilton
