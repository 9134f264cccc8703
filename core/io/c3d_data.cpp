// C3D data section (points and analog samples, frame by frame) and the file-level read and write:
// resolving the counts a header and its parameters give, decoding in bulk, encoding.

#include <algorithm>
#include <climits>
#include <cmath>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "core/io/atomic_file.h"
#include "core/io/c3d.h"
#include "core/io/c3d_internal.h"

namespace hamilton {

using c3d_internal::ByteReader;
using c3d_internal::ByteWriter;
using c3d_internal::C3dLayout;
using c3d_internal::kBlockSize;

namespace {

constexpr int kMaxHeaderFrame = 0xFFFF;

struct DataLayout {
  size_t data_offset = 0;  // byte offset of the first frame
  size_t num_frames = 0;
  size_t frame_bytes = 0;
  bool unsigned_analog = false;
  // Where the bytes of a chunk (core/io/c3d_stream.h) start in the file and which frame they
  // start with: for the positions in error messages.
  size_t file_offset = 0;
  size_t first_frame = 0;
};

bool UnsignedAnalog(const C3dFile& file) {
  const C3dParameter* format = file.Find("ANALOG", "FORMAT");
  return format && c3d_internal::EqualsIgnoreCase(format->String(), "UNSIGNED");
}

// A 32-bit frame number stored as two 16-bit words, low word first (TRIAL:ACTUAL_*_FIELD).
bool TwoWordFrame(const C3dParameter* p, long long& frame) {
  if (!p || p->type != C3dType::kInt16 || p->ints.size() < 2) return false;
  frame = static_cast<long long>(static_cast<uint16_t>(p->ints[0])) |
          static_cast<long long>(static_cast<uint16_t>(p->ints[1])) << 16;
  return true;
}

// The frame count and first frame: the header's, unless its 16-bit fields saturated (or a
// parameter counts more than 65535 frames, for writers that let the header wrap around), then
// TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD or POINT:FRAMES (an unsigned int16 or a float).
void ResolveFrames(const C3dLayout& layout, C3dFile& file, long long& frames) {
  file.first_frame = layout.header_first_frame;
  frames = layout.header_last_frame >= layout.header_first_frame
               ? layout.header_last_frame - layout.header_first_frame + 1
               : 0;
  const bool saturated =
      layout.header_last_frame == kMaxHeaderFrame || layout.header_first_frame == kMaxHeaderFrame;
  long long start = 0, end = 0;
  if (TwoWordFrame(file.Find("TRIAL", "ACTUAL_START_FIELD"), start) &&
      TwoWordFrame(file.Find("TRIAL", "ACTUAL_END_FIELD"), end) && start >= 1 && end >= start &&
      end <= INT_MAX && (saturated || end > kMaxHeaderFrame)) {
    file.first_frame = static_cast<int>(start);
    frames = end - start + 1;
    return;
  }
  const C3dParameter* point_frames = file.Find("POINT", "FRAMES");
  if (point_frames && point_frames->type != C3dType::kChar && point_frames->NumElements() >= 1) {
    const double n = point_frames->UnsignedNumber(0);
    if (n >= 0.0 && n <= INT_MAX && n > static_cast<double>(frames) &&
        (saturated || n > kMaxHeaderFrame))
      frames = static_cast<long long>(n);
  }
}

// Which block the data start at: the header's word 9, else POINT:DATA_START (tolerant read of
// writers that leave one of them 0).
size_t ResolveDataOffset(const ByteReader& r, const C3dLayout& layout, C3dFile& file) {
  long long block = layout.header_data_start;
  if (block < 2) {
    const C3dParameter* p = file.Find("POINT", "DATA_START");
    const double parameter =
        p && p->type != C3dType::kChar && p->NumElements() >= 1 ? p->UnsignedNumber(0) : 0.0;
    if (!(parameter >= 2.0 && parameter <= 0xFFFF))
      r.Fail(16, "no data section: header word 9 is " + std::to_string(layout.header_data_start) +
                     " and POINT:DATA_START is absent or below 2");
    file.warnings.push_back("header data start block is " +
                            std::to_string(layout.header_data_start) +
                            "; used POINT:DATA_START = " + std::to_string(int(parameter)));
    block = static_cast<long long>(parameter);
  } else if (const C3dParameter* p = file.Find("POINT", "DATA_START");
             p && p->type == C3dType::kInt16 && p->NumElements() >= 1 &&
             p->UnsignedNumber(0) != block) {
    file.warnings.push_back("POINT:DATA_START = " + std::to_string(int(p->UnsignedNumber(0))) +
                            " disagrees with the header's " + std::to_string(block) +
                            "; used the header");
  }
  return static_cast<size_t>(block - 1) * kBlockSize;
}

// POINT:SCALE (the header's when absent): its sign chooses float or integer storage.
void ResolveScale(const ByteReader& r, C3dFile& file) {
  const C3dParameter* p = file.Find("POINT", "SCALE");
  if (p && p->type == C3dType::kFloat && !p->floats.empty() && std::isfinite(p->floats[0]) &&
      p->floats[0] != 0.0f) {
    if (p->floats[0] != file.scale)
      file.warnings.push_back("header scale " + std::to_string(file.scale) +
                              " disagrees with POINT:SCALE; used POINT:SCALE");
    file.scale = p->floats[0];
  }
  if (!std::isfinite(file.scale)) r.Fail(12, "the point scale factor is not a finite number");
  if (!std::isfinite(file.frame_rate_hz) || file.frame_rate_hz < 0.0f)
    r.Fail(20, "the frame rate is not a finite non-negative number");
}

// `file_size`: the whole file's size, when `r` holds only its first bytes (a streaming read).
DataLayout ResolveLayout(const ByteReader& r, const C3dLayout& layout, C3dFile& file,
                         size_t file_size) {
  ResolveScale(r, file);
  file.num_points = layout.header_points;
  if (const C3dParameter* used = file.Find("POINT", "USED");
      used && used->type == C3dType::kInt16 && !used->ints.empty() &&
      used->UnsignedNumber(0) != file.num_points)
    file.warnings.push_back("POINT:USED = " + std::to_string(int(used->UnsignedNumber(0))) +
                            " disagrees with the header's " + std::to_string(file.num_points) +
                            " points; used the header");
  if (layout.header_analog_total > 0) {
    if (layout.header_analog_per_frame == 0)
      r.Fail(18, "analog samples per frame is 0 but the header counts " +
                     std::to_string(layout.header_analog_total) + " analog values per frame");
    if (layout.header_analog_total % layout.header_analog_per_frame != 0)
      r.Fail(4, std::to_string(layout.header_analog_total) +
                    " analog values per frame is not a multiple of " +
                    std::to_string(layout.header_analog_per_frame) + " samples per frame");
    file.analog_samples_per_frame = layout.header_analog_per_frame;
    file.num_analog_channels = layout.header_analog_total / layout.header_analog_per_frame;
  } else {
    file.analog_samples_per_frame = layout.header_analog_per_frame;
    file.num_analog_channels = 0;
  }
  DataLayout data;
  data.unsigned_analog = UnsignedAnalog(file);
  data.data_offset = ResolveDataOffset(r, layout, file);
  const size_t word = file.float_storage() ? 4 : 2;
  data.frame_bytes = (static_cast<size_t>(file.num_points) * 4 + layout.header_analog_total) * word;
  long long frames = 0;
  ResolveFrames(layout, file, frames);
  if (data.frame_bytes == 0) {
    data.num_frames = static_cast<size_t>(frames);
    return data;
  }
  const size_t available =
      data.data_offset < file_size ? (file_size - data.data_offset) / data.frame_bytes : 0;
  if (static_cast<unsigned long long>(frames) > available) {
    const size_t end = data.data_offset + available * data.frame_bytes;
    if (end != file_size)
      r.Fail(std::min(end, file_size),
             "the file ends inside frame " + std::to_string(available + 1) + " of " +
                 std::to_string(frames) + " (" + std::to_string(data.frame_bytes) +
                 " bytes a frame from byte " + std::to_string(data.data_offset) + ")");
    file.warnings.push_back("the header declares " + std::to_string(frames) +
                            " frames, the file holds " + std::to_string(available) +
                            " whole frames; read those");
    frames = static_cast<long long>(available);
  }
  data.num_frames = static_cast<size_t>(frames);
  return data;
}

// The residual word: < 0 (as a signed 16-bit integer) is a missing sample; otherwise the high byte
// is the camera mask (bits 0..6) and the low byte the residual in units of |scale|. Float files
// store the same integer as a float.
inline void DecodeResidualWord(int word, float abs_scale, C3dPoint& point) {
  if (word < 0 || word > 0x7FFF) {
    point.residual = -1.0f;
    point.camera_mask = 0;
    return;
  }
  point.camera_mask = static_cast<uint8_t>((word >> 8) & 0x7F);
  point.residual = static_cast<float>(word & 0xFF) * abs_scale;
}

template <C3dProcessor kProcessor, bool kFloat>
void DecodeFrames(const ByteReader& r, const DataLayout& layout, C3dFile& file) {
  const size_t num_points = static_cast<size_t>(file.num_points);
  const size_t analog_per_frame =
      static_cast<size_t>(file.num_analog_channels) * file.analog_samples_per_frame;
  const float scale = file.scale;
  const float abs_scale = std::fabs(scale);
  const bool unsigned_analog = layout.unsigned_analog;
  const uint8_t* p = r.data() + layout.data_offset;
  // Appends to reserved vectors: one pass over fresh memory instead of zeroing it first.
  for (size_t f = 0; f < layout.num_frames; ++f) {
    for (size_t m = 0; m < num_points; ++m) {
      C3dPoint point;
      if constexpr (kFloat) {
        point.x = c3d_internal::DecodeFloat(p, kProcessor);
        point.y = c3d_internal::DecodeFloat(p + 4, kProcessor);
        point.z = c3d_internal::DecodeFloat(p + 8, kProcessor);
        const float w = c3d_internal::DecodeFloat(p + 12, kProcessor);
        DecodeResidualWord(w >= 0.0f && w < 32768.0f ? static_cast<int>(w) : -1, abs_scale, point);
        if (point.Valid() &&
            !(std::isfinite(point.x) && std::isfinite(point.y) && std::isfinite(point.z)))
          r.Fail(layout.file_offset + static_cast<size_t>(p - r.data()),
                 "frame " + std::to_string(layout.first_frame + f + 1) + " point " +
                     std::to_string(m + 1) +
                     ": a valid sample with a coordinate that is not a finite number");
        p += 16;
      } else {
        point.x = c3d_internal::DecodeInt16(p, kProcessor) * scale;
        point.y = c3d_internal::DecodeInt16(p + 2, kProcessor) * scale;
        point.z = c3d_internal::DecodeInt16(p + 4, kProcessor) * scale;
        DecodeResidualWord(c3d_internal::DecodeInt16(p + 6, kProcessor), abs_scale, point);
        p += 8;
      }
      file.points.push_back(point);
    }
    for (size_t a = 0; a < analog_per_frame; ++a) {
      if constexpr (kFloat) {
        file.analog.push_back(c3d_internal::DecodeFloat(p, kProcessor));
        p += 4;
      } else {
        const int16_t v = c3d_internal::DecodeInt16(p, kProcessor);
        file.analog.push_back(unsigned_analog ? static_cast<float>(static_cast<uint16_t>(v))
                                              : static_cast<float>(v));
        p += 2;
      }
    }
  }
}

template <C3dProcessor kProcessor>
void DecodeFrames(const ByteReader& r, const DataLayout& layout, C3dFile& file) {
  if (file.float_storage())
    DecodeFrames<kProcessor, true>(r, layout, file);
  else
    DecodeFrames<kProcessor, false>(r, layout, file);
}

void DecodeAllFrames(const ByteReader& r, const DataLayout& layout, C3dFile& file) {
  switch (file.processor) {
    case C3dProcessor::kIntel:
      DecodeFrames<C3dProcessor::kIntel>(r, layout, file);
      break;
    case C3dProcessor::kDec:
      DecodeFrames<C3dProcessor::kDec>(r, layout, file);
      break;
    case C3dProcessor::kMips:
      DecodeFrames<C3dProcessor::kMips>(r, layout, file);
      break;
  }
}

// Keeps the blocks after the data when another group's DATA_START points at them.
void KeepTrailingData(const ByteReader& r, const DataLayout& layout, C3dFile& file) {
  const size_t data_end = layout.data_offset + layout.num_frames * layout.frame_bytes;
  const size_t trailing_offset = (data_end + kBlockSize - 1) / kBlockSize * kBlockSize;
  bool wanted = false;
  for (const C3dGroup& g : file.groups) {
    if (c3d_internal::EqualsIgnoreCase(g.name, "POINT")) continue;
    const C3dParameter* p = g.Find("DATA_START");
    if (!p || p->type != C3dType::kInt16 || p->ints.size() != 1) continue;
    const size_t block = static_cast<uint16_t>(p->ints[0]);
    if (block < 1) continue;
    const size_t offset = (block - 1) * kBlockSize;
    if (offset >= trailing_offset && offset < r.size())
      wanted = true;
    else
      file.warnings.push_back(g.name + ":DATA_START = " + std::to_string(block) +
                              " points outside the blocks after the point data; not kept");
  }
  if (!wanted || trailing_offset >= r.size()) return;
  file.trailing_block = static_cast<int>(trailing_offset / kBlockSize + 1);
  file.trailing_data.assign(r.data() + trailing_offset, r.data() + r.size());
}

}  // namespace

C3dFile ParseC3d(std::span<const uint8_t> bytes, const std::string& name_for_errors) {
  C3dFile file;
  const ByteReader header_reader(bytes, name_for_errors, C3dProcessor::kIntel);
  const C3dLayout layout = c3d_internal::ParseHeaderAndParameters(header_reader, file);
  const ByteReader r(bytes, name_for_errors, file.processor);
  const DataLayout data = ResolveLayout(r, layout, file, bytes.size());
  file.num_frames = static_cast<int>(data.num_frames);
  if (data.frame_bytes > 0) {
    // Sizes are bounded by the file's size (ResolveLayout checked the frames are present).
    file.points.reserve(data.num_frames * static_cast<size_t>(file.num_points));
    c3d_internal::AdviseHugePages(file.points.data(), file.points.capacity() * sizeof(C3dPoint));
    file.analog.reserve(data.num_frames * static_cast<size_t>(file.num_analog_channels) *
                        static_cast<size_t>(file.analog_samples_per_frame));
    c3d_internal::AdviseHugePages(file.analog.data(), file.analog.capacity() * sizeof(float));
    DecodeAllFrames(r, data, file);
  }
  KeepTrailingData(r, data, file);
  return file;
}

namespace c3d_internal {

C3dFile ParseC3dMetadata(std::span<const uint8_t> prefix, size_t file_size,
                         const std::string& name_for_errors, C3dDataLayout* data_layout) {
  C3dFile file;
  const ByteReader header_reader(prefix, name_for_errors, C3dProcessor::kIntel);
  const C3dLayout layout = c3d_internal::ParseHeaderAndParameters(header_reader, file);
  const ByteReader r(prefix, name_for_errors, file.processor);
  const DataLayout data = ResolveLayout(r, layout, file, file_size);
  file.num_frames = static_cast<int>(data.num_frames);
  *data_layout = {data.data_offset, data.frame_bytes, data.num_frames, data.unsigned_analog};
  return file;
}

void DecodeFrameChunk(std::span<const uint8_t> bytes, const std::string& name_for_errors,
                      const C3dDataLayout& layout, size_t first_frame, C3dFile* chunk) {
  DataLayout data;
  data.num_frames = layout.frame_bytes > 0 ? bytes.size() / layout.frame_bytes : 0;
  data.frame_bytes = layout.frame_bytes;
  data.unsigned_analog = layout.unsigned_analog;
  data.file_offset = layout.data_offset + first_frame * layout.frame_bytes;
  data.first_frame = first_frame;
  chunk->points.clear();
  chunk->analog.clear();
  chunk->num_frames = static_cast<int>(data.num_frames);
  const ByteReader r(bytes, name_for_errors, chunk->processor);
  DecodeAllFrames(r, data, *chunk);
}

}  // namespace c3d_internal

C3dFile ReadC3d(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(path.string(), "", "cannot open the file");
  const std::streamoff size = in.tellg();
  if (size < 0) throw InputError(path.string(), "", "cannot read the file");
  // One bulk read into an uninitialised buffer.
  const auto bytes = std::make_unique_for_overwrite<uint8_t[]>(static_cast<size_t>(size));
  c3d_internal::AdviseHugePages(bytes.get(), static_cast<size_t>(size));
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(bytes.get()), size))
    throw InputError(path.string(), "", "cannot read the file");
  return ParseC3d(std::span<const uint8_t>(bytes.get(), static_cast<size_t>(size)), path.string());
}

