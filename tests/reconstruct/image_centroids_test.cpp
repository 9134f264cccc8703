// The image front-end over both ways a capture take is stored: numbered images and one video per
// camera. A lossless FFV1 video gives exactly the PNG images' centroids; a lossy MJPG video gives
// them within a tolerance derived below; a garbage or truncated video, a missing image and a short
// camera are InputErrors naming the file; session.toml's frames = 0 takes the shortest camera.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/text_io.h"
#include "core/session.h"
#include "reconstruct/blobs/image_centroids.h"
#include "synthetic/render/capture_render.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 192, kHeight = 160;

// Two small cameras at the world origin looking along +z, with distortion, and markers on a
// jittered grid at depths giving radii of 2-5 px (fixed seed). The cameras see the same markers
// through different noise.
SyntheticSession SmallSession(int frames) {
  SyntheticSession session;
  Eigen::Matrix3d k;
  k << 400, 0, 95.4, 0, 400, 79.6, 0, 0, 1;
  for (const char* name : {"cam_01", "cam_02"})
    session.rig.cameras.push_back(
        MakeCamera(name, kWidth, kHeight, k, {-0.1, 0.02, 3e-4, -2e-4, 0.0}, Rigid3d()));
  session.humanoid = MakeHumanoid();
  session.poses.assign(frames, SkeletonPose::Rest(session.humanoid.skeleton));
  session.config.rate_hz = 100.0;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> jitter(-5.0, 5.0), depth(0.56, 1.4);
  std::vector<Eigen::Vector2d> grid;
  for (int v = 20; v < kHeight - 14; v += 30)
    for (int u = 20; u < kWidth - 14; u += 30) grid.emplace_back(u, v);
  for (size_t m = 0; m < grid.size(); ++m) session.markers.labels.push_back(std::to_string(m));
  session.markers.Resize(frames);
  for (int f = 0; f < frames; ++f)
    for (size_t m = 0; m < grid.size(); ++m) {
      const Eigen::Vector2d pixel = grid[m] + Eigen::Vector2d(jitter(rng), jitter(rng));
      const Eigen::Vector2d n = session.rig.cameras[0].UndistortToNormalized(pixel);
      session.markers.Set(f, static_cast<int>(m), Eigen::Vector3d(n.x(), n.y(), 1.0) * depth(rng),
                          0.001f);
    }
  return session;
}

// Default sensor noise and reflections; no body or occluders in front of the grid.
CaptureRenderOptions Render() {
  CaptureRenderOptions options;
  options.self_occlusion = false;
  options.capture_dropout = false;
  return options;
}

void WriteSession(const fs::path& dir, int frames) {
  SessionConfig config;
  config.name = "video";
  config.rate_hz = 100.0;
  config.frames = frames;
  config.cameras = {"cam_01", "cam_02"};
  WriteSessionToml(dir / "session.toml", config);
}

FrameSource Source(const fs::path& dir, const std::string& camera) {
  const std::optional<FrameSource> source = FindFrameSource(dir / "capture", camera);
  EXPECT_TRUE(source.has_value()) << dir << " " << camera;
  return source.value_or(FrameSource{});
}

// The message of the InputError that `f` throws, or "" when it throws none.
template <typename F>
std::string InputErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void ExpectSameCentroids(const CameraCentroids& a, const CameraCentroids& b) {
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (size_t f = 0; f < a.frames.size(); ++f) {
    ASSERT_EQ(a.frames[f].size(), b.frames[f].size()) << "frame " << f;
    for (size_t i = 0; i < a.frames[f].size(); ++i) {
      EXPECT_EQ(a.frames[f][i].pixel, b.frames[f][i].pixel) << "frame " << f;
      EXPECT_EQ(a.frames[f][i].radius, b.frames[f][i].radius) << "frame " << f;
    }
  }
}

// The distance from each drawn marker's true projection to the nearest centroid.
std::vector<double> ErrorsToTruth(const SyntheticSession& session, int camera,
                                  const CameraCentroids& centroids) {
  std::vector<double> errors;
  for (int f = 0; f < static_cast<int>(centroids.frames.size()); ++f) {
    RenderTruth truth;
    RenderCaptureFrame(session, camera, f, Render(), &truth);
    for (const RenderedMarker& m : truth.markers) {
      double best = 1e9;
      for (const Centroid& c : centroids.frames[f])
        best = std::min(best, (c.pixel - m.pixel).norm());
      errors.push_back(best);
    }
  }
  return errors;
}

