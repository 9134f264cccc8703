// A camera's take from numbered images or from a video (core/io/frame_source.h).

#include "core/io/frame_source.h"

#include <fstream>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/error.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

// A 64 x 48 frame whose pixels encode the frame index, different everywhere.
cv::Mat Frame(int index) {
  cv::Mat image(48, 64, CV_8U);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      image.at<uchar>(y, x) = static_cast<uchar>((index * 37 + x * 3 + y * 5) % 256);
  return image;
}

void WriteVideo(const fs::path& path, int fourcc, int frames, bool colour) {
  cv::VideoWriter writer(path.string(), cv::CAP_FFMPEG, fourcc, 120, cv::Size(64, 48), colour);
  ASSERT_TRUE(writer.isOpened()) << path;
  for (int i = 0; i < frames; ++i) {
    cv::Mat frame = Frame(i);
    if (colour) cv::cvtColor(frame, frame, cv::COLOR_GRAY2BGR);
    writer.write(frame);
  }
}

using testing::InputErrorOf;

TEST(FrameSource, Extensions) {
  EXPECT_TRUE(LooksLikeVideo("take.MP4"));
  EXPECT_TRUE(LooksLikeVideo("a/b/cam_01.mkv"));
  EXPECT_TRUE(LooksLikeVideo("cam.avi"));
  EXPECT_FALSE(LooksLikeVideo("000001.png"));
  EXPECT_FALSE(LooksLikeVideo("mkv"));
  EXPECT_TRUE(LooksLikeImage("000001.png"));
  EXPECT_TRUE(LooksLikeImage("left01.JPG"));
  EXPECT_FALSE(LooksLikeImage("cam.corners.csv"));
}

TEST(FrameSource, NumberedImagesByIndexWhateverTheDigitsAndFormat) {
  const fs::path dir = testing::TempDir();
  cv::imwrite((dir / "000002.png").string(), Frame(2));
  cv::imwrite((dir / "1.jpg").string(), Frame(1));
  cv::imwrite((dir / "10.bmp").string(), Frame(10));
  cv::imwrite((dir / "thumb.png").string(), Frame(0));  // not numbered: ignored
  std::ofstream(dir / "000003.txt") << "not an image";
  const auto images = NumberedImages(dir);
  ASSERT_EQ(images.size(), 3u);
  EXPECT_EQ(images[0].first, 1);
  EXPECT_EQ(images[1].first, 2);
  EXPECT_EQ(images[2].first, 10);
  EXPECT_EQ(images[2].second.filename(), "10.bmp");

  cv::imwrite((dir / "0000001.png").string(), Frame(1));
  const std::string error = InputErrorOf([&] { NumberedImages(dir); });
  EXPECT_NE(error.find(dir.string()), std::string::npos) << error;
  EXPECT_NE(error.find("two images for frame 1"), std::string::npos) << error;
}

