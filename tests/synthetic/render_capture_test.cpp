// Rendered capture frames: disc centroids against the true projections, radius against distance,
// occlusion and visibility against the capture take, determinism, the written folder and videos.
#include <cmath>
#include <filesystem>
#include <set>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "synthetic/render/capture_render.h"
#include "synthetic/rig_generator.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

// One small camera at the world origin looking along +z, with distortion, and markers on a
// jittered grid over its image at depths giving radii of 3-8 px.
SyntheticSession GridSession(int frames = 1, double depth_min = 0.5, double depth_max = 1.4) {
  SyntheticSession session;
  Eigen::Matrix3d k;
  k << 600, 0, 159.3, 0, 600, 127.8, 0, 0, 1;
  session.rig.cameras.push_back(
      MakeCamera("cam_01", 320, 256, k, {-0.12, 0.03, 4e-4, -3e-4, 0.0}, Rigid3d()));
  session.humanoid = MakeHumanoid();
  session.poses.assign(frames, SkeletonPose::Rest(session.humanoid.skeleton));
  const Camera& camera = session.rig.cameras[0];
  std::vector<Eigen::Vector2d> pixels;
  for (int v = 30; v < 256 - 20; v += 40)
    for (int u = 30; u < 320 - 20; u += 40) pixels.emplace_back(u, v);
  for (size_t m = 0; m < pixels.size(); ++m)
    session.markers.labels.push_back(std::to_string(m));  // not "M" + ...: GCC 12 -Wrestrict
  session.markers.Resize(frames);
  for (int f = 0; f < frames; ++f) {
    for (size_t m = 0; m < pixels.size(); ++m) {
      // Deterministic jitter and depth per marker and frame.
      const double a = std::sin(12.9898 * (m + 1) + 78.233 * (f + 1)) * 43758.5453;
      const double j = a - std::floor(a);
      const Eigen::Vector2d pixel = pixels[m] + Eigen::Vector2d(8.0 * j - 4.0, 6.0 - 12.0 * j);
      const double depth = depth_min + (depth_max - depth_min) * std::fmod(7.0 * j, 1.0);
      const Eigen::Vector2d n = camera.UndistortToNormalized(pixel);
      session.markers.Set(f, static_cast<int>(m), Eigen::Vector3d(n.x(), n.y(), 1.0) * depth,
                          0.001f);
    }
  }
  return session;
}

CaptureRenderOptions NoiseFree() {
  CaptureRenderOptions options;
  options.read_noise = 0.0;
  options.shot_noise_gain = 0.0;
  options.reflections_per_camera = 0;
  options.self_occlusion = false;
  options.capture_dropout = false;
  return options;
}

// Background-subtracted intensity-weighted centroid of the window of half size `half` about `at`.
Eigen::Vector2d WindowCentroid(const cv::Mat& image, const Eigen::Vector2d& at, int half,
                               double background) {
  double w = 0, x = 0, y = 0;
  const int cu = static_cast<int>(std::lround(at.x())), cv_ = static_cast<int>(std::lround(at.y()));
  for (int v = cv_ - half; v <= cv_ + half; ++v)
    for (int u = cu - half; u <= cu + half; ++u) {
      const double value = image.at<uint8_t>(v, u) - background;
      w += value;
      x += value * u;
      y += value * v;
    }
  return Eigen::Vector2d(x / w, y / w);
}

