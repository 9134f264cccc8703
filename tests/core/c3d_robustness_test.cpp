// The C3D reader on bad input: truncated files, random bytes, hostile counts, NaN. The answer is an
// InputError naming the byte, or a documented tolerant read; never a crash or a huge allocation.

#include <cmath>
#include <cstring>
#include <random>

#include "core/error.h"
#include "core/io/c3d.h"
#include "core/io/c3d_internal.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

std::vector<uint8_t> ReadBytes(const fs::path& path) {
  const C3dFile unused = ReadC3d(path);  // the file itself must be fine
  (void)unused;
  std::vector<uint8_t> bytes(fs::file_size(path));
  FILE* f = std::fopen(path.c_str(), "rb");
  EXPECT_EQ(std::fread(bytes.data(), 1, bytes.size(), f), bytes.size());
  std::fclose(f);
  return bytes;
}

// A small float file made by the writer: 3 markers, 50 frames, some gaps.
std::vector<uint8_t> SmallFile(C3dProcessor processor = C3dProcessor::kIntel) {
  MarkerTrajectories t;
  t.rate_hz = 100.0;
  t.labels = {"A", "B", "C"};
  t.Resize(50);
  for (int f = 0; f < 50; ++f)
    for (int m = 0; m < 3; ++m)
      if ((f + m) % 7 != 0) t.Set(f, m, Eigen::Vector3d(0.1 * f, 0.2 * m, 1.0), 0.0005f, 3);
  C3dFile file = C3dFromTrajectories(t);
  file.processor = processor;
  return SerializeC3d(file);
}

// Parsing either succeeds or throws InputError whose place is "byte N" within the input.
bool ParsesOrInputError(const std::vector<uint8_t>& bytes, C3dFile* out = nullptr) {
  try {
    C3dFile file = ParseC3d(bytes, "test.c3d");
    if (out) *out = std::move(file);
    return true;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test.c3d");
    EXPECT_EQ(e.place().rfind("byte ", 0), 0u) << e.what();
    EXPECT_LE(std::stoull(e.place().substr(5)), bytes.size()) << e.what();
    return false;
  }
}

void CheckTruncations(const std::vector<uint8_t>& bytes, const std::string& what) {
  const C3dFile full = ParseC3d(bytes, what);
  std::vector<size_t> cuts;
  for (size_t cut = 0; cut < std::min<size_t>(bytes.size(), 4096); ++cut) cuts.push_back(cut);
  for (size_t cut = 4096; cut < bytes.size(); cut += 61) cuts.push_back(cut);
  size_t refused = 0;
  for (const size_t cut : cuts) {
    SCOPED_TRACE(what + " cut at " + std::to_string(cut));
    const std::vector<uint8_t> truncated(bytes.begin(), bytes.begin() + static_cast<long>(cut));
    C3dFile file;
    if (!ParsesOrInputError(truncated, &file)) {
      ++refused;
      continue;
    }
    // A tolerant read only drops whole frames at the end (the cut fell on a frame boundary or in
    // the padding after the data), and says so.
    ASSERT_LE(file.num_frames, full.num_frames);
    if (file.num_frames < full.num_frames) {
      EXPECT_FALSE(file.warnings.empty());
    }
    for (size_t i = 0; i < file.points.size(); ++i) {
      ASSERT_EQ(file.points[i].x, full.points[i].x);
      ASSERT_EQ(file.points[i].residual, full.points[i].residual);
    }
  }
  EXPECT_GT(refused, cuts.size() * 9 / 10) << what;
}

TEST(C3dRobustness, TruncatedWrittenFiles) {
  CheckTruncations(SmallFile(C3dProcessor::kIntel), "intel.c3d");
  CheckTruncations(SmallFile(C3dProcessor::kDec), "dec.c3d");
  CheckTruncations(SmallFile(C3dProcessor::kMips), "mips.c3d");
}

