#pragma once
// Reads a greyscale video (FFV1 or any codec whose frames decode as 8-bit grey, the format mocap
// cameras' lossless recordings use) with FFmpeg's libavformat and libavcodec directly, handing
// over the decoded grey plane itself. cv::VideoCapture, which uses the same libraries, converts
// every frame to BGR (swscale) and the caller converts it back to grey: the round trip costs about
// 15 % of an FFV1 frame's decoding and changes no pixel (tested; bench/decode_bench.cpp,
// docs/images.md). Any other stream (colour, 16-bit, a rotation tag) is left to cv::VideoCapture:
// Open returns nullptr.

#include <filesystem>
#include <memory>

#include <opencv2/core.hpp>

struct AVFormatContext;
struct AVCodecContext;
struct AVPacket;
struct AVFrame;

namespace hamilton {

class GreyVideoReader {
 public:
  // The reader of `path`'s best video stream when it decodes to 8-bit grey without rotation, else
  // nullptr (also when FFmpeg cannot open the file: cv::VideoCapture then reports it).
  // `decoder_threads`: FFmpeg's decoding threads for this stream, 0 for FFmpeg's choice.
  static std::unique_ptr<GreyVideoReader> Open(const std::filesystem::path& path,
                                               int decoder_threads = 0);
  ~GreyVideoReader();
  GreyVideoReader(const GreyVideoReader&) = delete;
  GreyVideoReader& operator=(const GreyVideoReader&) = delete;

  // The next frame (a shallow view of the decoder's buffer, valid until the next call): false at
  // the end of the stream or at a packet the decoder refuses, as cv::VideoCapture stops there.
  bool Read(cv::Mat* frame);

  int width() const;
  int height() const;

 private:
  GreyVideoReader() = default;
  bool ReceiveFrame();

  AVFormatContext* format_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVPacket* packet_ = nullptr;
  AVFrame* frame_ = nullptr;
  int stream_ = -1;
  bool flushing_ = false;
  bool ended_ = false;
};

}  // namespace hamilton
