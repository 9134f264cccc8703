#include "report/track_codec.h"

#include <zlib.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hamilton::report {

namespace {

void PutVarint(uint64_t value, std::vector<uint8_t>* out) {
  while (value >= 0x80) {
    out->push_back(static_cast<uint8_t>(value | 0x80));
    value >>= 7;
  }
  out->push_back(static_cast<uint8_t>(value));
}

uint64_t ZigZag(int64_t v) {
  return (static_cast<uint64_t>(v) << 1) ^ static_cast<uint64_t>(v >> 63);
}
int64_t UnZigZag(uint64_t u) { return static_cast<int64_t>(u >> 1) ^ -static_cast<int64_t>(u & 1); }

class VarintReader {
 public:
  explicit VarintReader(std::span<const uint8_t> bytes) : bytes_(bytes) {}
  uint64_t Next() {
    uint64_t value = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      if (position_ >= bytes_.size()) throw std::runtime_error("track stream ends early");
      const uint8_t byte = bytes_[position_++];
      value |= static_cast<uint64_t>(byte & 0x7f) << shift;
      if (!(byte & 0x80)) return value;
    }
    throw std::runtime_error("track stream: varint too long");
  }
  bool AtEnd() const { return position_ == bytes_.size(); }

 private:
  std::span<const uint8_t> bytes_;
  size_t position_ = 0;
};

uint64_t SampleCode(float position_x, const float* residual, double residual_step_mm) {
  if (!residual) return std::isfinite(position_x) ? 1 : 0;
  if (*residual < 0.0f || !std::isfinite(position_x)) return 0;
  if (*residual == 0.0f) return 1;
  return 2 + static_cast<uint64_t>(std::floor(*residual / residual_step_mm));
}

std::vector<uint8_t> Deflate(const std::vector<uint8_t>& raw, int level) {
  uLongf size = compressBound(raw.size());
  std::vector<uint8_t> out(size);
  if (compress2(out.data(), &size, raw.data(), raw.size(), level) != Z_OK)
    throw std::runtime_error("zlib compress2 failed");
  out.resize(size);
  return out;
}

std::vector<uint8_t> Inflate(std::span<const uint8_t> encoded) {
  std::vector<uint8_t> out;
  z_stream stream{};
  if (inflateInit(&stream) != Z_OK) throw std::runtime_error("zlib inflateInit failed");
  stream.next_in = const_cast<Bytef*>(encoded.data());
  stream.avail_in = static_cast<uInt>(encoded.size());
  int status = Z_OK;
  while (status == Z_OK) {
    out.resize(out.size() + (1 << 20));
    stream.next_out = out.data() + stream.total_out;
    stream.avail_out = static_cast<uInt>(out.size() - stream.total_out);
    status = inflate(&stream, Z_NO_FLUSH);
  }
  out.resize(stream.total_out);
  inflateEnd(&stream);
  if (status != Z_STREAM_END) throw std::runtime_error("track stream: bad zlib data");
  return out;
}

}  // namespace

std::string TrackCodecOptions::Check() const {
  if (!(step_m > 0.0)) return "step_m must be > 0";
  if (!(residual_step_mm > 0.0)) return "residual_step_mm must be > 0";
  if (zlib_level < 1 || zlib_level > 9) return "zlib_level must be in 1..9";
  return "";
}

std::vector<uint8_t> EncodeTracks(std::span<const float> positions,
                                  std::span<const float> residuals_mm, int frames, int points,
                                  const TrackCodecOptions& options, int64_t* checksum) {
  const size_t samples = static_cast<size_t>(frames) * points;
  if (positions.size() != 3 * samples || (!residuals_mm.empty() && residuals_mm.size() != samples))
    throw std::invalid_argument("EncodeTracks: arrays do not match frames x points");
  std::vector<uint8_t> raw;
  raw.reserve(samples * 4);
  std::vector<uint8_t> present(samples);  // point-major
  int64_t sum = 0;
  for (int p = 0; p < points; ++p)
    for (int f = 0; f < frames; ++f) {
      const size_t i = static_cast<size_t>(f) * points + p;
      const uint64_t code =
          SampleCode(positions[3 * i], residuals_mm.empty() ? nullptr : &residuals_mm[i],
                     options.residual_step_mm);
      present[static_cast<size_t>(p) * frames + f] = code != 0;
      PutVarint(code, &raw);
    }
  for (int p = 0; p < points; ++p)
    for (int k = 0; k < 3; ++k) {
      int64_t previous = 0;
      for (int f = 0; f < frames; ++f) {
        if (!present[static_cast<size_t>(p) * frames + f]) continue;
        const size_t i = static_cast<size_t>(f) * points + p;
        const int64_t q = std::llround(positions[3 * i + k] / options.step_m);
        PutVarint(ZigZag(q - previous), &raw);
        previous = q;
        sum += q;
      }
    }
  if (checksum) *checksum = sum;
  return Deflate(raw, options.zlib_level);
}

void DecodeTracks(std::span<const uint8_t> encoded, int frames, int points, bool with_residuals,
                  const TrackCodecOptions& options, std::vector<float>* positions,
                  std::vector<float>* residuals_mm) {
  const std::vector<uint8_t> raw = Inflate(encoded);
  VarintReader reader(raw);
  const size_t samples = static_cast<size_t>(frames) * points;
  positions->assign(3 * samples, std::numeric_limits<float>::quiet_NaN());
  residuals_mm->assign(with_residuals ? samples : 0, -1.0f);
  std::vector<uint8_t> present(samples);
  for (int p = 0; p < points; ++p)
    for (int f = 0; f < frames; ++f) {
      const uint64_t code = reader.Next();
      present[static_cast<size_t>(p) * frames + f] = code != 0;
      if (with_residuals && code > 0)
        (*residuals_mm)[static_cast<size_t>(f) * points + p] =
            code == 1 ? 0.0f : static_cast<float>((code - 2 + 0.5) * options.residual_step_mm);
    }
  for (int p = 0; p < points; ++p)
    for (int k = 0; k < 3; ++k) {
      int64_t q = 0;
      for (int f = 0; f < frames; ++f) {
        if (!present[static_cast<size_t>(p) * frames + f]) continue;
        q += UnZigZag(reader.Next());
        (*positions)[3 * (static_cast<size_t>(f) * points + p) + k] =
            static_cast<float>(q * options.step_m);
      }
    }
  if (!reader.AtEnd()) throw std::runtime_error("track stream: trailing data");
}

}  // namespace hamilton::report
