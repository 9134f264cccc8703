#include "core/io/c3d_stream.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/io/c3d_internal.h"

namespace hamilton {

namespace {

constexpr size_t kBlockSize = c3d_internal::kBlockSize;
// The header and the largest parameter section (255 blocks, its size is one byte).
constexpr size_t kMaxMetadataBytes = kBlockSize * 257;

void WriteBytes(std::ostream& out, const std::vector<uint8_t>& bytes) {
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

size_t FrameBytes(const C3dFile& file) { return static_cast<size_t>(file.num_points) * 16; }

// Encodes the frames of `chunk` with residuals in steps of |scale| and writes them to `out`.
void WriteFrames(const MarkerTrajectories& chunk, float scale, std::ostream& out) {
  C3dFile frames = C3dFromTrajectories(chunk);
  frames.scale = scale;  // the residual words in the file's steps
  std::vector<uint8_t> bytes(FrameBytes(frames) * static_cast<size_t>(frames.num_frames));
  c3d_internal::EncodeFrameData(frames, bytes.data());
  WriteBytes(out, bytes);
}

}  // namespace

std::string C3dStreamOptions::Check() const {
  if (!(residual_step_mm > 0.0 && residual_step_mm < 1e6))
    return "residual_step_mm must be positive and below 1e6";
  return "";
}

C3dStreamWriter::C3dStreamWriter(const std::filesystem::path& path,
                                 const std::vector<std::string>& labels, double rate_hz,
                                 int first_frame, const C3dStreamOptions& options)
    : path_(path), file_(path, /*binary=*/true), labels_(labels) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "C3dStreamOptions: " + problem);
  CheckArgument(rate_hz > 0.0, "C3dStreamWriter: rate_hz must be positive");
  MarkerTrajectories empty;
  empty.rate_hz = rate_hz;
  empty.first_frame = first_frame;
  empty.labels = labels;
  meta_ = C3dFromTrajectories(empty);  // the parameters WriteC3dTrajectories writes
  meta_.scale = -static_cast<float>(options.residual_step_mm);
  meta_.Set("POINT", C3dParameter::Floats("SCALE", {meta_.scale}));
  const std::vector<uint8_t> header = c3d_internal::SerializeHeaderAndParameters(meta_);
  header_bytes_ = header.size();
  WriteBytes(file_.stream(), header);
}

void C3dStreamWriter::Append(const MarkerTrajectories& chunk) {
  CheckArgument(!finished_, "C3dStreamWriter: Append after Finish");
  CheckArgument(chunk.labels == labels_, "C3dStreamWriter: the chunk's labels differ");
  WriteFrames(chunk, meta_.scale, file_.stream());
  frames_ += chunk.num_frames;
}

void C3dStreamWriter::Finish() {
  CheckArgument(!finished_, "C3dStreamWriter: Finish twice");
  finished_ = true;
  const size_t data_bytes = FrameBytes(meta_) * static_cast<size_t>(frames_);
  const size_t padding = (kBlockSize - data_bytes % kBlockSize) % kBlockSize;
  WriteBytes(file_.stream(), std::vector<uint8_t>(padding, 0));
  meta_.num_frames = frames_;
  const std::vector<uint8_t> header = c3d_internal::SerializeHeaderAndParameters(meta_);
  CheckArgument(header.size() == header_bytes_, "C3dStreamWriter: the header changed size");
  file_.stream().seekp(0);
  WriteBytes(file_.stream(), header);
  file_.Commit();
}

C3dCountedWriter::C3dCountedWriter(const std::filesystem::path& path, C3dFile metadata)
    : file_(path, /*binary=*/true), meta_(std::move(metadata)), labels_(meta_.PointLabels()) {
  CheckArgument(meta_.points.empty() && meta_.analog.empty(),
                "C3dCountedWriter: the metadata holds samples");
  WriteBytes(file_.stream(), c3d_internal::SerializeHeaderAndParameters(meta_, false));
}

void C3dCountedWriter::Append(const MarkerTrajectories& chunk) {
  CheckArgument(chunk.labels == labels_, "C3dCountedWriter: the chunk's labels differ");
  CheckArgument(chunk.num_frames <= meta_.num_frames - frames_,
                "C3dCountedWriter: more frames than the file's count");
  WriteFrames(chunk, meta_.scale, file_.stream());
  frames_ += chunk.num_frames;
}

void C3dCountedWriter::Finish() {
  CheckArgument(frames_ == meta_.num_frames, "C3dCountedWriter: fewer frames than the count");
  const size_t data_bytes = FrameBytes(meta_) * static_cast<size_t>(frames_);
  WriteBytes(file_.stream(),
             std::vector<uint8_t>((kBlockSize - data_bytes % kBlockSize) % kBlockSize, 0));
  file_.Commit();
}

C3dStreamReader::C3dStreamReader(const std::filesystem::path& path)
    : path_(path), in_(path, std::ios::binary) {
  if (!in_ || std::filesystem::is_directory(path))
    throw InputError(path.string(), "", "cannot open the file");
  const size_t size = std::filesystem::file_size(path);
  std::vector<uint8_t> prefix(std::min(size, kMaxMetadataBytes));
  if (!in_.read(reinterpret_cast<char*>(prefix.data()),
                static_cast<std::streamsize>(prefix.size())))
    throw InputError(path.string(), "", "cannot read the file");
  c3d_internal::C3dDataLayout layout;
  meta_ = c3d_internal::ParseC3dMetadata(prefix, size, path.string(), &layout);
  data_offset_ = layout.data_offset;
  frame_bytes_ = layout.frame_bytes;
  unsigned_analog_ = layout.unsigned_analog;
  C3dToTrajectories(meta_);  // units and labels checked before the first chunk
}

MarkerTrajectories C3dStreamReader::Read(int max_frames) {
  CheckArgument(max_frames > 0, "C3dStreamReader: max_frames must be positive");
  const int frames = std::min(max_frames, meta_.num_frames - next_frame_);
  C3dFile chunk = meta_;
  std::vector<uint8_t> bytes(frame_bytes_ * static_cast<size_t>(std::max(frames, 0)));
  in_.seekg(static_cast<std::streamoff>(data_offset_ + frame_bytes_ * next_frame_));
  if (!in_.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())))
    throw InputError(path_.string(), "frame " + std::to_string(next_frame_ + 1),
                     "cannot read the frames");
  c3d_internal::C3dDataLayout layout{data_offset_, frame_bytes_,
                                     static_cast<size_t>(meta_.num_frames), unsigned_analog_};
  c3d_internal::DecodeFrameChunk(bytes, path_.string(), layout, next_frame_, &chunk);
  MarkerTrajectories out = C3dToTrajectories(chunk);
  out.first_frame = std::max(meta_.first_frame - 1, 0) + next_frame_;
  next_frame_ += std::max(frames, 0);
  return out;
}

}  // namespace hamilton