TEST(FrameSource, FindsImagesBeforeVideoAndRefusesTwoVideos) {
  const fs::path dir = testing::TempDir();
  EXPECT_FALSE(FindFrameSource(dir, "cam_01").has_value());
  WriteVideo(dir / "cam_01.mkv", cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 3, false);
  std::optional<FrameSource> source = FindFrameSource(dir, "cam_01");
  ASSERT_TRUE(source.has_value());
  EXPECT_TRUE(source->is_video());
  EXPECT_EQ(source->path, dir / "cam_01.mkv");

  fs::create_directories(dir / "cam_01");  // an empty folder does not hide the video
  EXPECT_TRUE(FindFrameSource(dir, "cam_01")->is_video());
  cv::imwrite((dir / "cam_01" / "000000.png").string(), Frame(0));
  source = FindFrameSource(dir, "cam_01");
  ASSERT_TRUE(source.has_value());
  EXPECT_FALSE(source->is_video());
  EXPECT_EQ(source->images.size(), 1u);

  WriteVideo(dir / "cam_02.mkv", cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 3, false);
  WriteVideo(dir / "cam_02.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 3, false);
  const std::string error = InputErrorOf([&] { FindFrameSource(dir, "cam_02"); });
  EXPECT_NE(error.find("cam_02.avi"), std::string::npos) << error;
  EXPECT_NE(error.find("cam_02.mkv"), std::string::npos) << error;
  EXPECT_FALSE(FindFrameSource(dir, "cam_0").has_value());  // a prefix is not a camera

  // One image named after the camera is a take of one frame (a floor view); with a video beside
  // it the camera has two takes.
  cv::imwrite((dir / "cam_03.jpg").string(), Frame(0));
  source = FindFrameSource(dir, "cam_03");
  ASSERT_TRUE(source.has_value());
  EXPECT_FALSE(source->is_video());
  ASSERT_EQ(source->images.size(), 1u);
  EXPECT_EQ(source->images[0], std::make_pair(0, dir / "cam_03.jpg"));
  WriteVideo(dir / "cam_03.mkv", cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 3, false);
  const std::string both = InputErrorOf([&] { FindFrameSource(dir, "cam_03"); });
  EXPECT_NE(both.find("cam_03.mkv"), std::string::npos) << both;
}

TEST(FrameSource, LosslessVideoGivesTheFramesBackExactlyWithStrideAndLimit) {
  const fs::path dir = testing::TempDir();
  for (bool colour : {false, true}) {
    const fs::path video = dir / (colour ? "colour.mkv" : "grey.mkv");
    WriteVideo(video, cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 7, colour);
    const FrameSource source = *FindFrameSource(dir, video.stem().string());
    EXPECT_EQ(FrameSize(source), (std::array<int, 2>{64, 48}));
    std::vector<int> seen;
    const int visited = ForEachFrame(source, [&](int frame, const cv::Mat& grey) {
      EXPECT_EQ(grey.type(), CV_8UC1);
      // BGR -> grey of a grey pixel is the pixel again.
      EXPECT_EQ(cv::norm(grey, Frame(frame), cv::NORM_INF), 0.0) << "frame " << frame;
      seen.push_back(frame);
      return true;
    });
    EXPECT_EQ(visited, 7);
    EXPECT_EQ(seen, (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));
    seen.clear();
    ForEachFrame(
        source, [&](int frame, const cv::Mat&) { return seen.push_back(frame), true; }, 3, 6);
    EXPECT_EQ(seen, (std::vector<int>{0, 3}));
    seen.clear();
    ForEachFrame(source,
                 [&](int frame, const cv::Mat&) { return seen.push_back(frame), frame < 1; });
    EXPECT_EQ(seen, (std::vector<int>{0, 1}));  // the visitor stops it
  }
}

TEST(FrameSource, ImagesWithStrideAndLimit) {
  const fs::path dir = testing::TempDir();
  fs::create_directories(dir / "cam");
  for (int i : {0, 1, 2, 4, 6}) {
    char name[16];
    std::snprintf(name, sizeof(name), "%06d.png", i);
    cv::imwrite((dir / "cam" / name).string(), Frame(i));
  }
  const FrameSource source = *FindFrameSource(dir, "cam");
  std::vector<int> seen;
  ForEachFrame(
      source,
      [&](int frame, const cv::Mat& grey) {
        EXPECT_EQ(cv::norm(grey, Frame(frame), cv::NORM_INF), 0.0);
        return seen.push_back(frame), true;
      },
      2, 6);
  EXPECT_EQ(seen, (std::vector<int>{0, 2, 4}));
}

TEST(FrameSource, BadFilesNameThemselves) {
  const fs::path dir = testing::TempDir();
  std::ofstream(dir / "cam_01.mp4") << "this is not a video";
  const FrameSource video = *FindFrameSource(dir, "cam_01");
  std::string error =
      InputErrorOf([&] { ForEachFrame(video, [](int, const cv::Mat&) { return true; }); });
  EXPECT_NE(error.find("cam_01.mp4"), std::string::npos) << error;
  EXPECT_NE(InputErrorOf([&] { FrameSize(video); }).find("cam_01.mp4"), std::string::npos);

  fs::create_directories(dir / "cam_02");
  std::ofstream(dir / "cam_02" / "000000.png") << "truncated";
  const FrameSource images = *FindFrameSource(dir, "cam_02");
  error = InputErrorOf([&] { ForEachFrame(images, [](int, const cv::Mat&) { return true; }); });
  EXPECT_NE(error.find("000000.png"), std::string::npos) << error;
  EXPECT_NE(InputErrorOf([&] { ReadGreyImage(dir / "missing.png"); }).find("missing.png"),
            std::string::npos);
}

}  // namespace
}  // namespace hamilton