TEST(RenderCapture, DiscCentroidIsTheProjectionOfTheMarkerCentre) {
  const SyntheticSession session = GridSession(4);
  const CaptureRenderOptions options = NoiseFree();
  double sum_sq = 0.0, max_error = 0.0;
  int n = 0;
  for (int f = 0; f < 4; ++f) {
    RenderTruth truth;
    const cv::Mat image = RenderCaptureFrame(session, 0, f, options, &truth);
    ASSERT_EQ(image.type(), CV_8UC1);
    ASSERT_EQ(truth.markers.size(), session.markers.labels.size());
    for (const RenderedMarker& marker : truth.markers) {
      ASSERT_FALSE(marker.clipped);
      const Eigen::Vector3d p = session.markers.At(f, marker.marker);
      EXPECT_NEAR((marker.pixel - *session.rig.cameras[0].Project(p)).norm(), 0.0, 1e-12);
      const int half = static_cast<int>(std::ceil(marker.radius_px * 1.3)) + 4;
      const Eigen::Vector2d c = WindowCentroid(image, marker.pixel, half, options.background_level);
      const double e = (c - marker.pixel).norm();
      sum_sq += e * e;
      max_error = std::max(max_error, e);
      ++n;
    }
  }
  const double rms = std::sqrt(sum_sq / n);
  std::printf("rendered disc centroid vs projection: %d discs, RMS %.4f px, max %.4f px\n", n, rms,
              max_error);
  EXPECT_LT(rms, 0.01);
  EXPECT_LT(max_error, 0.03);
}

TEST(RenderCapture, RadiusFollowsSizeAndDistance) {
  const SyntheticSession session = GridSession(1);
  RenderTruth truth;
  RenderCaptureFrame(session, 0, 0, NoiseFree(), &truth);
  const Camera& camera = session.rig.cameras[0];
  for (const RenderedMarker& marker : truth.markers) {
    const double depth = session.markers.At(0, marker.marker).z();
    // The lens scales the disc by the local magnification; near the centre it is fx r / z.
    EXPECT_NEAR(marker.radius_px / (camera.fx() * 0.007 / depth), 1.0, 0.12);
  }
  // The image is brighter where the marker is: the volume over the disc is level x area.
  const cv::Mat image = RenderCaptureFrame(session, 0, 0, NoiseFree());
  const RenderedMarker& m = truth.markers[0];
  EXPECT_GT(image.at<uint8_t>(static_cast<int>(std::lround(m.pixel.y())),
                              static_cast<int>(std::lround(m.pixel.x()))),
            150);
  EXPECT_EQ(image.at<uint8_t>(0, 0), 6);
}

TEST(RenderCapture, DeterministicAndNoisy) {
  const SyntheticSession session = GridSession(1);
  CaptureRenderOptions options;
  options.self_occlusion = false;
  options.capture_dropout = false;
  RenderTruth truth;
  const cv::Mat a = RenderCaptureFrame(session, 0, 0, options, &truth);
  const cv::Mat b = RenderCaptureFrame(session, 0, 0, options);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_EQ(truth.reflections.size(), 3u);
  cv::Scalar mean, stddev;
  cv::meanStdDev(a(cv::Rect(0, 0, 20, 20)), mean, stddev);
  EXPECT_NEAR(mean[0], 6.0, 0.5);
  EXPECT_NEAR(stddev[0], 1.0, 0.25);
  options.seed = 2;
  EXPECT_GT(cv::norm(a, RenderCaptureFrame(session, 0, 0, options), cv::NORM_INF), 0.0);
}

// On the tiny preset, the drawn markers are those of the capture take: every centroid's marker is
// drawn, and a drawn marker missing from the take was merged there or lies at the image border.
TEST(RenderCapture, VisibilityAgreesWithTheCaptureTake) {
  SyntheticSessionOptions preset = SyntheticPreset("tiny");
  const SyntheticSession session = GenerateSyntheticSession(preset);
  CaptureRenderOptions options;
  int occluded = 0, drawn = 0;
  for (int c = 0; c < static_cast<int>(session.rig.cameras.size()); ++c) {
    const Camera& camera = session.rig.cameras[c];
    for (int f = 0; f < session.capture.num_frames; f += 29) {
      RenderTruth truth;
      RenderCaptureFrame(session, c, f, options, &truth);
      occluded += static_cast<int>(truth.occluded.size());
      std::set<int> rendered;
      for (const RenderedMarker& m : truth.markers) rendered.insert(m.marker);
      drawn += static_cast<int>(rendered.size());
      for (int source : session.capture.source[c][f])
        if (source >= 0) {
          EXPECT_TRUE(rendered.count(source)) << "camera " << c << " frame " << f;
        }
      std::set<int> in_take(session.capture.source[c][f].begin(),
                            session.capture.source[c][f].end());
      for (const RenderedMarker& m : truth.markers) {
        if (in_take.count(m.marker)) continue;
        bool merged = false;
        for (const RenderedMarker& o : truth.markers)
          merged |= o.marker != m.marker && (o.pixel - m.pixel).norm() < 2.0;
        EXPECT_TRUE(merged || !camera.InImage(m.pixel, 1.0)) << "marker " << m.marker;
      }
    }
  }
  EXPECT_GT(occluded, 0);
  EXPECT_GT(drawn, 100);
}

