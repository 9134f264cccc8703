#pragma once
// A fast decoder for the PNG frames mocap cameras and `hamilton synth --images` write: 8-bit
// greyscale, not interlaced. Everything else (colour, palette, alpha, 1-, 2-, 4- and 16-bit grey,
// Adam7) is left to cv::imread: Decode returns false and the caller falls back.
//
// Why not libpng or libspng, which Debian offers: both inflate with zlib, and on a rendered
// 1280 x 1024 capture frame (516 KB, mostly the "average" filter) inflating is most of the cost.
// This decoder reads the chunks, checks every chunk's CRC-32 and the zlib stream's Adler-32 as
// libpng does, inflates the image data in one call with libdeflate (about 2.5x faster than zlib
// here) and undoes the five PNG row filters (PNG specification, section 9). The result is
// bit-identical to cv::imread(path, IMREAD_GRAYSCALE) (tested); the speed is in
// bench/decode_bench.cpp and docs/images.md.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

struct libdeflate_decompressor;

namespace hamilton {

class GreyPngDecoder {
 public:
  GreyPngDecoder();
  ~GreyPngDecoder();
  GreyPngDecoder(const GreyPngDecoder&) = delete;
  GreyPngDecoder& operator=(const GreyPngDecoder&) = delete;

  // Decodes `path` into *image (a new 8-bit single-channel matrix) and returns true; returns false,
  // *image untouched, when the file is a PNG this decoder leaves to cv::imread: another pixel
  // format (see above), an unknown critical chunk, or image data that does not inflate exactly to
  // the rows (libpng tolerates some such files). Throws InputError naming the file and the byte
  // offset for a file that is not a PNG, is truncated in its chunks, or has a critical chunk
  // that fails its CRC (as libpng refuses it).
  bool Decode(const std::filesystem::path& path, cv::Mat* image);

  // The same for a PNG already in memory; `name` is the file named in errors.
  bool Decode(const std::uint8_t* data, std::size_t size, const std::string& name, cv::Mat* image);

 private:
  libdeflate_decompressor* inflater_;
  std::vector<std::uint8_t> file_;      // the file's bytes
  std::vector<std::uint8_t> deflated_;  // the IDAT chunks' data, concatenated
  std::vector<std::uint8_t> filtered_;  // the inflated rows, each led by its filter byte
};

}  // namespace hamilton
