// The 8-bit grey PNG decoder (core/io/grey_png.h) against libpng through cv::imread: the same
// pixels for every row filter, every zlib strategy and level, odd sizes; other pixel formats left
// to cv::imread; damaged files named with the place.

#include "core/io/grey_png.h"

#include <zlib.h>

#include <cstdint>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/error.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

// A grey image with smooth regions, edges and noise (what a row filter has to predict), and
// bright disks as a capture frame has.
cv::Mat Picture(int width, int height, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> noise(0, 12);
  cv::Mat image(height, width, CV_8U);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      int v = (x * 7 + y * 3) % 200 + noise(random);
      if (((x / 9) + (y / 7)) % 5 == 0) v = 255 - v;
      image.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(v);
    }
  return image;
}

void Put32(std::vector<std::uint8_t>* out, std::uint32_t v) {
  for (int shift : {24, 16, 8, 0}) out->push_back(static_cast<std::uint8_t>(v >> shift));
}

void PutChunk(std::vector<std::uint8_t>* out, const char* type,
              const std::vector<std::uint8_t>& body) {
  Put32(out, static_cast<std::uint32_t>(body.size()));
  const std::size_t start = out->size();
  out->insert(out->end(), type, type + 4);
  out->insert(out->end(), body.begin(), body.end());
  Put32(out, static_cast<std::uint32_t>(crc32(0, out->data() + start, out->size() - start)));
}

// Filters row y of `image` with PNG filter `type` (specification 9.2), one byte per pixel.
std::vector<std::uint8_t> FilterRow(const cv::Mat& image, int y, int type) {
  std::vector<std::uint8_t> row{static_cast<std::uint8_t>(type)};
  for (int x = 0; x < image.cols; ++x) {
    const int v = image.at<std::uint8_t>(y, x);
    const int a = x > 0 ? image.at<std::uint8_t>(y, x - 1) : 0;
    const int b = y > 0 ? image.at<std::uint8_t>(y - 1, x) : 0;
    const int c = x > 0 && y > 0 ? image.at<std::uint8_t>(y - 1, x - 1) : 0;
    const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
    const int paeth = pa <= pb && pa <= pc ? a : (pb <= pc ? b : c);
    const int predicted[5] = {0, a, b, (a + b) / 2, paeth};
    row.push_back(static_cast<std::uint8_t>(v - predicted[type]));
  }
  return row;
}

struct PngParts {
  int depth = 8;
  int colour = 0;
  int interlace = 0;
  std::vector<std::uint8_t> extra_chunk_type;  // a chunk of this type before IDAT when non-empty
  int idat_pieces = 1;
};

PngParts Pieces(int n) {
  PngParts parts;
  parts.idat_pieces = n;
  return parts;
}

PngParts Interlaced() {
  PngParts parts;
  parts.interlace = 1;
  return parts;
}

PngParts WithChunk(const char* type) {
  PngParts parts;
  parts.extra_chunk_type.assign(type, type + 4);
  return parts;
}

// A PNG of `image` written here, row y filtered with filters[y % filters.size()], the data split
// over `idat_pieces` IDAT chunks: a file whose every detail the test chooses.
std::vector<std::uint8_t> MakePng(const cv::Mat& image, const std::vector<int>& filters,
                                  const PngParts& parts = {}) {
  std::vector<std::uint8_t> raw;
  for (int y = 0; y < image.rows; ++y) {
    const std::vector<std::uint8_t> row = FilterRow(image, y, filters[y % filters.size()]);
    raw.insert(raw.end(), row.begin(), row.end());
  }
  uLongf size = compressBound(raw.size());
  std::vector<std::uint8_t> deflated(size);
  EXPECT_EQ(compress2(deflated.data(), &size, raw.data(), raw.size(), 6), Z_OK);
  deflated.resize(size);
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> header;
  Put32(&header, static_cast<std::uint32_t>(image.cols));
  Put32(&header, static_cast<std::uint32_t>(image.rows));
  for (int v : {parts.depth, parts.colour, 0, 0, parts.interlace})
    header.push_back(static_cast<std::uint8_t>(v));
  PutChunk(&png, "IHDR", header);
  if (!parts.extra_chunk_type.empty())
    PutChunk(&png, reinterpret_cast<const char*>(parts.extra_chunk_type.data()), {1, 2, 3});
  const std::size_t piece = (deflated.size() + parts.idat_pieces - 1) / parts.idat_pieces;
  for (std::size_t at = 0; at < deflated.size(); at += piece)
    PutChunk(&png, "IDAT",
             std::vector<std::uint8_t>(deflated.begin() + at,
                                       deflated.begin() + std::min(deflated.size(), at + piece)));
  PutChunk(&png, "IEND", {});
  return png;
}

fs::path Save(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  const fs::path path = testing::TempDir() / name;
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  return path;
}

using testing::InputErrorOf;

TEST(GreyPng, EveryRowFilterAsLibpngDecodesIt) {
  const cv::Mat image = Picture(37, 23, 1);
  GreyPngDecoder decoder;
  for (const std::vector<int>& filters :
       {std::vector<int>{0}, {1}, {2}, {3}, {4}, {4, 3, 2, 1, 0}, {3, 4}}) {
    const std::vector<std::uint8_t> png = MakePng(image, filters, Pieces(3));
    const fs::path path = Save(png, "filters.png");
    const cv::Mat reference = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(reference.empty());
    ASSERT_EQ(cv::norm(reference, image, cv::NORM_INF), 0.0);  // the file is right
    cv::Mat decoded;
    ASSERT_TRUE(decoder.Decode(path, &decoded)) << "filter " << filters[0];
    ASSERT_EQ(decoded.type(), CV_8UC1);
    EXPECT_EQ(cv::norm(decoded, reference, cv::NORM_INF), 0.0) << "filter " << filters[0];
  }
}