TEST(RenderCapture, WritesOnePngPerCameraAndFrame) {
  SyntheticSession session = GridSession(3);
  session.rig.cameras.push_back(session.rig.cameras[0]);
  session.rig.cameras[1].name = "cam_02";
  const std::filesystem::path dir = testing::TempDir();
  CaptureRenderOptions options = NoiseFree();
  const ImageWriteSummary summary = WriteCaptureImages(session, dir, options);
  EXPECT_EQ(summary.files, 6u);
  for (const char* camera : {"cam_01", "cam_02"})
    for (int f = 0; f < 3; ++f) {
      const cv::Mat read =
          cv::imread((dir / "capture" / camera / FrameFileName(f)).string(), cv::IMREAD_UNCHANGED);
      ASSERT_FALSE(read.empty());
      EXPECT_EQ(
          cv::norm(read, RenderCaptureFrame(session, camera[5] - '1', f, options), cv::NORM_INF),
          0.0);
    }
  EXPECT_EQ(FrameFileName(42), "000042.png");
}

// --capture-video: one FFV1 video per camera whose frames decode bit-exactly to the rendered ones.
TEST(RenderCapture, WritesOneLosslessVideoPerCamera) {
  SyntheticSession session = GridSession(3);
  session.rig.cameras.push_back(session.rig.cameras[0]);
  session.rig.cameras[1].name = "cam_02";
  const std::filesystem::path dir = testing::TempDir();
  CaptureRenderOptions options;  // default noise: exactness is not helped by flat images
  options.self_occlusion = false;
  options.capture_dropout = false;
  const ImageWriteSummary summary = WriteCaptureVideos(session, dir, options);
  EXPECT_EQ(summary.files, 2u);
  EXPECT_GT(summary.bytes, 0u);
  for (int c = 0; c < 2; ++c) {
    const std::filesystem::path path = dir / "capture" / (session.rig.cameras[c].name + ".mkv");
    cv::VideoCapture video(path.string(), cv::CAP_FFMPEG);
    ASSERT_TRUE(video.isOpened()) << path;
    cv::Mat frame, grey;
    int f = 0;
    for (; video.read(frame); ++f) {
      ASSERT_LT(f, 3);
      cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);  // FFmpeg hands grey video over as BGR
      EXPECT_EQ(cv::norm(grey, RenderCaptureFrame(session, c, f, options), cv::NORM_INF), 0.0)
          << path << " frame " << f;
    }
    EXPECT_EQ(f, 3);
  }
  // Only the finished videos are left, no temporary files.
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "capture")) {
    EXPECT_EQ(entry.path().extension(), ".mkv");
    ++files;
  }
  EXPECT_EQ(files, 2u);
  CaptureVideoOptions bad;
  bad.fourcc = "FFV";
  EXPECT_FALSE(bad.Check().empty());
  EXPECT_THROW(WriteCaptureVideos(session, dir, options, bad), std::invalid_argument);
}

TEST(RenderCapture, RefusesBadOptions) {
  const SyntheticSession session = GridSession(1);
  CaptureRenderOptions options;
  options.supersample = 0;
  EXPECT_FALSE(options.Check().empty());
  EXPECT_THROW(RenderCaptureFrame(session, 0, 0, options), std::invalid_argument);
  EXPECT_THROW(RenderCaptureFrame(session, 1, 0, {}), std::invalid_argument);
  EXPECT_THROW(RenderCaptureFrame(session, 0, 5, {}), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