TEST(C3dRobustness, TruncatedRealFiles) {
  for (const std::string name : {"c3d.org/sample02/pc_int.c3d", "c3d.org/sample02/Dec_real.c3d",
                                 "c3d.org/sample02/sgi_int.c3d", "ezc3d/FP_Type3.c3d",
                                 "btk-others/mocap36.c3d", "c3d.org/sample13/golfswing.c3d"}) {
    HAMILTON_REQUIRE_SHARED(path, "c3d/" + name);
    CheckTruncations(ReadBytes(path), name);
  }
}

TEST(C3dRobustness, RandomBytes) {
  std::mt19937 rng(1234);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<uint8_t> bytes(
        static_cast<size_t>(std::uniform_int_distribution<int>(0, 3000)(rng)));
    for (uint8_t& b : bytes) b = static_cast<uint8_t>(byte(rng));
    // Most trials look like a C3D header, so that the parser gets past the first checks.
    if (trial % 4 != 0 && bytes.size() > 600) {
      bytes[0] = 2;
      bytes[1] = 0x50;
      bytes[512 + 3] = static_cast<uint8_t>(84 + trial % 3);
    }
    ParsesOrInputError(bytes);
  }
}

TEST(C3dRobustness, MutatedFiles) {
  std::mt19937 rng(99);
  std::vector<std::vector<uint8_t>> seeds = {SmallFile(C3dProcessor::kIntel),
                                             SmallFile(C3dProcessor::kDec)};
  const fs::path eb = testing::SharedData("c3d/c3d.org/sample01/Eb015vi.c3d");
  if (!eb.empty() && fs::exists(eb)) seeds.push_back(ReadBytes(eb));
  for (const std::vector<uint8_t>& seed : seeds) {
    for (int trial = 0; trial < 1500; ++trial) {
      std::vector<uint8_t> bytes = seed;
      const int flips = 1 + trial % 8;
      // Mutate mostly the header and the parameters, where the structure is.
      const size_t span = trial % 2 ? std::min<size_t>(bytes.size(), 3 * 512) : bytes.size();
      for (int k = 0; k < flips; ++k)
        bytes[std::uniform_int_distribution<size_t>(0, span - 1)(rng)] =
            static_cast<uint8_t>(std::uniform_int_distribution<int>(0, 255)(rng));
      C3dFile file;
      if (!ParsesOrInputError(bytes, &file)) continue;
      // What was read is written and read back (or refused by the writer as unstorable).
      try {
        const C3dFile again = ParseC3d(SerializeC3d(file), "again.c3d");
        ASSERT_EQ(again.points.size(), file.points.size());
      } catch (const std::invalid_argument&) {
      }
    }
  }
}

void PutU16(std::vector<uint8_t>& bytes, size_t at, uint16_t v) {
  bytes[at] = static_cast<uint8_t>(v);
  bytes[at + 1] = static_cast<uint8_t>(v >> 8);
}

void PutF32(std::vector<uint8_t>& bytes, size_t at, float v) {
  c3d_internal::EncodeFloat(v, C3dProcessor::kIntel, bytes.data() + at);
}

TEST(C3dRobustness, HostileCountsAreRefusedBeforeAllocating) {
  const std::vector<uint8_t> good = SmallFile();
  {
    std::vector<uint8_t> bytes = good;
    PutU16(bytes, 2, 65535);  // points
    PutU16(bytes, 4, 65535);  // analog values a frame
    PutU16(bytes, 18, 65535);
    PutU16(bytes, 8, 65535);  // last frame
    EXPECT_THROW(ParseC3d(bytes, "t"), InputError);
  }
  {
    // A saturated header: 65535 frames that the file does not hold.
    std::vector<uint8_t> bytes = good;
    PutU16(bytes, 8, 65535);
    EXPECT_THROW(ParseC3d(bytes, "t"), InputError);
  }
  {
    std::vector<uint8_t> bytes = good;
    PutU16(bytes, 4, 10);
    PutU16(bytes, 18, 0);  // analog values but no samples per frame
    EXPECT_THROW(ParseC3d(bytes, "t"), InputError);
  }
  {
    std::vector<uint8_t> bytes = good;
    bytes[512 + 3] = 83;  // no such processor
    EXPECT_THROW(ParseC3d(bytes, "t"), InputError);
  }
  {
    std::vector<uint8_t> bytes = good;
    bytes[1] = 0x51;
    EXPECT_THROW(ParseC3d(bytes, "t"), InputError);
  }
  {
    std::vector<uint8_t> bytes = good;
    bytes[0] = 200;  // the parameter section beyond the file
    EXPECT_THROW(ParseC3d(bytes, "t"), InputError);
  }
}