// ---- Writing ------------------------------------------------------------------------------------

namespace {

int16_t ToInt16(float value, float scale, bool valid, const char* what) {
  const double raw = scale != 0.0f ? std::nearbyint(static_cast<double>(value) / scale) : 0.0;
  if (!(raw >= -32768.0 && raw <= 32767.0)) {
    CheckArgument(
        !valid, std::string("C3D: ") + what + " does not fit a 16-bit integer at this POINT:SCALE");
    return 0;
  }
  return static_cast<int16_t>(raw);
}

// The residual word of a sample (see DecodeResidualWord). A positive residual never rounds to 0,
// which would mean "filled".
int ResidualWord(const C3dPoint& point, float abs_scale) {
  if (!point.Valid()) return -1;
  double steps = abs_scale > 0.0f ? std::nearbyint(point.residual / abs_scale) : 0.0;
  if (point.residual > 0.0f) steps = std::max(steps, 1.0);
  const int residual = static_cast<int>(std::clamp(steps, 0.0, 255.0));
  return (point.camera_mask & 0x7F) << 8 | residual;
}

void CheckCounts(const C3dFile& file) {
  CheckArgument(file.num_frames >= 0 && file.num_points >= 0 && file.num_analog_channels >= 0 &&
                    file.analog_samples_per_frame >= 0,
                "C3D: negative counts");
  CheckArgument(file.num_points <= 0xFFFF, "C3D: more than 65535 points");
  CheckArgument(
      static_cast<long long>(file.num_analog_channels) * file.analog_samples_per_frame <= 0xFFFF,
      "C3D: more than 65535 analog values a frame");
  CheckArgument(file.num_analog_channels == 0 || file.analog_samples_per_frame > 0,
                "C3D: analog channels without samples per frame");
  CheckArgument(file.points.size() == static_cast<size_t>(file.num_frames) * file.num_points,
                "C3D: points.size() must be num_frames * num_points");
  CheckArgument(file.analog.size() == static_cast<size_t>(file.num_frames) *
                                          file.num_analog_channels * file.analog_samples_per_frame,
                "C3D: analog.size() must be num_frames * samples per frame * channels");
  CheckArgument(std::isfinite(file.scale) && std::isfinite(file.frame_rate_hz),
                "C3D: scale and frame rate must be finite");
  CheckArgument(file.first_frame >= 0, "C3D: negative first frame");
}

// Header, parameters and counts that do not fit the header's 16-bit words go to TRIAL and
// POINT:FRAMES as current writers store them (always with long_frames).
C3dFile Metadata(const C3dFile& file, bool long_frames = false) {
  C3dFile meta;
  meta.processor = file.processor;
  meta.scale = file.scale;
  meta.frame_rate_hz = file.frame_rate_hz;
  meta.first_frame = file.first_frame;
  meta.max_interpolation_gap = file.max_interpolation_gap;
  meta.events = file.events;
  meta.groups = file.groups;
  meta.num_frames = file.num_frames;
  meta.num_points = file.num_points;
  meta.num_analog_channels = file.num_analog_channels;
  meta.analog_samples_per_frame = file.analog_samples_per_frame;
  meta.trailing_block = file.trailing_block;
  const long long last = static_cast<long long>(file.first_frame) + file.num_frames - 1;
  if (!long_frames && last < kMaxHeaderFrame && file.first_frame < kMaxHeaderFrame) return meta;
  const auto words = [](long long frame) {
    return std::vector<int16_t>{static_cast<int16_t>(static_cast<uint16_t>(frame & 0xFFFF)),
                                static_cast<int16_t>(static_cast<uint16_t>(frame >> 16))};
  };
  meta.Set("TRIAL", C3dParameter::Int16s("ACTUAL_START_FIELD", words(file.first_frame), {2}));
  meta.Set("TRIAL", C3dParameter::Int16s("ACTUAL_END_FIELD", words(last), {2}));
  if (long_frames || file.num_frames > kMaxHeaderFrame)
    meta.Set("POINT", C3dParameter::Floats("FRAMES", {static_cast<float>(file.num_frames)}));
  else
    meta.Set("POINT",
             C3dParameter::Int16s("FRAMES",
                                  {static_cast<int16_t>(static_cast<uint16_t>(file.num_frames))}));
  return meta;
}

template <C3dProcessor kProcessor, bool kFloat>
void EncodeFrames(const C3dFile& file, uint8_t* p) {
  const size_t num_points = static_cast<size_t>(file.num_points);
  const size_t analog_per_frame =
      static_cast<size_t>(file.num_analog_channels) * file.analog_samples_per_frame;
  const float abs_scale = std::fabs(file.scale);
  const bool unsigned_analog = UnsignedAnalog(file);
  const C3dPoint* point = file.points.data();
  const float* analog = file.analog.data();
  for (int f = 0; f < file.num_frames; ++f) {
    for (size_t m = 0; m < num_points; ++m, ++point) {
      const bool valid = point->Valid();
      if (valid && !(std::isfinite(point->x) && std::isfinite(point->y) && std::isfinite(point->z)))
        throw std::invalid_argument(
            "C3D: a valid point sample with a coordinate that is not finite");
      const int word = ResidualWord(*point, abs_scale);
      if constexpr (kFloat) {
        c3d_internal::EncodeFloat(point->x, kProcessor, p);
        c3d_internal::EncodeFloat(point->y, kProcessor, p + 4);
        c3d_internal::EncodeFloat(point->z, kProcessor, p + 8);
        c3d_internal::EncodeFloat(static_cast<float>(word), kProcessor, p + 12);
        p += 16;
      } else {
        c3d_internal::EncodeInt16(ToInt16(point->x, file.scale, valid, "a coordinate"), kProcessor,
                                  p);
        c3d_internal::EncodeInt16(ToInt16(point->y, file.scale, valid, "a coordinate"), kProcessor,
                                  p + 2);
        c3d_internal::EncodeInt16(ToInt16(point->z, file.scale, valid, "a coordinate"), kProcessor,
                                  p + 4);
        c3d_internal::EncodeInt16(static_cast<int16_t>(word), kProcessor, p + 6);
        p += 8;
      }
    }
    for (size_t a = 0; a < analog_per_frame; ++a, ++analog) {
      if constexpr (kFloat) {
        c3d_internal::EncodeFloat(*analog, kProcessor, p);
        p += 4;
      } else {
        const double lo = unsigned_analog ? 0.0 : -32768.0;
        const double hi = unsigned_analog ? 65535.0 : 32767.0;
        const double v = std::nearbyint(*analog);
        if (!(v >= lo && v <= hi))
          throw std::invalid_argument("C3D: an analog sample does not fit 16 bits");
        c3d_internal::EncodeInt16(
            static_cast<int16_t>(static_cast<uint16_t>(static_cast<int32_t>(v) & 0xFFFF)),
            kProcessor, p);
        p += 2;
      }
    }
  }
}

template <C3dProcessor kProcessor>
void EncodeFrames(const C3dFile& file, uint8_t* p) {
  if (file.float_storage())
    EncodeFrames<kProcessor, true>(file, p);
  else
    EncodeFrames<kProcessor, false>(file, p);
}

}  // namespace

