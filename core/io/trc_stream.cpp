#include "core/io/trc_stream.h"

#include "core/error.h"

namespace hamilton {

namespace {

std::string FrameCountField(int frames) {
  std::string text = std::to_string(frames);
  CheckArgument(text.size() <= kTrcFrameCountWidth, "TrcStreamWriter: too many frames");
  text.resize(kTrcFrameCountWidth, ' ');
  return text;
}

}  // namespace

TrcStreamWriter::TrcStreamWriter(const std::filesystem::path& path,
                                 const std::vector<std::string>& labels, double rate_hz,
                                 int first_frame, const TrcWriteOptions& options)
    : file_(path), options_(options) {
  shape_.rate_hz = rate_hz;
  shape_.first_frame = first_frame;
  shape_.labels = labels;
  if (options_.path_file_name.empty()) options_.path_file_name = path.filename().string();
  AppendTrcRows(shape_, first_frame, options_,
                file_.stream());  // no rows: checks the labels and rate
  header_ = FormatTrcHeader(shape_, FrameCountField(0), options_);
  file_.stream() << header_;
}

void TrcStreamWriter::Append(const MarkerTrajectories& chunk) {
  CheckArgument(!finished_, "TrcStreamWriter: Append after Finish");
  CheckArgument(chunk.labels == shape_.labels, "TrcStreamWriter: the chunk's labels differ");
  CheckArgument(chunk.rate_hz == shape_.rate_hz, "TrcStreamWriter: the chunk's rate differs");
  AppendTrcRows(chunk, shape_.first_frame + frames_, options_, file_.stream());
  frames_ += chunk.num_frames;
}

void TrcStreamWriter::Finish() {
  CheckArgument(!finished_, "TrcStreamWriter: Finish twice");
  finished_ = true;
  const std::string header = FormatTrcHeader(shape_, FrameCountField(frames_), options_);
  CheckArgument(header.size() == header_.size(), "TrcStreamWriter: the header changed size");
  file_.stream().seekp(0);
  file_.stream() << header;
  file_.Commit();
}

}  // namespace hamilton
