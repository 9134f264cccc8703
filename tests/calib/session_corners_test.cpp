// The calibration take's image front-end (calib/session_corners.h): board corners from numbered
// images of any format, from videos, from a one-image floor view, with a stride, and bad takes.

#include "calib/session_corners.h"

#include "calib/calibrate_rig.h"

#include <cmath>
#include <fstream>
#include <memory>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "core/error.h"
#include "core/io/frame_source.h"
#include "core/io/text_io.h"
#include "core/session.h"
#include "synthetic/render/board_render.h"
#include "synthetic/synthetic_session.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 6;
constexpr int kCameras = 3;

// A tiny session with a 6-frame rendered calibration take seen by 3 cameras, and no corner files.
class RenderedTake : public ::testing::Test {
 protected:
  // Per test, not per suite: ctest runs every test in a process of its own, in parallel, and each
  // needs a folder of its own.
  void SetUp() override {
    SyntheticSessionOptions options = SyntheticPreset("tiny");
    options.calibration.num_frames = kFrames;
    options.calibration.frames_per_key = 2;
    options.calibration.floor_frames = 1;
    options.calibration.noise_px = 0.0;  // the corner files' truth: exact projections
    session_ = std::make_unique<SyntheticSession>(GenerateSyntheticSession(options));
    session_->rig.cameras.resize(kCameras);
    session_->config.cameras.resize(kCameras);
    dir_ = testing::TempDir() / "rendered";
    SyntheticWriteOptions write;
    write.camera_files = false;  // no corner files: the front-end must detect them
    WriteSyntheticSession(*session_, dir_, write);
    WriteCalibrationImages(*session_, dir_);
  }

  // A copy of the rendered session folder, to turn into other formats.
  fs::path Copy(const std::string& name) const {
    const fs::path copy = dir_.parent_path() / name;
    fs::copy(dir_, copy, fs::copy_options::recursive);
    return copy;
  }
  std::string Camera(int c) const { return session_->rig.cameras[c].name; }

  // Replaces calibration/<camera>/ by a video of its frames.
  void ToVideo(const fs::path& dir, int c, const std::string& extension, int fourcc,
               int frames = kFrames) const {
    const fs::path folder = dir / "calibration" / Camera(c);
    const FrameSource source = *FindFrameSource(dir / "calibration", Camera(c));
    const std::array<int, 2> size = FrameSize(source);
    cv::VideoWriter writer((dir / "calibration" / (Camera(c) + extension)).string(), cv::CAP_FFMPEG,
                           fourcc, 30, cv::Size(size[0], size[1]), false);
    ASSERT_TRUE(writer.isOpened());
    ForEachFrame(
        source, [&](int, const cv::Mat& grey) { return writer.write(grey), true; }, 1, frames);
    writer.release();
    fs::remove_all(folder);
  }

  CameraCorners Corners(const fs::path& dir, int c) const {
    return ReadCornersCsv(SessionPaths(dir).calibration_corners(Camera(c)));
  }

  std::unique_ptr<SyntheticSession> session_;
  fs::path dir_;
};

// The largest distance between the corners two detections share, and how many they share.
std::pair<double, int> Compare(const CameraCorners& a, const CameraCorners& b) {
  double worst = 0.0;
  int shared = 0;
  for (size_t f = 0; f < std::min(a.frames.size(), b.frames.size()); ++f)
    for (const CornerObservation& p : a.frames[f])
      for (const CornerObservation& q : b.frames[f])
        if (p.corner_id == q.corner_id) {
          worst = std::max(worst, (p.pixel - q.pixel).norm());
          ++shared;
        }
  return {worst, shared};
}

long Count(const CameraCorners& corners) {
  long n = 0;
  for (const auto& frame : corners.frames) n += static_cast<long>(frame.size());
  return n;
}

