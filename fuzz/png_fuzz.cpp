// libFuzzer target for the grey PNG decoder (core/io/grey_png.h). Only InputError, the documented
// answer to bad input, may escape; anything else (a crash, a sanitizer report, another exception)
// is a finding. Half the inputs have their chunks' CRCs recomputed first, so that mutations of a
// chunk's contents reach the header checks, the inflate and the row filters instead of stopping
// at the CRC check.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <libdeflate.h>

#include "core/error.h"
#include "core/io/grey_png.h"

namespace {

std::uint32_t Read32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

void FixCrcs(std::vector<std::uint8_t>* png) {
  std::size_t pos = 8;
  while (pos + 12 <= png->size()) {
    const std::uint32_t length = Read32(png->data() + pos);
    if (length > png->size() - pos - 12) break;
    const std::uint32_t crc = libdeflate_crc32(0, png->data() + pos + 4, length + 4);
    for (int i = 0; i < 4; ++i)
      (*png)[pos + 8 + length + i] = static_cast<std::uint8_t>(crc >> (24 - 8 * i));
    pos += 12 + std::size_t{length};
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  std::vector<std::uint8_t> png(data + 1, data + size);
  if (data[0] & 1) FixCrcs(&png);
  static hamilton::GreyPngDecoder decoder;
  cv::Mat image;
  try {
    if (decoder.Decode(png.data(), png.size(), "fuzz.png", &image) &&
        (image.type() != CV_8UC1 || image.empty()))
      __builtin_trap();  // a decoded image is 8-bit grey and not empty
  } catch (const hamilton::InputError&) {
  }
  return 0;
}
