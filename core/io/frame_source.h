#pragma once
// One camera's take as a sequence of frames, from either of the two ways a session stores it
// (DESIGN.md, "session folder"):
//
//   <folder>/<camera>/NNNNNN.png   numbered images; the number is the frame index (any digit count;
//                                  .png, .jpg, .jpeg, .bmp, .tif, .tiff, .pgm, .ppm, any case)
//   <folder>/<camera>.mkv          one video (.mkv, .mp4, .avi, .mov, ... as LooksLikeVideo); frame
//   i
//                                  is the i-th decoded frame
//
// Frames are synchronised across cameras by index. When both an image folder and a video exist the
// images are used (they are never lossy-recompressed); two files of one camera are refused.
// Frames are handed over as 8-bit single-channel images (colour is converted with OpenCV's BGR
// weights, 16-bit images are scaled by 1/257).

#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

namespace hamilton {

struct FrameSource {
  enum class Kind { kImages, kVideo };
  Kind kind = Kind::kImages;
  std::filesystem::path path;  // the image folder or the video file
  // kImages: (frame index, file), ascending and unique by frame index.
  std::vector<std::pair<int, std::filesystem::path>> images;

  bool is_video() const { return kind == Kind::kVideo; }
};

// True for the file extensions read as videos (.mp4, .mkv, .avi, .mov, .webm, ...), any case.
bool LooksLikeVideo(const std::filesystem::path& path);
// True for the file extensions read as images (.png, .jpg, .jpeg, .bmp, .tif, .tiff, .pgm, .ppm).
bool LooksLikeImage(const std::filesystem::path& path);

// The numbered images of `folder`: files whose stem is all digits and whose extension is an
// image's, by frame index. Throws InputError naming the folder when two files carry the same index
// (000001.png and 1.jpg).
std::vector<std::pair<int, std::filesystem::path>> NumberedImages(
    const std::filesystem::path& folder);

// `folder`/`camera`/ with numbered images, else `folder`/`camera`.<video extension>, else one image
// `folder`/`camera`.<image extension> as frame 0 (a floor view), else nullopt. Throws InputError
// when `camera` has two such files (two videos, a video and an image), naming both.
std::optional<FrameSource> FindFrameSource(const std::filesystem::path& folder,
                                           const std::string& camera);

// A grey 8-bit image of `image` (8- or 16-bit, 1, 3 or 4 channels; BGR order as cv::imread and
// cv::VideoCapture give): a shallow copy when it is one already. Throws std::invalid_argument for
// anything else. Colour uses OpenCV's BGR weights, 16 bits are scaled by 1/257.
cv::Mat ToGrey8(const cv::Mat& image);

// Reads an image file as 8-bit grey (8-bit grey PNGs through core/io/grey_png.h, everything else
// through cv::imread, the same pixels either way); throws InputError naming the file when it
// cannot.
cv::Mat ReadGreyImage(const std::filesystem::path& path);

// The width and height of the source's frames (its first image or decoded video frame). Throws
// InputError naming the file when it cannot be read.
std::array<int, 2> FrameSize(const FrameSource& source);

// How many frames ForEachFrame(source, ..., stride, max_frames) will visit, for progress: exact
// for images; for a video from its header's frame count, which may be approximate (or absent: then
// max_frames, or 0).
int ApproximateFrameCount(const FrameSource& source, int stride = 1, int max_frames = 0);

// Calls visit(frame index, 8-bit grey image) for every `stride`-th frame in order (frame indices
// divisible by `stride`), until `visit` returns false or the frames end; `max_frames` > 0 stops
// before that frame index. The image handed to `visit` is valid during the call only (a video's
// frame is the decoder's buffer). Returns the number of frames visited. Throws InputError naming
// the file for an unreadable image, a video OpenCV cannot open, or a video with no frame at all.
using FrameVisitor = std::function<bool(int frame, const cv::Mat& grey)>;
int ForEachFrame(const FrameSource& source, const FrameVisitor& visit, int stride = 1,
                 int max_frames = 0);

}  // namespace hamilton