double Rms(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x * x;
  return std::sqrt(sum / std::max<size_t>(1, v.size()));
}

// Every test renders its own takes into its own folder (ctest runs the tests as separate
// processes, in parallel): a PNG folder, an FFV1 .mkv and an MJPG .avi per camera.
class ImageCentroids : public ::testing::Test {
 protected:
  static constexpr int kFrames = 5;
  void SetUp() override {
    WriteCaptureImages(session, root / "png", Render());
    WriteCaptureVideos(session, root / "ffv1", Render());
    CaptureVideoOptions mjpg;
    mjpg.fourcc = "MJPG";
    mjpg.extension = ".avi";
    WriteCaptureVideos(session, root / "mjpg", Render(), mjpg);
  }
  // A copy of `take`'s capture folder in a session folder of its own.
  fs::path CopyOf(const std::string& take, const std::string& name, int frames) const {
    const fs::path dir = root / name;
    fs::create_directories(dir);
    fs::copy(root / take / "capture", dir / "capture", fs::copy_options::recursive);
    WriteSession(dir, frames);
    return dir;
  }
  const SyntheticSession session = SmallSession(kFrames);
  const fs::path root = testing::TempDir();
};

TEST_F(ImageCentroids, LosslessVideoGivesThePngCentroidsExactly) {
  for (const char* camera : {"cam_01", "cam_02"}) {
    const FrameSource png = Source(root / "png", camera);
    const FrameSource video = Source(root / "ffv1", camera);
    ASSERT_TRUE(video.is_video());
    EXPECT_EQ(video.path.filename(), std::string(camera) + ".mkv");
    BlobSummary png_blobs, video_blobs;
    const CameraCentroids from_png = DetectCameraCentroids(png, kFrames, {}, 2, &png_blobs);
    const CameraCentroids from_video = DetectCameraCentroids(video, kFrames, {}, 2, &video_blobs);
    ExpectSameCentroids(from_video, from_png);
    EXPECT_EQ(video_blobs.accepted, png_blobs.accepted);
    EXPECT_EQ(video_blobs.components, png_blobs.components);
    EXPECT_GT(png_blobs.accepted, 5 * 20);
    // 0: every frame the video holds.
    ExpectSameCentroids(DetectCameraCentroids(video, 0, {}), from_png);
  }
}

TEST_F(ImageCentroids, SessionCsvFromVideosEqualsTheOneFromImages) {
  const fs::path png = CopyOf("png", "session_png", kFrames);
  const fs::path video = CopyOf("ffv1", "session_video", kFrames);
  const ImageCentroidSummary a = DetectSessionCentroids(png);
  const ImageCentroidSummary b = DetectSessionCentroids(video);
  ASSERT_EQ(b.cameras, (std::vector<std::string>{"cam_01", "cam_02"}));
  EXPECT_EQ(b.frames, kFrames);
  EXPECT_EQ(b.camera_frames, (std::vector<int>{kFrames, kFrames}));
  EXPECT_EQ(b.sources[0], (video / "capture" / "cam_01.mkv").string());
  EXPECT_EQ(a.centroids, b.centroids);
  for (const char* camera : {"cam_01", "cam_02"})
    EXPECT_EQ(ReadFileToString(video / "capture" / (std::string(camera) + ".csv")),
              ReadFileToString(png / "capture" / (std::string(camera) + ".csv")));
}

