// Grey videos read with libavcodec directly (core/io/grey_video.h): the same frames, in the same
// order and number, as cv::VideoCapture gives after its BGR round trip; anything else refused so
// that cv::VideoCapture reads it.

#include "core/io/grey_video.h"

#include <fstream>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/io/frame_source.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

// A 96 x 64 frame, every value 0-255 present, different in every frame.
cv::Mat Frame(int index) {
  cv::Mat image(64, 96, CV_8U);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      image.at<uchar>(y, x) = static_cast<uchar>((index * 53 + x * 11 + y * 96 + x * y) % 256);
  return image;
}

fs::path WriteVideo(const std::string& name, int fourcc, int frames, bool colour) {
  const fs::path path = testing::TempDir() / name;
  cv::VideoWriter writer(path.string(), cv::CAP_FFMPEG, fourcc, 120, cv::Size(96, 64), colour);
  EXPECT_TRUE(writer.isOpened()) << path;
  for (int i = 0; i < frames; ++i) {
    cv::Mat frame = Frame(i);
    if (colour) cv::cvtColor(frame, frame, cv::COLOR_GRAY2BGR);
    writer.write(frame);
  }
  return path;
}

TEST(GreyVideo, FfvOneGreyFramesAsVideoCaptureGivesThem) {
  const fs::path path = WriteVideo("grey.mkv", cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 25,
                                   /*colour=*/false);
  std::unique_ptr<GreyVideoReader> reader = GreyVideoReader::Open(path, 1);
  ASSERT_NE(reader, nullptr);
  EXPECT_EQ(reader->width(), 96);
  EXPECT_EQ(reader->height(), 64);
  cv::VideoCapture capture(path.string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(capture.isOpened());
  int frames = 0;
  cv::Mat ours;
  cv::Mat theirs;
  while (reader->Read(&ours)) {
    ASSERT_TRUE(capture.read(theirs)) << "VideoCapture ends first, at frame " << frames;
    ASSERT_EQ(ours.type(), CV_8UC1);
    EXPECT_EQ(cv::norm(ours, ToGrey8(theirs), cv::NORM_INF), 0.0) << "frame " << frames;
    EXPECT_EQ(cv::norm(ours, Frame(frames), cv::NORM_INF), 0.0) << "frame " << frames;
    ++frames;
  }
  EXPECT_FALSE(capture.read(theirs)) << "VideoCapture has more frames";
  EXPECT_EQ(frames, 25);
  EXPECT_FALSE(reader->Read(&ours)) << "stays at the end";
}

TEST(GreyVideo, OtherStreamsAreLeftToVideoCapture) {
  EXPECT_EQ(
      GreyVideoReader::Open(WriteVideo("colour.mkv", cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 3,
                                       /*colour=*/true)),
      nullptr);
  const fs::path text = testing::TempDir() / "text.mkv";
  std::ofstream(text) << "not a video";
  EXPECT_EQ(GreyVideoReader::Open(text), nullptr);
  EXPECT_EQ(GreyVideoReader::Open(testing::TempDir() / "absent.mkv"), nullptr);
}

TEST(GreyVideo, FrameSourceReadsAGreyVideoThroughIt) {
  const fs::path path = WriteVideo("cam_01.mkv", cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 9,
                                   /*colour=*/false);
  const FrameSource source = *FindFrameSource(path.parent_path(), "cam_01");
  std::vector<int> seen;
  ForEachFrame(
      source,
      [&](int frame, const cv::Mat& grey) {
        EXPECT_EQ(cv::norm(grey, Frame(frame), cv::NORM_INF), 0.0) << "frame " << frame;
        return seen.push_back(frame), true;
      },
      2, 7);
  EXPECT_EQ(seen, (std::vector<int>{0, 2, 4, 6}));
  seen.clear();
  // A visitor that stops at the first frame: one frame visited, no "no frames" error.
  EXPECT_EQ(
      ForEachFrame(source, [&](int frame, const cv::Mat&) { return seen.push_back(frame), false; }),
      1);
  EXPECT_EQ(FrameSize(source), (std::array<int, 2>{96, 64}));
}

}  // namespace
}  // namespace hamilton
