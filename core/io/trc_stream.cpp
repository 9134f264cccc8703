#include "core/io/trc_stream.h"

#include <algorithm>
#include <limits>

#include "core/error.h"
#include "core/io/trc_internal.h"

namespace hamilton {

namespace {

std::string FrameCountField(int frames) {
  std::string text = std::to_string(frames);
  CheckArgument(text.size() <= kTrcFrameCountWidth, "TrcStreamWriter: too many frames");
  text.resize(kTrcFrameCountWidth, ' ');
  return text;
}

// Adds missing samples up to `frames` frames (frame-major: the frames held stay as they are).
void GrowFrames(int frames, MarkerTrajectories& t) {
  const size_t samples = static_cast<size_t>(frames) * t.labels.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  t.positions.resize(samples, Eigen::Vector3d(nan, nan, nan));
  t.residuals.resize(samples, -1.0f);
  t.camera_masks.resize(samples, 0);
  t.num_frames = frames;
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

TrcStreamReader::TrcStreamReader(const std::filesystem::path& path)
    : file_(path.string()), in_(path, std::ios::binary) {
  if (!in_ || std::filesystem::is_directory(path))
    throw InputError(file_, "", "cannot open the file");
  std::vector<std::string> head;
  std::string line;
  while (head.size() < 5 && NextLine(&line)) head.push_back(line);
  const std::vector<std::string_view> views(head.begin(), head.end());
  const trc_internal::TrcHeader header = trc_internal::ParseHeader(views, file_);
  rate_hz_ = header.rate_hz;
  scale_to_m_ = header.scale_to_m;
  labels_ = header.labels;
  has_pending_ = trc_internal::IsDataLine(head[4], 4);
  if (has_pending_) pending_ = head[4];
}

// The next line without its line end (LF or CRLF; a UTF-8 byte-order mark skipped), as
// SplitLines cuts a whole text.
bool TrcStreamReader::NextLine(std::string* line) {
  if (!std::getline(in_, *line)) return false;
  if (next_line_ == 0 && line->rfind("\xEF\xBB\xBF", 0) == 0) line->erase(0, 3);
  if (!line->empty() && line->back() == '\r') line->pop_back();
  ++next_line_;
  return true;
}

MarkerTrajectories TrcStreamReader::Read(int max_frames) {
  CheckArgument(max_frames > 0, "TrcStreamReader: max_frames must be positive");
  MarkerTrajectories out;
  out.rate_hz = rate_hz_;
  out.labels = labels_;
  // The rows are counted only as they are read: the buffer grows by doubling, from at most 1024
  // frames, rather than being sized for max_frames.
  out.Resize(std::min(max_frames, 1024));
  int frames = 0;
  std::string line;
  while (frames < max_frames) {
    size_t index = 4;
    if (has_pending_) {
      line = std::move(pending_);
      has_pending_ = false;
    } else {
      if (!NextLine(&line)) break;
      index = next_line_ - 1;
      if (!trc_internal::IsDataLine(line, index)) continue;
    }
    if (frames == out.num_frames) GrowFrames(std::min(max_frames, 2 * frames), out);
    int frame_number = 0;
    trc_internal::ParseRow(line, index, frames, scale_to_m_, file_, &out, &frame_number);
    // TRC frame numbers count from 1, Hamilton's from 0 (as ReadTrc numbers them).
    if (frames_read_ == 0 && frames == 0) first_frame_ = std::max(frame_number - 1, 0);
    ++frames;
  }
  // The rows read are the first `frames` of the buffer (frame-major samples): keep those.
  const size_t samples = static_cast<size_t>(frames) * labels_.size();
  out.num_frames = frames;
  out.positions.resize(samples);
  out.residuals.resize(samples);
  out.camera_masks.resize(samples);
  out.first_frame = first_frame_ + frames_read_;
  frames_read_ += frames;
  return out;
}

}  // namespace hamilton
