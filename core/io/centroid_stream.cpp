#include "core/io/centroid_stream.h"

#include <algorithm>

#include "core/error.h"
#include "core/io/csv.h"

namespace hamilton {

CentroidStreamReader::CentroidStreamReader(const std::filesystem::path& path, int num_frames,
                                           size_t block_bytes)
    : path_(path.string()),
      in_(path, std::ios::binary),
      num_frames_(num_frames),
      block_bytes_(block_bytes) {
  CheckArgument(num_frames >= 0 && block_bytes > 0,
                "CentroidStreamReader: need num_frames >= 0 and block_bytes > 0");
  if (!in_ || std::filesystem::is_directory(path))
    throw InputError(path_, "", "cannot open the file");
  std::string header;
  std::getline(in_, header);
  csv::CsvReader reader(path_, header);
  columns_ = reader.ReadHeader({"frame", "x", "y", "radius"}, /*optional_last=*/true);
  lines_before_ = 1;
  eof_ = !in_;
}

void CentroidStreamReader::ReadBlock() {
  std::string text = std::move(pending_);
  pending_.clear();
  const size_t start = text.size();
  text.resize(start + block_bytes_);
  in_.read(text.data() + start, static_cast<std::streamsize>(block_bytes_));
  text.resize(start + static_cast<size_t>(in_.gcount()));
  eof_ = !in_;
  if (!eof_) {  // keep the cut line for the next block
    const size_t end = text.rfind('\n');
    pending_ = end == std::string::npos ? std::move(text) : text.substr(end + 1);
    if (end == std::string::npos) return;
    text.resize(end + 1);
  }
  csv::CsvReader reader(path_, text, lines_before_);
  const long long max_frame = num_frames_ > 0 ? num_frames_ - 1LL : 10000000LL;
  while (reader.Next()) {
    reader.ExpectFields(columns_);
    const int frame = static_cast<int>(reader.Int(0, "frame", 0, max_frame));
    if (frame < last_frame_)
      reader.Fail("frame " + std::to_string(frame) + " after frame " + std::to_string(last_frame_) +
                  ": rows must come sorted by frame");
    Centroid centroid;
    centroid.pixel.x() = reader.Double(1, "x");
    centroid.pixel.y() = reader.Double(2, "y");
    if (columns_ == 4 && !reader.field(3).empty()) {
      centroid.radius = reader.Double(3, "radius");
      if (centroid.radius < 0.0)
        reader.Fail("radius must not be negative (leave it empty instead)");
    }
    last_frame_ = frame;
    if (frame < buffer_first_) continue;  // a frame no range asks for any more
    const size_t at = static_cast<size_t>(frame - buffer_first_);
    if (buffer_.size() <= at) buffer_.resize(at + 1);
    buffer_[at].push_back(centroid);
  }
  lines_before_ += static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

void CentroidStreamReader::Forget(int before_frame) {
  while (buffer_first_ < before_frame) {
    if (!buffer_.empty()) buffer_.pop_front();
    ++buffer_first_;
  }
}

CameraCentroids CentroidStreamReader::Read(int first_frame, int count, int keep_from) {
  CheckArgument(first_frame >= buffer_first_ && count >= 0,
                "CentroidStreamReader: ranges must not go back");
  const int end = first_frame + count;
  if (keep_from < 0) keep_from = first_frame;
  CheckArgument(keep_from >= first_frame, "CentroidStreamReader: keep_from before the range");
  Forget(first_frame);
  while (!at_end() && last_frame_ < end) ReadBlock();
  CameraCentroids out;
  out.frames.resize(static_cast<size_t>(count));
  const int handed = std::min(keep_from, end) - first_frame;  // frames no later call asks for
  for (int f = 0; f < count && static_cast<size_t>(f) < buffer_.size(); ++f)
    out.frames[f] = f < handed ? std::move(buffer_[f]) : buffer_[f];
  Forget(std::min(keep_from, end));
  return out;
}

void CentroidStreamReader::ReadToEnd(int keep_from) {
  CheckArgument(keep_from >= buffer_first_, "CentroidStreamReader: ranges must not go back");
  while (!at_end()) {
    Forget(std::max(keep_from, buffer_first_));
    ReadBlock();
  }
}

void AppendCentroidRows(int first_frame, const CameraCentroids& centroids, std::string* buffer,
                        std::ostream& out) {
  for (size_t f = 0; f < centroids.frames.size(); ++f) {
    for (const Centroid& c : centroids.frames[f]) {
      csv::AppendInt(*buffer, first_frame + static_cast<long long>(f));
      *buffer += ',';
      csv::AppendDouble(*buffer, c.pixel.x());
      *buffer += ',';
      csv::AppendDouble(*buffer, c.pixel.y());
      *buffer += ',';
      if (c.radius >= 0.0) csv::AppendDouble(*buffer, c.radius);
      *buffer += '\n';
    }
    if (buffer->size() > (1 << 20)) {
      out << *buffer;
      buffer->clear();
    }
  }
}

CentroidStreamWriter::CentroidStreamWriter(const std::filesystem::path& path) : file_(path) {
  buffer_ = "frame,x,y,radius\n";
}

void CentroidStreamWriter::Append(int first_frame, const CameraCentroids& centroids) {
  CheckArgument(first_frame >= next_frame_, "CentroidStreamWriter: frames must not go back");
  AppendCentroidRows(first_frame, centroids, &buffer_, file_.stream());
  next_frame_ = first_frame + static_cast<int>(centroids.frames.size());
}

void CentroidStreamWriter::Finish() {
  file_.stream() << buffer_;
  buffer_.clear();
  file_.Commit();
}

}  // namespace hamilton