TEST(C3dRobustness, HugeParameterDimensionsAreRefused) {
  C3dFile file = ParseC3d(SmallFile(), "t");
  C3dParameter p = C3dParameter::Floats("BIG", {1.0f});
  file.Set("POINT", p);
  std::vector<uint8_t> bytes = SerializeC3d(file);
  // Find the BIG entry and give it 7 dimensions of 255 (255^7 floats).
  const std::string name = "BIG";
  const auto at = std::search(bytes.begin(), bytes.end(), name.begin(), name.end());
  ASSERT_NE(at, bytes.end());
  const size_t body = static_cast<size_t>(at - bytes.begin()) + 3 + 2;
  bytes[body + 1] = 7;
  for (int d = 0; d < 7; ++d) bytes[body + 2 + d] = 255;
  EXPECT_THROW(ParseC3d(bytes, "t"), InputError);
}

TEST(C3dRobustness, NaNIsRefused) {
  const std::vector<uint8_t> good = SmallFile();
  {
    // Header scale and POINT:SCALE both NaN.
    C3dFile file = ParseC3d(good, "t");
    file.Set("POINT", C3dParameter::Floats("SCALE", {std::nanf("")}));
    std::vector<uint8_t> bytes = SerializeC3d(file);
    PutF32(bytes, 12, std::nanf(""));
    EXPECT_THROW(ParseC3d(bytes, "t"), InputError);
  }
  {
    std::vector<uint8_t> bytes = good;
    PutF32(bytes, 20, std::numeric_limits<float>::infinity());  // header rate
    EXPECT_THROW(ParseC3d(bytes, "t"), InputError);
  }
  {
    // A valid sample with a NaN coordinate.
    const C3dFile file = ParseC3d(good, "t");
    std::vector<uint8_t> bytes = good;
    const size_t data = static_cast<size_t>(file.Find("POINT", "DATA_START")->Number() - 1) * 512;
    ASSERT_TRUE(file.points[1].Valid());
    PutF32(bytes, data + 16, std::nanf(""));
    try {
      ParseC3d(bytes, "t");
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.place(), "byte " + std::to_string(data + 16));
    }
  }
}

TEST(C3dRobustness, DecFloats) {
  // DEC 1.0: word 0x4080 (exponent 129, fraction 0), then word 0.
  const uint8_t one[4] = {0x80, 0x40, 0x00, 0x00};
  EXPECT_EQ(c3d_internal::DecodeFloat(one, C3dProcessor::kDec), 1.0f);
  const uint8_t zero[4] = {0, 0, 0, 0};
  EXPECT_EQ(c3d_internal::DecodeFloat(zero, C3dProcessor::kDec), 0.0f);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> value(-1e6f, 1e6f);
  for (int i = 0; i < 100000; ++i) {
    const float v = i < 10 ? std::ldexp(1.0f, i * 20 - 100) : value(rng);
    uint8_t bytes[4];
    c3d_internal::EncodeFloat(v, C3dProcessor::kDec, bytes);
    ASSERT_EQ(c3d_internal::DecodeFloat(bytes, C3dProcessor::kDec), v) << v;
  }
}

}  // namespace
}  // namespace hamilton