TEST_F(RenderedTake, PngCornersMatchTheTruth) {
  const fs::path dir = Copy("png");
  const SessionCornerSummary summary = DetectSessionCorners(dir);
  ASSERT_EQ(summary.cameras.size(), static_cast<size_t>(kCameras));
  long found = 0;
  double sum_squares = 0.0;
  for (int c = 0; c < kCameras; ++c) {
    EXPECT_EQ(summary.cameras[c].frames, kFrames);
    const CameraCorners corners = Corners(dir, c);
    found += Count(corners);
    const auto [worst, shared] = Compare(corners, session_->calibration.corners[c]);
    EXPECT_EQ(shared, Count(corners));  // every detected corner is a true one
    // The detector's own bounds on rendered views (tests/calib/detect_charuco_test.cpp: max 0.3
    // px on 15-18 px squares tilted up to 60 degrees); this take's views have 20-60 px squares
    // (measured: 0.088 px at worst, 1.03 px before the saddle fit).
    std::printf("%s: %d corners, worst %.3f px\n", Camera(c).c_str(), shared, worst);
    EXPECT_LT(worst, 0.3) << Camera(c);
    for (size_t f = 0; f < corners.frames.size(); ++f)
      for (const CornerObservation& p : corners.frames[f])
        for (const CornerObservation& q : session_->calibration.corners[c].frames[f])
          if (p.corner_id == q.corner_id) sum_squares += (p.pixel - q.pixel).squaredNorm();
  }
  ASSERT_GT(found, 100);
  // Per component: the detector's tests bound it by 0.08 px on small oblique squares and 0.1 px on
  // large ones (tests/calib/detect_charuco_test.cpp); measured 0.022 px over 210 corners.
  const double rms = std::sqrt(sum_squares / (2.0 * found));
  std::printf("%ld corners, RMS %.4f px per component\n", found, rms);
  EXPECT_LT(rms, 0.08);
}

TEST_F(RenderedTake, LosslessVideoJpegImagesAndAJpegFloorGiveTheSameCorners) {
  const fs::path png = Copy("reference");
  DetectSessionCorners(png);
  const fs::path dir = Copy("mixed");
  ToVideo(dir, 0, ".mkv", cv::VideoWriter::fourcc('F', 'F', 'V', '1'));
  // Camera 1 as numbered JPEG files without zero padding, its floor view as one JPEG.
  const fs::path folder = dir / "calibration" / Camera(1);
  for (int f = 0; f < kFrames; ++f) {
    const fs::path from = folder / FrameFileName(f);
    cv::imwrite((folder / (std::to_string(f) + ".jpg")).string(), cv::imread(from.string()),
                {cv::IMWRITE_JPEG_QUALITY, 98});
    fs::remove(from);
  }
  const fs::path floor = dir / "calibration" / "floor" / (Camera(1) + ".png");
  const bool floor_view = fs::exists(floor);
  if (floor_view) {
    cv::imwrite((dir / "calibration" / "floor" / (Camera(1) + ".jpg")).string(),
                cv::imread(floor.string()), {cv::IMWRITE_JPEG_QUALITY, 98});
    fs::remove(floor);
  }
  const SessionCornerSummary summary = DetectSessionCorners(dir);
  ASSERT_EQ(summary.cameras.size(), static_cast<size_t>(kCameras));
  EXPECT_EQ(summary.cameras[0].source, (dir / "calibration" / (Camera(0) + ".mkv")).string());
  EXPECT_EQ(summary.cameras[0].frames, kFrames);
  EXPECT_EQ(summary.cameras[1].frames, kFrames);
  // FFV1 is lossless: the same pixels, the same corners.
  const auto [video_worst, video_shared] = Compare(Corners(dir, 0), Corners(png, 0));
  EXPECT_EQ(video_worst, 0.0);
  EXPECT_EQ(video_shared, Count(Corners(png, 0)));
  // JPEG at quality 98 moves a corner by a few hundredths of a pixel.
  const auto [jpeg_worst, jpeg_shared] = Compare(Corners(dir, 1), Corners(png, 1));
  EXPECT_LT(jpeg_worst, 0.1);
  EXPECT_GE(jpeg_shared, Count(Corners(png, 1)) - 2);
  EXPECT_EQ(summary.cameras[1].floor, floor_view);
  if (floor_view) {
    const CameraCorners floor_corners = ReadCornersCsv(SessionPaths(dir).floor_corners(Camera(1)));
    EXPECT_LT(Compare(floor_corners, session_->floor.corners[1]).first, 0.5);
  }
  // The size of a video take comes from the video.
  EXPECT_EQ(*CalibrationImageSize(dir, Camera(0)),
            (std::array<int, 2>{session_->rig.cameras[0].width, session_->rig.cameras[0].height}));
}