namespace c3d_internal {

void EncodeFrameData(const C3dFile& file, uint8_t* out) {
  switch (file.processor) {
    case C3dProcessor::kIntel:
      EncodeFrames<C3dProcessor::kIntel>(file, out);
      break;
    case C3dProcessor::kDec:
      EncodeFrames<C3dProcessor::kDec>(file, out);
      break;
    case C3dProcessor::kMips:
      EncodeFrames<C3dProcessor::kMips>(file, out);
      break;
  }
}

std::vector<uint8_t> SerializeHeaderAndParameters(const C3dFile& file, bool patchable) {
  CheckArgument(file.trailing_data.empty() && file.num_analog_channels == 0,
                "C3D: a streamed file holds points only");
  const C3dFile meta = Metadata(file, /*long_frames=*/patchable);
  const size_t parameter_bytes = c3d_internal::ParameterSectionSize(meta);
  const int data_start_block = static_cast<int>(2 + parameter_bytes / kBlockSize);
  std::vector<uint8_t> bytes;
  ByteWriter out(bytes, file.processor);
  c3d_internal::WriteHeader(meta, 2, data_start_block, out);
  c3d_internal::WriteParameters(meta, data_start_block, 0, out);
  return bytes;
}

}  // namespace c3d_internal

std::vector<uint8_t> SerializeC3d(const C3dFile& file) {
  CheckCounts(file);
  const C3dFile meta = Metadata(file);
  const size_t parameter_bytes = c3d_internal::ParameterSectionSize(meta);
  const int data_start_block = static_cast<int>(2 + parameter_bytes / kBlockSize);
  const size_t word = file.float_storage() ? 4 : 2;
  const size_t frame_bytes =
      (static_cast<size_t>(file.num_points) * 4 +
       static_cast<size_t>(file.num_analog_channels) * file.analog_samples_per_frame) *
      word;
  const size_t data_bytes = frame_bytes * static_cast<size_t>(file.num_frames);
  const size_t data_blocks = (data_bytes + kBlockSize - 1) / kBlockSize;
  const int trailing_shift =
      file.trailing_data.empty()
          ? 0
          : data_start_block + static_cast<int>(data_blocks) - file.trailing_block;
  std::vector<uint8_t> bytes;
  bytes.reserve(kBlockSize + parameter_bytes + data_blocks * kBlockSize +
                file.trailing_data.size());
  c3d_internal::AdviseHugePages(bytes.data(), bytes.capacity());
  ByteWriter out(bytes, file.processor);
  c3d_internal::WriteHeader(meta, 2, data_start_block, out);
  c3d_internal::WriteParameters(meta, data_start_block, trailing_shift, out);
  const size_t data_offset = out.Grow(data_bytes);  // within the reserved capacity
  uint8_t* data = bytes.data() + data_offset;
  c3d_internal::EncodeFrameData(file, data);
  out.PadToBlock();
  out.Bytes(file.trailing_data.data(), file.trailing_data.size());
  return bytes;
}

void WriteC3d(const std::filesystem::path& path, const C3dFile& file) {
  const std::vector<uint8_t> bytes = SerializeC3d(file);
  WriteFileAtomically(
      path,
      [&](std::ostream& out) {
        out.write(reinterpret_cast<const char*>(bytes.data()),
                  static_cast<std::streamsize>(bytes.size()));
      },
      true);
}

}  // namespace hamilton
