#include "core/io/grey_png.h"

#include <libdeflate.h>

#include <cstdio>
#include <cstring>
#include <memory>

#include "core/error.h"

namespace hamilton {

namespace {

constexpr std::size_t kMaxDeflateRatio = 1032;
constexpr std::size_t kMaxPixels = std::size_t{1} << 30;  // OpenCV's CV_IO_MAX_IMAGE_PIXELS
constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

std::uint32_t BigEndian32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

// The Paeth predictor of the PNG specification (9.4).
inline int Paeth(int a, int b, int c) {
  const int pa = std::abs(b - c);
  const int pb = std::abs(a - c);
  const int pc = std::abs(a + b - 2 * c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

// Undoes one row's filter (PNG specification 9.2, one byte per pixel): `row` is the filtered
// row, `up` the previous reconstructed row (nullptr for the first row, which filters as if it
// were zeros). Returns false for an unknown filter type.
bool Unfilter(int type, const std::uint8_t* row, const std::uint8_t* up, int width,
              std::uint8_t* out) {
  switch (type) {
    case 0:
      std::memcpy(out, row, width);
      return true;
    case 1: {
      std::uint8_t a = 0;
      for (int x = 0; x < width; ++x) out[x] = a = static_cast<std::uint8_t>(row[x] + a);
      return true;
    }
    case 2:
      if (!up) {
        std::memcpy(out, row, width);
      } else {
        for (int x = 0; x < width; ++x) out[x] = static_cast<std::uint8_t>(row[x] + up[x]);
      }
      return true;
    case 3: {
      unsigned a = 0;
      for (int x = 0; x < width; ++x) {
        const unsigned b = up ? up[x] : 0u;
        out[x] = static_cast<std::uint8_t>(row[x] + ((a + b) >> 1));
        a = out[x];
      }
      return true;
    }
    case 4: {
      if (!up) return Unfilter(1, row, nullptr, width, out);  // Paeth of (a, 0, 0) is a
      int a = 0;
      int c = 0;
      for (int x = 0; x < width; ++x) {
        const int b = up[x];
        out[x] = static_cast<std::uint8_t>(row[x] + Paeth(a, b, c));
        a = out[x];
        c = b;
      }
      return true;
    }
    default:
      return false;
  }
}

void ReadFile(const std::filesystem::path& path, std::vector<std::uint8_t>* bytes) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                       &std::fclose);
  CheckInput(file != nullptr, path.string(), "", "missing or unreadable image");
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  CheckInput(!error, path.string(), "", "missing or unreadable image");
  bytes->resize(size);
  CheckInput(std::fread(bytes->data(), 1, bytes->size(), file.get()) == bytes->size(),
             path.string(), "", "read error");
}

std::string At(std::size_t offset) { return "byte " + std::to_string(offset); }

}  // namespace

GreyPngDecoder::GreyPngDecoder() : inflater_(libdeflate_alloc_decompressor()) {
  if (!inflater_) throw std::bad_alloc();
}

GreyPngDecoder::~GreyPngDecoder() { libdeflate_free_decompressor(inflater_); }

bool GreyPngDecoder::Decode(const std::filesystem::path& path, cv::Mat* image) {
  ReadFile(path, &file_);
  return Decode(file_.data(), file_.size(), path.string(), image);
}

bool GreyPngDecoder::Decode(const std::uint8_t* data, std::size_t size, const std::string& name,
                            cv::Mat* image) {
  CheckInput(size >= 8 && std::memcmp(data, kSignature, 8) == 0, name, At(0),
             "not a PNG file (no PNG signature)");
  int width = 0;
  int height = 0;
  bool seen_header = false;
  bool seen_end = false;
  deflated_.clear();
  std::size_t pos = 8;
  while (pos < size && !seen_end) {
    CheckInput(size - pos >= 12, name, At(pos), "truncated PNG (a chunk's header is cut)");
    const std::uint32_t length = BigEndian32(data + pos);
    CheckInput(length <= size - pos - 12, name, At(pos), "truncated PNG (a chunk is cut)");
    const std::uint8_t* type = data + pos + 4;
    const std::uint8_t* body = data + pos + 8;
    const std::uint32_t crc = BigEndian32(body + length);
    const bool critical = !(type[0] & 0x20);
    if (libdeflate_crc32(0, type, length + 4) != crc) {
      // As libpng: a damaged critical chunk is an error, a damaged ancillary one is dropped.
      CheckInput(!critical, name, At(pos),
                 "PNG chunk " + std::string(reinterpret_cast<const char*>(type), 4) +
                     " fails its CRC check (the file is damaged)");
      pos += 12 + std::size_t{length};
      continue;
    }
    if (std::memcmp(type, "IHDR", 4) == 0) {
      CheckInput(length == 13 && !seen_header, name, At(pos), "bad PNG IHDR chunk");
      const std::uint32_t w = BigEndian32(body);
      const std::uint32_t h = BigEndian32(body + 4);
      CheckInput(w > 0 && h > 0 && w < (1u << 31) && h < (1u << 31), name, At(pos),
                 "PNG image size out of range (the standard allows 1 to 2^31 - 1)");
      width = static_cast<int>(w);
      height = static_cast<int>(h);
      const int depth = body[8];
      const int colour = body[9];
      const int interlace = body[12];
      if (depth != 8 || colour != 0 || interlace != 0) return false;  // cv::imread's job
      CheckInput(body[10] == 0 && body[11] == 0, name, At(pos),
                 "unknown PNG compression or filter method");
      seen_header = true;
    } else if (std::memcmp(type, "IDAT", 4) == 0) {
      CheckInput(seen_header, name, At(pos), "PNG image data before the IHDR chunk");
      deflated_.insert(deflated_.end(), body, body + length);
    } else if (std::memcmp(type, "IEND", 4) == 0) {
      seen_end = true;
    } else if (critical) {
      return false;  // an unknown critical chunk (or PLTE): cv::imread decides
    }
    // Ancillary chunks (gAMA, tRNS, text, ...) change nothing cv::imread gives for 8-bit grey.
    pos += 12 + std::size_t{length};
  }
  CheckInput(seen_header, name, At(8), "PNG file without an IHDR chunk");
  CheckInput(!deflated_.empty(), name, At(pos), "PNG file without image data (no IDAT chunk)");
  const std::size_t stride = static_cast<std::size_t>(width) + 1;
  const std::size_t rows_bytes = stride * static_cast<std::size_t>(height);
  // Deflate expands at most 1032:1, so image data too short for the rows is damaged or cut; and
  // above OpenCV's own limit (2^30 pixels) the file is not a capture frame: either way cv::imread
  // decides, without this decoder allocating what the header claims.
  if (rows_bytes / kMaxDeflateRatio > deflated_.size() + 1 ||
      static_cast<std::size_t>(width) * static_cast<std::size_t>(height) > kMaxPixels)
    return false;
  filtered_.resize(rows_bytes);
  std::size_t inflated = 0;
  const libdeflate_result result = libdeflate_zlib_decompress(
      inflater_, deflated_.data(), deflated_.size(), filtered_.data(), filtered_.size(), &inflated);
  // A stream that inflates short, long or not at all: libpng's tolerance of such files (extra
  // data, early ends) is cv::imread's to apply, so it gets the file.
  if (result != LIBDEFLATE_SUCCESS || inflated != filtered_.size()) return false;
  cv::Mat out(height, width, CV_8UC1);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = filtered_.data() + stride * y;
    if (!Unfilter(row[0], row + 1, y > 0 ? out.ptr<std::uint8_t>(y - 1) : nullptr, width,
                  out.ptr<std::uint8_t>(y)))
      return false;  // an unknown filter type: cv::imread decides
  }
  *image = out;
  return true;
}

}  // namespace hamilton
