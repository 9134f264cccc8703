// The blob detector against rendered frames with exact truth (synthetic/render): centroid accuracy
// noise-free and at the default noise, reflections rejected, touching markers split, border blobs
// rejected or kept, the run-length labelling against OpenCV's, and the session front-end.
#include <cmath>
#include <filesystem>
#include <map>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/io/text_io.h"
#include "reconstruct/blobs/blob_detector.h"
#include "reconstruct/blobs/image_centroids.h"
#include "synthetic/render/capture_render.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

// One small camera at the world origin looking along +z, with distortion.
SyntheticSession OneCamera(int frames, const std::vector<std::vector<Eigen::Vector2d>>& pixels,
                           const std::vector<std::vector<double>>& depths) {
  SyntheticSession session;
  Eigen::Matrix3d k;
  k << 600, 0, 159.3, 0, 600, 127.8, 0, 0, 1;
  session.rig.cameras.push_back(
      MakeCamera("cam_01", 320, 256, k, {-0.12, 0.03, 4e-4, -3e-4, 0.0}, Rigid3d()));
  session.humanoid = MakeHumanoid();
  session.poses.assign(frames, SkeletonPose::Rest(session.humanoid.skeleton));
  const size_t num_markers = pixels[0].size();
  for (size_t m = 0; m < num_markers; ++m)
    session.markers.labels.push_back(std::to_string(m));  // not "M" + ...: GCC 12 -Wrestrict
  session.markers.Resize(frames);
  for (int f = 0; f < frames; ++f)
    for (size_t m = 0; m < num_markers; ++m) {
      const Eigen::Vector2d n = session.rig.cameras[0].UndistortToNormalized(pixels[f][m]);
      session.markers.Set(f, static_cast<int>(m), Eigen::Vector3d(n.x(), n.y(), 1.0) * depths[f][m],
                          0.001f);
    }
  return session;
}

// Markers on a jittered grid at depths uniform in [depth_min, depth_max] (fixed seed).
SyntheticSession GridSession(int frames, double depth_min, double depth_max) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> jitter(-6.0, 6.0), unit(0.0, 1.0);
  std::vector<std::vector<Eigen::Vector2d>> pixels(frames);
  std::vector<std::vector<double>> depths(frames);
  for (int f = 0; f < frames; ++f)
    for (int v = 30; v < 256 - 20; v += 40)
      for (int u = 30; u < 320 - 20; u += 40) {
        pixels[f].emplace_back(u + jitter(rng), v + jitter(rng));
        depths[f].push_back(depth_min + (depth_max - depth_min) * unit(rng));
      }
  return OneCamera(frames, pixels, depths);
}

CaptureRenderOptions RenderOptions(bool noise) {
  CaptureRenderOptions options;
  options.self_occlusion = false;
  options.capture_dropout = false;
  if (!noise) {
    options.read_noise = 0.0;
    options.shot_noise_gain = 0.0;
    options.reflections_per_camera = 0;
  }
  return options;
}

struct Accuracy {
  double rms = 0.0, max = 0.0, radius_rms_rel = 0.0;
  int matched = 0, missed = 0, extra = 0;
};

bool NearReflection(const RenderTruth& truth, const Eigen::Vector2d& p) {
  for (const Eigen::Vector2d& r : truth.reflections)
    if ((r - p).norm() < 16.0) return true;
  return false;
}

// Matches every drawn marker to the nearest centroid within 1.5 px. Markers that a reflection
// touches, and centroids near reflections, are left out of the count.
Accuracy Measure(const SyntheticSession& session, const CaptureRenderOptions& render,
                 const BlobOptions& blobs) {
  Accuracy a;
  double sum_sq = 0.0, radius_sq = 0.0;
  for (int f = 0; f < session.markers.num_frames; ++f) {
    RenderTruth truth;
    const cv::Mat image = RenderCaptureFrame(session, 0, f, render, &truth);
    const std::vector<Centroid> found = DetectBlobs(image, blobs);
    std::vector<char> used(found.size(), 0);
    for (const RenderedMarker& m : truth.markers) {
      if (NearReflection(truth, m.pixel)) continue;
      int best = -1;
      double best_d = 1.5;
      for (size_t i = 0; i < found.size(); ++i) {
        const double d = (found[i].pixel - m.pixel).norm();
        if (d < best_d) best_d = d, best = static_cast<int>(i);
      }
      if (best < 0) {
        ++a.missed;
        continue;
      }
      used[best] = 1;
      ++a.matched;
      sum_sq += best_d * best_d;
      a.max = std::max(a.max, best_d);
      radius_sq += std::pow(found[best].radius / m.radius_px - 1.0, 2);
    }
    for (size_t i = 0; i < found.size(); ++i)
      a.extra += used[i] || NearReflection(truth, found[i].pixel) ? 0 : 1;
  }
  a.rms = std::sqrt(sum_sq / std::max(1, a.matched));
  a.radius_rms_rel = std::sqrt(radius_sq / std::max(1, a.matched));
  return a;
}

