#pragma once
// Internals of the C3D reader and writer shared by core/io/c3d_*.cpp: the number codecs of the
// three processor types and bounds-checked reading from a byte buffer. Not a public interface.

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "core/error.h"
#include "core/io/c3d.h"

namespace hamilton::c3d_internal {

inline constexpr size_t kBlockSize = 512;

// Large fresh buffers are written once, front to back: on Linux, ask for transparent huge pages so
// that the first touch costs one page fault per 2 MB rather than per 4 KB (the dominant cost of
// reading a large file, measured on a virtual machine). A hint only; failures are ignored.
inline void AdviseHugePages(const void* data, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr uintptr_t kHuge = 2u << 20;
  if (bytes < 4 * kHuge) return;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

// A DEC F float as 32 bits in IEEE layout (sign, 8-bit exponent biased by 128, 23-bit fraction
// with a hidden 0.1 bit) -> IEEE: the value is the IEEE reading divided by 4.
inline float DecBitsToFloat(uint32_t bits) {
  const uint32_t exponent = (bits >> 23) & 0xFF;
  if (exponent == 0) return 0.0f;  // DEC zero (or the reserved operand)
  if (exponent > 2) return std::bit_cast<float>(bits - (2u << 23));
  return std::bit_cast<float>(bits) / 4.0f;  // becomes an IEEE denormal
}

// IEEE -> DEC F bits (the inverse of DecBitsToFloat); NaN and values beyond DEC's range saturate to
// the largest DEC magnitude, values below its range become 0.
inline uint32_t FloatToDecBits(float value) {
  if (value == 0.0f) return 0;
  const uint32_t sign = std::signbit(value) ? 0x80000000u : 0u;
  if (!std::isfinite(value)) return sign | 0x7FFFFFFFu;
  int e = 0;
  const float m = std::frexp(std::fabs(value), &e);  // m in [0.5, 1)
  const int exponent = e + 128;
  if (exponent <= 0) return 0;
  if (exponent > 255) return sign | 0x7FFFFFFFu;
  const uint32_t fraction = static_cast<uint32_t>(std::ldexp(m * 2.0f - 1.0f, 23)) & 0x7FFFFF;
  return sign | (static_cast<uint32_t>(exponent) << 23) | fraction;
}

inline int16_t DecodeInt16(const uint8_t* p, C3dProcessor processor) {
  const uint16_t u = processor == C3dProcessor::kMips ? static_cast<uint16_t>(p[0] << 8 | p[1])
                                                      : static_cast<uint16_t>(p[1] << 8 | p[0]);
  return static_cast<int16_t>(u);
}

inline float DecodeFloat(const uint8_t* p, C3dProcessor processor) {
  switch (processor) {
    case C3dProcessor::kIntel: {
      const uint32_t bits =
          uint32_t{p[0]} | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24;
      return std::bit_cast<float>(bits);
    }
    case C3dProcessor::kMips: {
      const uint32_t bits =
          uint32_t{p[3]} | uint32_t{p[2]} << 8 | uint32_t{p[1]} << 16 | uint32_t{p[0]} << 24;
      return std::bit_cast<float>(bits);
    }
    case C3dProcessor::kDec: {
      const uint32_t bits =
          uint32_t{p[2]} | uint32_t{p[3]} << 8 | uint32_t{p[0]} << 16 | uint32_t{p[1]} << 24;
      return DecBitsToFloat(bits);
    }
  }
  return 0.0f;
}

inline void EncodeInt16(int16_t value, C3dProcessor processor, uint8_t* p) {
  const auto u = static_cast<uint16_t>(value);
  if (processor == C3dProcessor::kMips) {
    p[0] = static_cast<uint8_t>(u >> 8);
    p[1] = static_cast<uint8_t>(u);
  } else {
    p[0] = static_cast<uint8_t>(u);
    p[1] = static_cast<uint8_t>(u >> 8);
  }
}

inline void EncodeFloat(float value, C3dProcessor processor, uint8_t* p) {
  switch (processor) {
    case C3dProcessor::kIntel: {
      const auto bits = std::bit_cast<uint32_t>(value);
      p[0] = static_cast<uint8_t>(bits);
      p[1] = static_cast<uint8_t>(bits >> 8);
      p[2] = static_cast<uint8_t>(bits >> 16);
      p[3] = static_cast<uint8_t>(bits >> 24);
      return;
    }
    case C3dProcessor::kMips: {
      const auto bits = std::bit_cast<uint32_t>(value);
      p[0] = static_cast<uint8_t>(bits >> 24);
      p[1] = static_cast<uint8_t>(bits >> 16);
      p[2] = static_cast<uint8_t>(bits >> 8);
      p[3] = static_cast<uint8_t>(bits);
      return;
    }
    case C3dProcessor::kDec: {
      const uint32_t bits = FloatToDecBits(value);
      p[0] = static_cast<uint8_t>(bits >> 16);
      p[1] = static_cast<uint8_t>(bits >> 24);
      p[2] = static_cast<uint8_t>(bits);
      p[3] = static_cast<uint8_t>(bits >> 8);
      return;
    }
  }
}

// Bounds-checked reads; every failure is an InputError at the byte where the read started.
class ByteReader {
 public:
  ByteReader(std::span<const uint8_t> bytes, const std::string& name, C3dProcessor processor)
      : bytes_(bytes), name_(name), processor_(processor) {}

  size_t size() const { return bytes_.size(); }
  const std::string& name() const { return name_; }
  C3dProcessor processor() const { return processor_; }
  const uint8_t* data() const { return bytes_.data(); }

  [[noreturn]] void Fail(size_t position, const std::string& what) const {
    throw InputError(name_, "byte " + std::to_string(position), what);
  }
  void Need(size_t position, size_t count, const char* what) const {
    if (position > bytes_.size() || count > bytes_.size() - position)
      Fail(std::min(position, bytes_.size()), std::string("the file ends inside ") + what + " (" +
                                                  std::to_string(bytes_.size()) + " bytes)");
  }
  uint8_t U8(size_t position, const char* what) const {
    Need(position, 1, what);
    return bytes_[position];
  }
  int16_t I16(size_t position, const char* what) const {
    Need(position, 2, what);
    return DecodeInt16(bytes_.data() + position, processor_);
  }
  uint16_t U16(size_t position, const char* what) const {
    return static_cast<uint16_t>(I16(position, what));
  }
  float F32(size_t position, const char* what) const {
    Need(position, 4, what);
    return DecodeFloat(bytes_.data() + position, processor_);
  }

 private:
  std::span<const uint8_t> bytes_;
  const std::string& name_;
  C3dProcessor processor_;
};

// Appends to a byte buffer in the file's processor type.
class ByteWriter {
 public:
  ByteWriter(std::vector<uint8_t>& out, C3dProcessor processor)
      : out_(out), processor_(processor) {}
  void U8(uint8_t v) { out_.push_back(v); }
  void I16(int16_t v) {
    const size_t at = Grow(2);
    EncodeInt16(v, processor_, out_.data() + at);
  }
  void F32(float v) {
    const size_t at = Grow(4);
    EncodeFloat(v, processor_, out_.data() + at);
  }
  void Bytes(const void* p, size_t n) {
    const size_t at = Grow(n);
    if (n) std::memcpy(out_.data() + at, p, n);
  }
  void PadToBlock() { out_.resize((out_.size() + kBlockSize - 1) / kBlockSize * kBlockSize, 0); }
  size_t Grow(size_t n) {
    const size_t at = out_.size();
    out_.resize(at + n);
    return at;
  }

 private:
  std::vector<uint8_t>& out_;
  C3dProcessor processor_;
};

bool EqualsIgnoreCase(std::string_view a, std::string_view b);
std::string Trim(std::string_view s);

// The header (block 1) and the parameter section. ParseHeaderAndParameters fills the header fields,
// processor, events and groups of `file` and returns the header's raw layout values.
struct C3dLayout {
  size_t parameter_offset = 0;      // byte offset of the parameter section
  int header_data_start = 0;        // header word 9 (1-based block)
  int header_points = 0;            // header word 2
  int header_analog_total = 0;      // header word 3: analog samples per point frame, all channels
  int header_analog_per_frame = 0;  // header word 10
  int header_first_frame = 0;       // header word 4
  int header_last_frame = 0;        // header word 5
};
C3dLayout ParseHeaderAndParameters(const ByteReader& reader, C3dFile& file);

// Appends the 512-byte header for a data section starting at `data_start_block` (1-based).
void WriteHeader(const C3dFile& file, int parameter_block, int data_start_block, ByteWriter& out);
// Appends the parameter section (padded to whole blocks), with POINT:DATA_START = data_start_block
// and every other group's DATA_START shifted by `trailing_shift` blocks when it points into the
// trailing data.
void WriteParameters(const C3dFile& file, int data_start_block, int trailing_shift,
                     ByteWriter& out);
// The size in bytes of the parameter section WriteParameters writes (whole blocks).
size_t ParameterSectionSize(const C3dFile& file);

// The frames of `file` (file.num_frames of them, points and analog samples) encoded in its
// processor type and storage into `out` (frame_bytes * num_frames bytes), as SerializeC3d does.
// Throws std::invalid_argument for a value that cannot be stored.
void EncodeFrameData(const C3dFile& file, uint8_t* out);
// The header and the parameter section of a points-only file (no analog, no trailing data) for
// file.num_frames frames. `patchable`: with the frame count always in TRIAL:ACTUAL_*_FIELD and
// POINT:FRAMES (a float) as well as the header, so that the section's size does not depend on the
// count: a streaming writer writes it first and patches it in place at the end
// (core/io/c3d_stream.h). Otherwise SerializeC3d's bytes before the frames.
std::vector<uint8_t> SerializeHeaderAndParameters(const C3dFile& file, bool patchable = true);

// Where a file's frames lie, for a streaming reader.
struct C3dDataLayout {
  size_t data_offset = 0;  // byte offset of the first frame
  size_t frame_bytes = 0;  // bytes a frame (points and analog)
  size_t num_frames = 0;   // whole frames the file holds (as ParseC3d would read)
  bool unsigned_analog = false;
};
// The header and parameters of a file of `file_size` bytes from its first bytes `prefix` (at least
// up to the data), with the counts resolved as ParseC3d resolves them; no samples.
C3dFile ParseC3dMetadata(std::span<const uint8_t> prefix, size_t file_size,
                         const std::string& name_for_errors, C3dDataLayout* layout);
// Decodes the whole frames in `bytes` (they start at frame `first_frame`, 0-based, of the file)
// into chunk->points and chunk->analog (replaced; chunk holds the file's metadata) and sets
// chunk->num_frames. InputError positions are the file's bytes.
void DecodeFrameChunk(std::span<const uint8_t> bytes, const std::string& name_for_errors,
                      const C3dDataLayout& layout, size_t first_frame, C3dFile* chunk);

}  // namespace hamilton::c3d_internal