TEST(GreyPng, WhatOpenCvWritesAtEveryLevelStrategyAndSize) {
  GreyPngDecoder decoder;
  unsigned seed = 2;
  for (const cv::Size size :
       {cv::Size(1, 1), cv::Size(1, 9), cv::Size(9, 1), cv::Size(13, 5), cv::Size(640, 480)}) {
    const cv::Mat image = Picture(size.width, size.height, seed++);
    for (int strategy : {cv::IMWRITE_PNG_STRATEGY_DEFAULT, cv::IMWRITE_PNG_STRATEGY_FILTERED,
                         cv::IMWRITE_PNG_STRATEGY_HUFFMAN_ONLY, cv::IMWRITE_PNG_STRATEGY_RLE,
                         cv::IMWRITE_PNG_STRATEGY_FIXED})
      for (int level : {0, 1, 6, 9}) {
        const fs::path path = testing::TempDir() / "opencv.png";
        ASSERT_TRUE(
            cv::imwrite(path.string(), image,
                        {cv::IMWRITE_PNG_COMPRESSION, level, cv::IMWRITE_PNG_STRATEGY, strategy}));
        cv::Mat decoded;
        ASSERT_TRUE(decoder.Decode(path, &decoded));
        EXPECT_EQ(cv::norm(decoded, cv::imread(path.string(), cv::IMREAD_GRAYSCALE), cv::NORM_INF),
                  0.0)
            << size << " strategy " << strategy << " level " << level;
      }
  }
}

TEST(GreyPng, OtherFormatsAreLeftToImread) {
  GreyPngDecoder decoder;
  const cv::Mat grey = Picture(16, 8, 3);
  cv::Mat colour;
  cv::merge(std::vector<cv::Mat>{grey, 255 - grey, grey / 2}, colour);
  cv::Mat deep;
  grey.convertTo(deep, CV_16U, 257.0);
  for (const auto& [name, image] :
       {std::pair<std::string, cv::Mat>{"colour.png", colour}, {"sixteen.png", deep}}) {
    const fs::path path = testing::TempDir() / name;
    ASSERT_TRUE(cv::imwrite(path.string(), image));
    cv::Mat decoded(1, 1, CV_8U, cv::Scalar(7));
    EXPECT_FALSE(decoder.Decode(path, &decoded)) << name;
    EXPECT_EQ(decoded.at<std::uint8_t>(0, 0), 7) << "untouched";
  }
  // Adam7 and an unknown critical chunk: valid files this decoder does not read.
  cv::Mat decoded;
  EXPECT_FALSE(decoder.Decode(Save(MakePng(grey, {1}, Interlaced()), "adam7.png"), &decoded));
  EXPECT_FALSE(
      decoder.Decode(Save(MakePng(grey, {1}, WithChunk("ZZZZ")), "critical.png"), &decoded));
  // An ancillary chunk changes nothing.
  ASSERT_TRUE(decoder.Decode(Save(MakePng(grey, {2}, WithChunk("tEXt")), "text.png"), &decoded));
  EXPECT_EQ(cv::norm(decoded, grey, cv::NORM_INF), 0.0);
}

TEST(GreyPng, DamagedFilesNameThePlace) {
  GreyPngDecoder decoder;
  const std::vector<std::uint8_t> good = MakePng(Picture(20, 10, 4), {4});
  cv::Mat decoded;

  std::vector<std::uint8_t> damaged = good;
  damaged[damaged.size() - 20] ^= 0x40;  // inside the IDAT data: its CRC fails
  std::string error = InputErrorOf([&] { decoder.Decode(Save(damaged, "crc.png"), &decoded); });
  EXPECT_NE(error.find("crc.png"), std::string::npos) << error;
  EXPECT_NE(error.find("IDAT"), std::string::npos) << error;
  EXPECT_NE(error.find("CRC"), std::string::npos) << error;
  EXPECT_NE(error.find("byte "), std::string::npos) << error;

  const std::vector<std::uint8_t> cut(good.begin(), good.begin() + good.size() / 2);
  error = InputErrorOf([&] { decoder.Decode(Save(cut, "cut.png"), &decoded); });
  EXPECT_NE(error.find("cut.png"), std::string::npos) << error;
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;

  // A header that claims far more rows than the image data can hold (deflate expands at most
  // 1032:1): left to cv::imread, nothing allocated for the claim.
  std::vector<std::uint8_t> claims = good;
  for (int i = 0; i < 8; ++i) claims[16 + i] = i % 4 == 1 ? 0x7f : 0;  // 2^23 x 2^23 pixels
  const std::uint32_t crc = static_cast<std::uint32_t>(crc32(0, claims.data() + 12, 17));
  for (int i = 0; i < 4; ++i) claims[29 + i] = static_cast<std::uint8_t>(crc >> (24 - 8 * i));
  decoded = cv::Mat();
  EXPECT_FALSE(decoder.Decode(Save(claims, "claims.png"), &decoded));
  EXPECT_TRUE(decoded.empty());

  error = InputErrorOf([&] { decoder.Decode(Save({'G', 'I', 'F', '8'}, "gif.png"), &decoded); });
  EXPECT_NE(error.find("not a PNG"), std::string::npos) << error;

  error = InputErrorOf([&] { decoder.Decode(testing::TempDir() / "absent.png", &decoded); });
  EXPECT_NE(error.find("absent.png"), std::string::npos) << error;
}

}  // namespace
}  // namespace hamilton
