#pragma once
// Pieces shared by the capture and calibration renderers: disc compositing, sensor noise, PNG
// writing and a small parallel loop over the frames to write.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/camera.h"
#include "synthetic/render/capture_render.h"
#include "synthetic/render/raster.h"

namespace hamilton {

// SplitMix64's finaliser: mixes seeds and indices into a new seed.
inline uint64_t Mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Draws each ellipse's area coverage times `level`, blurred by a Gaussian of `blur_sigma_px`,
// into `signal` (CV_32F), keeping the brighter value where discs overlap (a nearer marker hides
// the one behind it). Ellipses partly outside the image are clipped after the blur.
void RenderDiscs(const std::vector<PixelEllipse>& ellipses, double level, double blur_sigma_px,
                 int supersample, cv::Mat* signal);

// background + signal + Gaussian noise of variance read_noise^2 + shot_gain * signal, rounded and
// saturated to CV_8U. Deterministic in `seed`.
cv::Mat AddNoiseAndQuantize(const cv::Mat& signal, double background, double read_noise,
                            double shot_gain, uint64_t seed);

// The image ellipse of a sphere of `radius_m` centred at `in_cam` (camera frame, metres) whose
// centre projects to `pixel`: the disc through its centre perpendicular to the view ray, mapped by
// the Jacobian of the full projection (central differences), centred on the projection.
PixelEllipse SphereEllipse(const Camera& camera, const Eigen::Vector3d& in_cam,
                           const Eigen::Vector2d& pixel, double radius_m);

// One rendered frame of a width x height camera: `markers` drawn at marker_level and `glints` at
// reflection_level (RenderDiscs, options' blur and supersampling), then the sensor's noise
// (AddNoiseAndQuantize, deterministic in `seed`). CV_8UC1. The float buffer is reused per thread:
// fresh 5 MB buffers per frame cost more in page faults than the drawing.
cv::Mat ComposeFrame(int width, int height, const std::vector<PixelEllipse>& markers,
                     const std::vector<PixelEllipse>& glints, const CaptureRenderOptions& options,
                     uint64_t seed);

// Writes `image` as PNG; returns its size in bytes. Throws std::runtime_error on failure.
uintmax_t WritePng(const std::filesystem::path& path, const cv::Mat& image, int compression);

// ParallelFor (core/parallel.h) over file-writing jobs: each returns the bytes it wrote, summed
// into summary->bytes (summary->files counts the jobs); progress from one thread at a time.
void ParallelWrite(long jobs, int num_threads, const RenderProgress& progress,
                   const std::function<uintmax_t(long)>& job, ImageWriteSummary* summary);

}  // namespace hamilton
