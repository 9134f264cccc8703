// Blob detection speed on one rendered 1280 x 1024 frame with 50 markers (radius 1.7-2.9 px,
// default noise, 3 static reflections): our detector against cv::SimpleBlobDetector,
// cv::connectedComponentsWithStats and threshold + findContours + moments, and against the floor
// of reading the frame's bytes once. OpenCV runs on one thread (cv::setNumThreads(1)).
#include <cstdio>

#include <benchmark/benchmark.h>
#include <emmintrin.h>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "reconstruct/blobs/blob_detector.h"
#include "synthetic/render/capture_render.h"

namespace hamilton {
namespace {

constexpr int kThreshold = 40;

// 50 markers on a jittered 10 x 5 grid at 3-5 m from a 1280 x 1024 camera (f = 1200 px).
const cv::Mat& Frame() {
  static const cv::Mat frame = [] {
    SyntheticSession session;
    Eigen::Matrix3d k;
    k << 1200, 0, 639.5, 0, 1200, 511.5, 0, 0, 1;
    session.rig.cameras.push_back(
        MakeCamera("cam_01", 1280, 1024, k, {-0.08, 0.01, 0, 0, 0}, Rigid3d()));
    session.humanoid = MakeHumanoid();
    session.poses.assign(1, SkeletonPose::Rest(session.humanoid.skeleton));
    for (int m = 0; m < 50; ++m)
      session.markers.labels.push_back(std::to_string(m));  // (not "M" + ...: GCC 12 -Wrestrict)
    session.markers.Resize(1);
    for (int m = 0; m < 50; ++m) {
      const double j = std::fmod(std::sin(12.9898 * (m + 1)) * 43758.5453, 1.0);
      const Eigen::Vector2d pixel(90 + 120 * (m % 10) + 30 * j, 100 + 200 * (m / 10) - 40 * j);
      const Eigen::Vector2d n = session.rig.cameras[0].UndistortToNormalized(pixel);
      session.markers.Set(0, m, Eigen::Vector3d(n.x(), n.y(), 1.0) * (4.0 + 1.0 * j), 0.001f);
    }
    CaptureRenderOptions options;
    options.self_occlusion = false;
    options.capture_dropout = false;
    return RenderCaptureFrame(session, 0, 0, options);
  }();
  return frame;
}

void BM_ByteSum(benchmark::State& state) {
  const cv::Mat& frame = Frame();
  const size_t n = frame.total();
  for (auto _ : state) {
    __m128i sum = _mm_setzero_si128();
    const uint8_t* p = frame.data;
    for (size_t i = 0; i + 64 <= n; i += 64) {
      const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i));
      const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i + 16));
      const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i + 32));
      const __m128i d = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i + 48));
      sum = _mm_add_epi64(sum, _mm_add_epi64(_mm_add_epi64(_mm_sad_epu8(a, _mm_setzero_si128()),
                                                           _mm_sad_epu8(b, _mm_setzero_si128())),
                                             _mm_add_epi64(_mm_sad_epu8(c, _mm_setzero_si128()),
                                                           _mm_sad_epu8(d, _mm_setzero_si128()))));
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(n));
}
BENCHMARK(BM_ByteSum)->Unit(benchmark::kMicrosecond);

void BM_HamiltonLabelRuns(benchmark::State& state) {
  const cv::Mat& frame = Frame();
  std::vector<BlobRun> runs;
  std::vector<int> labels;
  int count = 0;
  for (auto _ : state) count = LabelRuns(frame, kThreshold, &runs, &labels);
  state.counters["components"] = count;
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(frame.total()));
}
BENCHMARK(BM_HamiltonLabelRuns)->Unit(benchmark::kMicrosecond);

void BM_HamiltonDetectBlobs(benchmark::State& state) {
  const cv::Mat& frame = Frame();
  size_t found = 0;
  for (auto _ : state) {
    const std::vector<Centroid> centroids = DetectBlobs(frame);
    found = centroids.size();
    benchmark::DoNotOptimize(centroids.data());
  }
  state.counters["blobs"] = static_cast<double>(found);
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(frame.total()));
}
BENCHMARK(BM_HamiltonDetectBlobs)->Unit(benchmark::kMicrosecond);

void BM_OpenCvConnectedComponentsWithStats(benchmark::State& state) {
  const cv::Mat& frame = Frame();
  cv::Mat binary, labels, stats, centroids;
  int count = 0;
  for (auto _ : state) {
    cv::threshold(frame, binary, kThreshold - 1, 255, cv::THRESH_BINARY);
    count = cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S) - 1;
  }
  state.counters["blobs"] = count;
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(frame.total()));
}
BENCHMARK(BM_OpenCvConnectedComponentsWithStats)->Unit(benchmark::kMicrosecond);

void BM_OpenCvFindContoursMoments(benchmark::State& state) {
  const cv::Mat& frame = Frame();
  cv::Mat binary;
  size_t found = 0;
  for (auto _ : state) {
    cv::threshold(frame, binary, kThreshold - 1, 255, cv::THRESH_BINARY);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(binary, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    std::vector<cv::Point2d> centres;
    for (const auto& contour : contours) {
      // Intensity-weighted moments over the contour's box, as a fair sub-pixel centroid.
      const cv::Rect box = cv::boundingRect(contour);
      const cv::Moments m = cv::moments(frame(box), false);
      if (m.m00 > 0) centres.emplace_back(box.x + m.m10 / m.m00, box.y + m.m01 / m.m00);
    }
    found = centres.size();
    benchmark::DoNotOptimize(centres.data());
  }
  state.counters["blobs"] = static_cast<double>(found);
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(frame.total()));
}
BENCHMARK(BM_OpenCvFindContoursMoments)->Unit(benchmark::kMicrosecond);

void BM_OpenCvSimpleBlobDetector(benchmark::State& state) {
  const cv::Mat& frame = Frame();
  cv::SimpleBlobDetector::Params params;
  params.filterByColor = true;
  params.blobColor = 255;
  params.minThreshold = kThreshold;
  params.maxThreshold = 200;
  params.thresholdStep = 40;
  params.minArea = 3;
  params.filterByInertia = false;
  params.filterByConvexity = false;
  params.minCircularity = 0.6f;
  const auto detector = cv::SimpleBlobDetector::create(params);
  size_t found = 0;
  for (auto _ : state) {
    std::vector<cv::KeyPoint> keypoints;
    detector->detect(frame, keypoints);
    found = keypoints.size();
  }
  state.counters["blobs"] = static_cast<double>(found);
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(frame.total()));
}
BENCHMARK(BM_OpenCvSimpleBlobDetector)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hamilton

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