TEST(BlobDetector, NoiseFreeCentroidsAreTheProjections) {
  // Radii 3-8.4 px (depth 0.5-1.4 m at f = 600 px, 14 mm markers).
  const SyntheticSession session = GridSession(8, 0.5, 1.4);
  const Accuracy a = Measure(session, RenderOptions(false), BlobOptions());
  std::printf("noise-free, radius 3-8.4 px: %d markers, RMS %.4f px, max %.4f px, radius %.1f %%\n",
              a.matched, a.rms, a.max, 100 * a.radius_rms_rel);
  EXPECT_EQ(a.missed, 0);
  EXPECT_EQ(a.extra, 0);
  EXPECT_LE(a.rms, 0.05);
  EXPECT_LT(a.radius_rms_rel, 0.1);
}

TEST(BlobDetector, DefaultNoiseAndReflections) {
  const SyntheticSession session = GridSession(8, 0.5, 1.4);
  const Accuracy a = Measure(session, RenderOptions(true), BlobOptions());
  std::printf("default noise, radius 3-8.4 px: %d markers, RMS %.4f px, max %.4f px, extra %d\n",
              a.matched, a.rms, a.max, a.extra);
  EXPECT_EQ(a.missed, 0);
  EXPECT_EQ(a.extra, 0);  // the elongated reflections are rejected
  EXPECT_LE(a.rms, 0.08);
}

TEST(BlobDetector, SmallMarkers) {
  // Radii 1.5-2.6 px: the mocap regime of a marker 3-5 m away.
  const SyntheticSession session = GridSession(8, 1.6, 2.8);
  const Accuracy quiet = Measure(session, RenderOptions(false), BlobOptions());
  const Accuracy noisy = Measure(session, RenderOptions(true), BlobOptions());
  std::printf("radius 1.5-2.6 px: noise-free RMS %.4f px, default noise RMS %.4f px (%d, %d)\n",
              quiet.rms, noisy.rms, quiet.matched, noisy.matched);
  EXPECT_EQ(quiet.missed + noisy.missed, 0);
  EXPECT_LE(quiet.rms, 0.05);
  EXPECT_LE(noisy.rms, 0.15);
}

// The small preset's rendered frames (8 cameras, every 40th frame): isolated markers (no other
// marker or reflection near, not clipped) are all found, to a few hundredths of a pixel.
TEST(BlobDetector, SmallPresetIsolatedMarkers) {
  const SyntheticSession session = GenerateSyntheticSession(SyntheticPreset("small"));
  const CaptureRenderOptions render;  // default noise, occlusion, reflections
  double sum_sq = 0.0;
  int matched = 0, missed = 0;
  for (int c = 0; c < static_cast<int>(session.rig.cameras.size()); ++c)
    for (int f = 0; f < session.config.frames; f += 40) {
      RenderTruth truth;
      const cv::Mat image = RenderCaptureFrame(session, c, f, render, &truth);
      const std::vector<Centroid> found = DetectBlobs(image);
      for (const RenderedMarker& m : truth.markers) {
        bool isolated = !m.clipped && !NearReflection(truth, m.pixel);
        for (const RenderedMarker& o : truth.markers)
          if (o.marker != m.marker &&
              (o.pixel - m.pixel).norm() < 2 * (m.radius_px + o.radius_px) + 4)
            isolated = false;
        if (!isolated) continue;
        double best = 1.5;
        for (const Centroid& x : found) best = std::min(best, (x.pixel - m.pixel).norm());
        if (best >= 1.5) {
          ++missed;
          continue;
        }
        sum_sq += best * best;
        ++matched;
      }
    }
  const double rms = std::sqrt(sum_sq / matched);
  std::printf("small preset, default noise: %d isolated markers, %d missed, RMS %.4f px\n", matched,
              missed, rms);
  EXPECT_EQ(missed, 0);
  EXPECT_GT(matched, 2000);
  EXPECT_LT(rms, 0.05);
}

TEST(BlobDetector, TouchingMarkersAreSplit) {
  // Two 5 px markers 10.6 px apart (their blurred discs touch), and a lone one.
  const SyntheticSession session =
      OneCamera(1, {{{140.0, 120.0}, {150.4, 122.2}, {250.0, 60.0}}}, {{0.84, 0.84, 0.84}});
  RenderTruth truth;
  const cv::Mat image = RenderCaptureFrame(session, 0, 0, RenderOptions(false), &truth);
  BlobSummary summary;
  const std::vector<Centroid> found = DetectBlobs(image, BlobOptions(), &summary);
  EXPECT_EQ(summary.components, 2);
  EXPECT_EQ(summary.split, 1);
  ASSERT_EQ(found.size(), 3u);
  for (const RenderedMarker& m : truth.markers) {
    double best = 1e9;
    for (const Centroid& c : found) best = std::min(best, (c.pixel - m.pixel).norm());
    EXPECT_LT(best, 0.3) << "marker " << m.marker;
  }
  BlobOptions no_split;
  no_split.split_merged = false;
  EXPECT_EQ(DetectBlobs(image, no_split, &summary).size(), 1u);
  EXPECT_EQ(summary.rejected_shape, 1);
}

