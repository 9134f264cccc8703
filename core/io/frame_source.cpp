#include "core/io/frame_source.h"

#include <algorithm>
#include <cctype>
#include <initializer_list>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/error.h"
#include "core/io/grey_png.h"
#include "core/io/grey_video.h"

namespace hamilton {

namespace fs = std::filesystem;

namespace {

constexpr std::initializer_list<const char*> kVideoExtensions = {
    ".mkv",  ".mp4", ".avi",   ".mov",  ".webm", ".m4v",  ".mpg",
    ".mpeg", ".wmv", ".mjpeg", ".mjpg", ".h264", ".h265", ".ts"};
constexpr std::initializer_list<const char*> kImageExtensions = {".png", ".jpg",  ".jpeg", ".bmp",
                                                                 ".tif", ".tiff", ".pgm",  ".ppm"};

bool HasExtension(const fs::path& path, std::initializer_list<const char*> extensions) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return std::find(extensions.begin(), extensions.end(), extension) != extensions.end();
}

bool IsFrameNumber(const std::string& stem) {
  return !stem.empty() && stem.size() <= 9 &&
         stem.find_first_not_of("0123456789") == std::string::npos;
}

// FFmpeg only: it reads every format the project writes or meets, and OpenCV's fallback to
// GStreamer would print its own errors for a file FFmpeg cannot open.
cv::VideoCapture OpenVideo(const fs::path& video) {
  cv::VideoCapture capture(video.string(), cv::CAP_FFMPEG);
  CheckInput(capture.isOpened(), video.string(), "", "cannot open the video");
  return capture;
}

}  // namespace

bool LooksLikeVideo(const fs::path& path) { return HasExtension(path, kVideoExtensions); }

bool LooksLikeImage(const fs::path& path) { return HasExtension(path, kImageExtensions); }

std::vector<std::pair<int, fs::path>> NumberedImages(const fs::path& folder) {
  std::vector<std::pair<int, fs::path>> frames;
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, error)) {
    const fs::path& p = entry.path();
    if (!LooksLikeImage(p) || !IsFrameNumber(p.stem().string())) continue;
    frames.emplace_back(std::stoi(p.stem().string()), p);
  }
  CheckInput(!error, folder.string(), "", "cannot list the folder: " + error.message());
  std::sort(frames.begin(), frames.end());
  for (size_t i = 1; i < frames.size(); ++i)
    CheckInput(frames[i].first != frames[i - 1].first, folder.string(), "",
               "two images for frame " + std::to_string(frames[i].first) + ": " +
                   frames[i - 1].second.filename().string() + " and " +
                   frames[i].second.filename().string());
  return frames;
}

std::optional<FrameSource> FindFrameSource(const fs::path& folder, const std::string& camera) {
  const fs::path images = folder / camera;
  if (fs::is_directory(images)) {
    std::vector<std::pair<int, fs::path>> numbered = NumberedImages(images);
    if (!numbered.empty())
      return FrameSource{FrameSource::Kind::kImages, images, std::move(numbered)};
  }
  // Else one file named after the camera: a video, or a single image as frame 0.
  std::vector<fs::path> files;
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, error))
    if (entry.path().stem() == camera && entry.is_regular_file() &&
        (LooksLikeVideo(entry.path()) || LooksLikeImage(entry.path())))
      files.push_back(entry.path());
  if (files.empty()) return std::nullopt;
  std::sort(files.begin(), files.end());
  if (files.size() > 1)
    throw InputError(files[1].string(), "",
                     "a second take for camera " + camera + " beside " + files[0].string());
  if (LooksLikeVideo(files[0])) return FrameSource{FrameSource::Kind::kVideo, files[0], {}};
  return FrameSource{FrameSource::Kind::kImages, files[0], {{0, files[0]}}};
}

cv::Mat ToGrey8(const cv::Mat& image) {
  CheckArgument(!image.empty(), "ToGrey8: empty image");
  CheckArgument(image.depth() == CV_8U || image.depth() == CV_16U,
                "ToGrey8: needs an 8- or 16-bit image");
  CheckArgument(image.channels() == 1 || image.channels() == 3 || image.channels() == 4,
                "ToGrey8: needs 1, 3 or 4 channels");
  cv::Mat grey = image;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  if (image.channels() == 4) cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  if (grey.depth() == CV_16U) {
    cv::Mat scaled;
    grey.convertTo(scaled, CV_8U, 1.0 / 257.0);
    grey = scaled;
  }
  return grey;
}