// MJPG (FFmpeg's default quality) quantises each 8 x 8 block's DCT coefficients, which moves the
// grey levels of a blob's window by a few levels in a pattern tied to the block grid, not to the
// disc: the centroid moves by (intensity error x lever arm) / blob volume. Over the markers that
// the lossless take finds within 0.1 px of their true projection (isolated, not clipped, away from
// the reflections; 145-147 of 150), measured on these 2-5 px discs: 0.030-0.033 px RMS and 0.14 px
// max from the true projections, against 0.018-0.019 px RMS losslessly (the read and shot noise):
// JPEG's error adds about 0.026 px RMS in quadrature. The bounds are about twice the measured
// figures: lossy video costs centroid accuracy (still far below the 0.2 px that mocap cameras'
// centroids carry) but finds the same markers.
TEST_F(ImageCentroids, LossyVideoStaysNearTheTruth) {
  for (int c = 0; c < 2; ++c) {
    const std::string camera = session.rig.cameras[c].name;
    const FrameSource video = Source(root / "mjpg", camera);
    EXPECT_EQ(video.path.extension(), ".avi");
    const std::vector<double> lossy =
        ErrorsToTruth(session, c, DetectCameraCentroids(video, kFrames, {}));
    const std::vector<double> lossless =
        ErrorsToTruth(session, c, DetectCameraCentroids(Source(root / "png", camera), kFrames, {}));
    std::vector<double> kept_lossy, kept_lossless;
    for (size_t i = 0; i < lossless.size(); ++i)
      if (lossless[i] < 0.1) {
        kept_lossless.push_back(lossless[i]);
        kept_lossy.push_back(lossy[i]);
      }
    const double max_lossy = *std::max_element(kept_lossy.begin(), kept_lossy.end());
    std::printf("%s: %zu of %zu markers; lossless %.4f px RMS, MJPG %.4f px RMS (max %.3f)\n",
                camera.c_str(), kept_lossy.size(), lossless.size(), Rms(kept_lossless),
                Rms(kept_lossy), max_lossy);
    EXPECT_GT(kept_lossy.size(), 0.8 * lossless.size());
    EXPECT_LT(Rms(kept_lossless), 0.03);
    EXPECT_LT(Rms(kept_lossy), 0.07);
    EXPECT_LT(max_lossy, 0.3);
  }
}

TEST_F(ImageCentroids, GarbageVideoIsAnInputErrorNamingIt) {
  const fs::path dir = CopyOf("ffv1", "garbage", kFrames);
  const fs::path video = dir / "capture" / "cam_02.mkv";
  std::mt19937 rng(3);
  std::string bytes(20000, '\0');
  for (char& b : bytes) b = static_cast<char>(rng());
  std::ofstream(video, std::ios::binary | std::ios::trunc) << bytes;
  const std::string message = InputErrorOf([&] { DetectSessionCentroids(dir); });
  EXPECT_NE(message.find(video.string()), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(dir / "capture" / "cam_01.csv"));  // nothing written on bad input
}

TEST_F(ImageCentroids, TruncatedVideoIsAnInputErrorNamingIt) {
  const fs::path dir = CopyOf("ffv1", "truncated", kFrames);
  const fs::path video = dir / "capture" / "cam_01.mkv";
  fs::resize_file(video, fs::file_size(video) / 2);
  const std::string message = InputErrorOf([&] { DetectSessionCentroids(dir); });
  EXPECT_NE(message.find(video.string()), std::string::npos) << message;
  EXPECT_NE(message.find("5 expected"), std::string::npos) << message;
}

TEST_F(ImageCentroids, MissingImageIsAnInputErrorNamingItsFile) {
  const fs::path dir = CopyOf("png", "missing", kFrames);
  fs::remove(dir / "capture" / "cam_02" / "000002.png");
  const std::string message = InputErrorOf([&] { DetectSessionCentroids(dir); });
  EXPECT_NE(message.find((dir / "capture" / "cam_02" / "000002.png").string()), std::string::npos)
      << message;
  // Frame 0 missing, other names: the file is named as its neighbours are.
  fs::remove(dir / "capture" / "cam_01" / "000000.png");
  const std::string first =
      InputErrorOf([&] { DetectCameraCentroids(Source(dir, "cam_01"), 0, {}); });
  EXPECT_NE(first.find((dir / "capture" / "cam_01" / "000000.png").string()), std::string::npos)
      << first;
}

