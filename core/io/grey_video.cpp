#include "core/io/grey_video.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/display.h>
#include <libavutil/log.h>
}

namespace hamilton {

namespace {

// True when the stream carries a display matrix that turns its pictures (phone videos):
// cv::VideoCapture applies it, so such a stream stays with it.
bool IsRotated(const AVStream* stream) {
  const std::uint8_t* matrix = av_stream_get_side_data(stream, AV_PKT_DATA_DISPLAYMATRIX, nullptr);
  if (!matrix) return false;
  const double angle = av_display_rotation_get(reinterpret_cast<const std::int32_t*>(matrix));
  return angle == angle && angle != 0.0;  // a NaN angle (a degenerate matrix) counts as none
}

// Library code prints nothing: FFmpeg's own messages (a damaged file's "EBML header parsing
// failed") are silenced before every open, since OpenCV resets FFmpeg's log level each time it
// opens a file of its own; what is wrong with a file reaches the user as the InputError of
// cv::VideoCapture's path, which a refused file falls back to.
void SilenceFfmpeg() { av_log_set_level(AV_LOG_QUIET); }

}  // namespace

std::unique_ptr<GreyVideoReader> GreyVideoReader::Open(const std::filesystem::path& path,
                                                       int decoder_threads) {
  SilenceFfmpeg();
  std::unique_ptr<GreyVideoReader> reader(new GreyVideoReader());
  if (avformat_open_input(&reader->format_, path.c_str(), nullptr, nullptr) < 0) return nullptr;
  if (avformat_find_stream_info(reader->format_, nullptr) < 0) return nullptr;
  reader->stream_ = av_find_best_stream(reader->format_, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (reader->stream_ < 0) return nullptr;
  const AVStream* stream = reader->format_->streams[reader->stream_];
  if (IsRotated(stream)) return nullptr;
  const AVCodec* codec = avcodec_find_decoder(stream->codecpar->codec_id);
  if (!codec) return nullptr;
  reader->codec_ = avcodec_alloc_context3(codec);
  if (!reader->codec_ || avcodec_parameters_to_context(reader->codec_, stream->codecpar) < 0)
    return nullptr;
  reader->codec_->thread_count = decoder_threads;
  if (avcodec_open2(reader->codec_, codec, nullptr) < 0) return nullptr;
  if (reader->codec_->pix_fmt != AV_PIX_FMT_GRAY8) return nullptr;
  reader->packet_ = av_packet_alloc();
  reader->frame_ = av_frame_alloc();
  if (!reader->packet_ || !reader->frame_) return nullptr;
  return reader;
}

GreyVideoReader::~GreyVideoReader() {
  av_frame_free(&frame_);
  av_packet_free(&packet_);
  avcodec_free_context(&codec_);
  avformat_close_input(&format_);
}

int GreyVideoReader::width() const { return codec_->width; }
int GreyVideoReader::height() const { return codec_->height; }

// Feeds packets until the decoder gives a frame; false at the end.
bool GreyVideoReader::ReceiveFrame() {
  while (!ended_) {
    const int received = avcodec_receive_frame(codec_, frame_);
    if (received == 0) return true;
    if (received != AVERROR(EAGAIN) || flushing_) {
      ended_ = true;
      break;
    }
    for (;;) {
      if (av_read_frame(format_, packet_) < 0) {
        flushing_ = true;
        avcodec_send_packet(codec_, nullptr);  // drain what the decoder holds
        break;
      }
      const bool ours = packet_->stream_index == stream_;
      const int sent = ours ? avcodec_send_packet(codec_, packet_) : 0;
      av_packet_unref(packet_);
      if (sent < 0 && sent != AVERROR(EAGAIN)) {
        ended_ = true;
        return false;
      }
      if (ours) break;
    }
  }
  return false;
}

bool GreyVideoReader::Read(cv::Mat* frame) {
  if (!ReceiveFrame()) return false;
  if (frame_->format != AV_PIX_FMT_GRAY8 || frame_->width <= 0 || frame_->height <= 0) {
    ended_ = true;  // a stream that changes format midway: stop as at a damaged packet
    return false;
  }
  *frame = cv::Mat(frame_->height, frame_->width, CV_8UC1, frame_->data[0],
                   static_cast<size_t>(frame_->linesize[0]));
  return true;
}

}  // namespace hamilton