cv::Mat ReadGreyImage(const fs::path& path) {
  if (HasExtension(path, {".png"})) {
    thread_local GreyPngDecoder decoder;  // its buffers serve every frame this thread reads
    cv::Mat grey;
    if (decoder.Decode(path, &grey)) return grey;
  }
  cv::Mat image = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  CheckInput(!image.empty(), path.string(), "", "missing or unreadable image");
  return image;
}

std::array<int, 2> FrameSize(const FrameSource& source) {
  if (!source.is_video()) {
    CheckInput(!source.images.empty(), source.path.string(), "", "no numbered images");
    const cv::Mat image = ReadGreyImage(source.images.front().second);
    return {image.cols, image.rows};
  }
  // The first decoded frame, not the header: FFmpeg may turn frames by the container's rotation
  // tag (phone videos), after which the header's width and height are swapped.
  if (std::unique_ptr<GreyVideoReader> reader = GreyVideoReader::Open(source.path)) {
    cv::Mat frame;
    CheckInput(reader->Read(&frame), source.path.string(), "", "the video has no frames");
    return {frame.cols, frame.rows};
  }
  cv::VideoCapture capture = OpenVideo(source.path);
  cv::Mat frame;
  CheckInput(capture.read(frame) && !frame.empty(), source.path.string(), "",
             "the video has no frames");
  return {frame.cols, frame.rows};
}

int ApproximateFrameCount(const FrameSource& source, int stride, int max_frames) {
  CheckArgument(stride >= 1 && max_frames >= 0, "ApproximateFrameCount: bad stride or limit");
  if (!source.is_video()) {
    int n = 0;
    for (const auto& image : source.images)
      n += image.first % stride == 0 && (max_frames == 0 || image.first < max_frames) ? 1 : 0;
    return n;
  }
  cv::VideoCapture capture(source.path.string(), cv::CAP_FFMPEG);
  const double header = capture.isOpened() ? capture.get(cv::CAP_PROP_FRAME_COUNT) : 0.0;
  int frames = header > 0.0 && header < 1e9 ? static_cast<int>(header) : 0;
  if (max_frames > 0) frames = frames > 0 ? std::min(frames, max_frames) : max_frames;
  return (frames + stride - 1) / stride;
}

int ForEachFrame(const FrameSource& source, const FrameVisitor& visit, int stride, int max_frames) {
  CheckArgument(stride >= 1, "ForEachFrame: stride must be at least 1");
  CheckArgument(max_frames >= 0, "ForEachFrame: max_frames must not be negative");
  auto wanted = [&](int frame) {
    return frame % stride == 0 && (max_frames == 0 || frame < max_frames);
  };
  int visited = 0;
  if (!source.is_video()) {
    for (const auto& [frame, path] : source.images) {
      if (max_frames > 0 && frame >= max_frames) break;
      if (!wanted(frame)) continue;
      ++visited;
      if (!visit(frame, ReadGreyImage(path))) break;
    }
    return visited;
  }
  int frame = 0;
  if (std::unique_ptr<GreyVideoReader> reader = GreyVideoReader::Open(source.path)) {
    cv::Mat grey;
    for (; (max_frames == 0 || frame < max_frames) && reader->Read(&grey); ++frame) {
      if (!wanted(frame)) continue;
      ++visited;
      if (!visit(frame, grey)) {
        ++frame;
        break;
      }
    }
  } else {
    cv::VideoCapture capture = OpenVideo(source.path);
    cv::Mat frame_image;
    for (; max_frames == 0 || frame < max_frames; ++frame) {
      if (!wanted(frame)) {
        if (!capture.grab()) break;  // decodes without converting the picture
        continue;
      }
      if (!capture.read(frame_image) || frame_image.empty()) break;
      ++visited;
      if (!visit(frame, ToGrey8(frame_image))) break;
    }
  }
  CheckInput(frame > 0, source.path.string(), "", "the video has no frames");
  return visited;
}

}  // namespace hamilton