TEST_F(ImageCentroids, UnpaddedNamesAndOtherFormatsAreFrames) {
  const fs::path dir = CopyOf("png", "renamed", kFrames);
  const fs::path folder = dir / "capture" / "cam_01";
  for (int f = 0; f < kFrames; ++f)
    fs::rename(folder / FrameFileName(f), folder / (std::to_string(f) + ".png"));
  ExpectSameCentroids(DetectCameraCentroids(Source(dir, "cam_01"), kFrames, {}),
                      DetectCameraCentroids(Source(root / "png", "cam_01"), kFrames, {}));
  fs::remove(folder / "3.png");
  const std::string message =
      InputErrorOf([&] { DetectCameraCentroids(Source(dir, "cam_01"), kFrames, {}); });
  EXPECT_NE(message.find((folder / "3.png").string()), std::string::npos) << message;
}

// session.toml asks for more frames than a camera holds: an InputError naming the camera's video
// or folder, with the frames found and expected (a wrong frames value or a cut recording must not
// pass silently; frames = 0 is the way to take what the cameras hold).
TEST_F(ImageCentroids, CameraShorterThanSessionFramesIsAnInputError) {
  const fs::path video_dir = CopyOf("ffv1", "short_video", kFrames + 1);
  std::string message = InputErrorOf([&] { DetectSessionCentroids(video_dir); });
  EXPECT_NE(message.find((video_dir / "capture" / "cam_01.mkv").string()), std::string::npos)
      << message;
  EXPECT_NE(message.find("5 frames, 6 expected"), std::string::npos) << message;

  const fs::path png_dir = CopyOf("png", "short_png", kFrames + 1);
  message = InputErrorOf([&] { DetectSessionCentroids(png_dir); });
  EXPECT_NE(message.find((png_dir / "capture" / "cam_01").string()), std::string::npos) << message;
  EXPECT_NE(message.find("5 frames found, 6 expected"), std::string::npos) << message;
}

// frames = 0: every camera is cut to the shortest one, here a PNG folder of 3 frames beside a
// video of 5; a longer frames value than the take is never needed.
TEST_F(ImageCentroids, FramesZeroTakesTheShortestCamera) {
  const fs::path dir = CopyOf("ffv1", "shortest", 0);
  fs::remove(dir / "capture" / "cam_02.mkv");
  fs::copy(root / "png" / "capture" / "cam_02", dir / "capture" / "cam_02");
  for (int f = 3; f < kFrames; ++f) fs::remove(dir / "capture" / "cam_02" / FrameFileName(f));
  const ImageCentroidSummary summary = DetectSessionCentroids(dir);
  EXPECT_EQ(summary.frames, 3);
  EXPECT_EQ(summary.camera_frames, (std::vector<int>{3, 3}));  // the video read up to the images
  ExpectSameCentroids(ReadCentroidCsv(dir / "capture" / "cam_01.csv", 3),
                      DetectCameraCentroids(Source(root / "png", "cam_01"), 3, {}));

  // Videos only: each to its end, then cut to the shortest.
  const fs::path videos = CopyOf("ffv1", "shortest_videos", 0);
  const fs::path video = videos / "capture" / "cam_02.mkv";
  fs::resize_file(video, fs::file_size(video) / 2);
  const ImageCentroidSummary cut = DetectSessionCentroids(videos);
  ASSERT_EQ(cut.camera_frames.size(), 2u);
  EXPECT_EQ(cut.camera_frames[0], kFrames);
  EXPECT_LT(cut.camera_frames[1], kFrames);
  EXPECT_EQ(cut.frames, cut.camera_frames[1]);
  ExpectSameCentroids(ReadCentroidCsv(videos / "capture" / "cam_01.csv", cut.frames),
                      DetectCameraCentroids(Source(root / "png", "cam_01"), cut.frames, {}));
}

TEST_F(ImageCentroids, ProgressReachesOne) {
  const fs::path dir = CopyOf("ffv1", "progress", kFrames);
  double last = 0.0;
  int calls = 0;
  DetectSessionCentroids(dir, {}, [&](double fraction) {
    EXPECT_GE(fraction, last);
    last = fraction;
    ++calls;
  });
  EXPECT_EQ(calls, 2 * kFrames);
  EXPECT_DOUBLE_EQ(last, 1.0);
}

}  // namespace
}  // namespace hamilton