TEST(BlobDetector, BorderBlobsAreRejectedOrKept) {
  const SyntheticSession session =
      OneCamera(1, {{{1.2, 100.0}, {160.0, 254.0}, {160.0, 128.0}}}, {{1.0, 1.0, 1.0}});
  const cv::Mat image = RenderCaptureFrame(session, 0, 0, RenderOptions(false));
  BlobSummary summary;
  EXPECT_EQ(DetectBlobs(image, BlobOptions(), &summary).size(), 1u);
  EXPECT_EQ(summary.rejected_border, 2);
  BlobOptions keep;
  keep.keep_border_blobs = true;
  EXPECT_EQ(DetectBlobs(image, keep, &summary).size(), 3u);
}

// The single-pass run labelling partitions the pixels as cv::connectedComponents (8-connected).
TEST(BlobDetector, LabellingAgreesWithOpenCv) {
  cv::Mat image(203, 517, CV_8U);
  cv::RNG rng(5);
  rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(image, image, cv::Size(0, 0), 1.2);
  for (int threshold : {100, 128, 140, 200}) {
    std::vector<BlobRun> runs;
    std::vector<int> labels;
    const int count = LabelRuns(image, threshold, &runs, &labels);
    cv::Mat binary = image >= threshold, cc;
    const int cv_count = cv::connectedComponents(binary, cc, 8, CV_32S) - 1;
    ASSERT_EQ(count, cv_count) << "threshold " << threshold;
    std::map<int, int> ours_to_cv, cv_to_ours;
    long pixels = 0;
    for (size_t i = 0; i < runs.size(); ++i)
      for (int x = runs[i].x0; x < runs[i].x1; ++x) {
        const int theirs = cc.at<int>(runs[i].y, x);
        ASSERT_GT(theirs, 0);
        EXPECT_EQ(ours_to_cv.emplace(labels[i], theirs).first->second, theirs);
        EXPECT_EQ(cv_to_ours.emplace(theirs, labels[i]).first->second, labels[i]);
        ++pixels;
      }
    EXPECT_EQ(pixels, cv::countNonZero(binary));
  }
  // Runs reaching across the 64-byte chunks and the row's end.
  cv::Mat bars(3, 200, CV_8U, cv::Scalar(0));
  bars(cv::Rect(60, 0, 70, 1)).setTo(255);
  bars(cv::Rect(128, 1, 72, 1)).setTo(255);
  bars(cv::Rect(0, 2, 1, 1)).setTo(255);
  std::vector<BlobRun> runs;
  std::vector<int> labels;
  EXPECT_EQ(LabelRuns(bars, 1, &runs, &labels), 2);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].x0, 60);
  EXPECT_EQ(runs[0].x1, 130);
  EXPECT_EQ(runs[1].x1, 200);
  EXPECT_EQ(labels[1], 0);
}

TEST(BlobDetector, SessionFrontEndWritesTheCsv) {
  SyntheticSession session = GridSession(3, 0.5, 1.4);
  const std::filesystem::path dir = testing::TempDir();
  SessionConfig config;
  config.name = "blobs";
  config.rate_hz = 100.0;
  config.frames = 3;
  config.cameras = {"cam_01"};
  WriteSessionToml(dir / "session.toml", config);
  CaptureRenderOptions render = RenderOptions(true);
  render.reflections_per_camera = 0;  // the front-end here, the filters above
  WriteCaptureImages(session, dir, render);
  ImageCentroidSummary summary = DetectSessionCentroids(dir);
  ASSERT_EQ(summary.cameras.size(), 1u);
  EXPECT_EQ(summary.centroids, 3 * static_cast<long>(session.markers.labels.size()));
  const CameraCentroids read = ReadCentroidCsv(dir / "capture" / "cam_01.csv", 3);
  for (int f = 0; f < 3; ++f) {
    RenderTruth truth;
    RenderCaptureFrame(session, 0, f, render, &truth);
    ASSERT_EQ(read.frames[f].size(), truth.markers.size());
    for (const RenderedMarker& m : truth.markers) {
      double best = 1e9;
      for (const Centroid& c : read.frames[f]) best = std::min(best, (c.pixel - m.pixel).norm());
      EXPECT_LT(best, 0.3);
    }
  }
  EXPECT_TRUE(DetectSessionCentroids(dir).cameras.empty());  // the CSV exists: nothing to do
  ImageCentroidOptions overwrite;
  overwrite.overwrite = true;
  EXPECT_EQ(DetectSessionCentroids(dir, overwrite).cameras.size(), 1u);
  std::filesystem::remove(dir / "capture" / "cam_01" / "000001.png");
  EXPECT_THROW(DetectSessionCentroids(dir, overwrite), InputError);
}

}  // namespace
}  // namespace hamilton