TEST_F(RenderedTake, StrideAndAShorterVideo) {
  const fs::path dir = Copy("stride");
  ToVideo(dir, 0, ".avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), kFrames - 2);
  SessionCornerOptions options;
  options.stride = 2;
  const SessionCornerSummary summary = DetectSessionCorners(dir, options);
  EXPECT_EQ(summary.cameras[0].frames, (kFrames - 2 + 1) / 2);  // frames 0 and 2 of 4
  EXPECT_EQ(summary.cameras[1].frames, kFrames / 2);
  for (int c = 0; c < 2; ++c) {
    const CameraCorners corners = Corners(dir, c);
    for (size_t f = 0; f < corners.frames.size(); ++f)
      if (f % 2 == 1) {
        EXPECT_TRUE(corners.frames[f].empty()) << "frame " << f;
      }
  }
  // A second run leaves the corner files alone; --redetect runs again.
  EXPECT_TRUE(DetectSessionCorners(dir).cameras[0].skipped);
  options.overwrite = true;
  EXPECT_FALSE(DetectSessionCorners(dir, options).cameras[0].skipped);
}

TEST_F(RenderedTake, BadTakesNameTheFile) {
  const fs::path dir = Copy("bad");
  fs::remove_all(dir / "calibration" / Camera(0));
  std::ofstream(dir / "calibration" / (Camera(0) + ".mp4")) << "not a video";
  try {
    DetectSessionCorners(dir);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(Camera(0) + ".mp4"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "calibration" / (Camera(0) + ".avi")) << "another";
  EXPECT_THROW(HasCalibrationImages(dir, Camera(0)), InputError);  // two videos of one camera

  SessionCornerOptions options;
  options.stride = 0;
  EXPECT_THROW(DetectSessionCorners(dir, options), std::invalid_argument);
}

TEST_F(RenderedTake, ABoardTheDetectorsCannotReadIsBadInputBeforeAnyFrame) {
  const fs::path dir = Copy("board");
  SessionConfig session = ReadSessionToml(SessionPaths(dir).session_toml());
  ASSERT_TRUE(session.board.has_value());
  session.board->type = BoardType::kAprilTagGrid;
  session.board->family = "tag99h1";  // not a family of the AprilTag library
  WriteSessionToml(SessionPaths(dir).session_toml(), session);
  try {
    DetectSessionCorners(dir);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.place(), "[board]");
    EXPECT_NE(std::string(e.what()).find("tag99h1"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(SessionPaths(dir).calibration_corners(Camera(0))));
}

TEST_F(RenderedTake, CalibrationRefusesAnImageSizeTheFramesContradict) {
  const fs::path dir = Copy("size");
  SessionConfig session = ReadSessionToml(SessionPaths(dir).session_toml());
  session.image_size = {640, 480};
  WriteSessionToml(SessionPaths(dir).session_toml(), session);
  try {
    CalibrateSession(dir, RigCalibrationOptions(), nullptr);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.place(), "[session].image_size");
    EXPECT_NE(std::string(e.what()).find("640 x 480"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hamilton
