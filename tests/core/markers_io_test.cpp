#include "core/io/markers_io.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/c3d.h"
#include "core/io/trc.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

// Bit-for-bit equal trajectories (NaN positions of gaps compare equal).
void ExpectSame(const MarkerTrajectories& a, const MarkerTrajectories& b) {
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.num_frames, b.num_frames);
  EXPECT_EQ(a.first_frame, b.first_frame);
  EXPECT_EQ(a.rate_hz, b.rate_hz);
  ASSERT_EQ(a.residuals.size(), b.residuals.size());
  for (size_t i = 0; i < a.residuals.size(); ++i) {
    EXPECT_TRUE(a.residuals[i] == b.residuals[i] ||
                (std::isnan(a.residuals[i]) && std::isnan(b.residuals[i])))
        << "sample " << i;
  }
  ASSERT_GT(a.num_frames, 0);
  for (int f = 0; f < a.num_frames; ++f)
    for (int m = 0; m < a.num_markers(); ++m)
      for (int k = 0; k < 3; ++k) {
        const double x = a.At(f, m)[k], y = b.At(f, m)[k];
        ASSERT_TRUE(x == y || (std::isnan(x) && std::isnan(y)))
            << "frame " << f << " marker " << m << " axis " << k;
      }
}

TEST(MarkersIo, ReadsC3dByExtension) {
  HAMILTON_REQUIRE_SHARED(path, "c3d/c3d.org/sample01/Eb015pi.c3d");
  const MarkerTrajectories t = ReadMarkerTrajectories(path);
  EXPECT_EQ(t.rate_hz, 50.0);
  EXPECT_NEAR(t.At(0, 0).x(), 0.24858334, 1e-7);
  ExpectSame(t, ReadC3dTrajectories(path));
}

TEST(MarkersIo, ReadsTrcByExtension) {
  HAMILTON_REQUIRE_SHARED(path, "trc/Gait.trc");
  const MarkerTrajectories t = ReadMarkerTrajectories(path);
  EXPECT_EQ(t.num_markers(), 33);
  EXPECT_EQ(t.num_frames, 487);
  EXPECT_DOUBLE_EQ(t.rate_hz, 100.0);
  ExpectSame(t, ReadTrc(path));
  // The extension's letter case does not matter.
  const fs::path upper = testing::TempDir() / "GAIT.TRC";
  fs::copy_file(path, upper);
  ExpectSame(ReadMarkerTrajectories(upper), t);
}

TEST(MarkersIo, OtherExtensionIsAnInputErrorNamingTheFile) {
  for (const char* name : {"markers.csv", "markers", "markers.bvh"}) {
    const fs::path path = testing::TempDir() / name;
    try {
      ReadMarkerTrajectories(path);
      ADD_FAILURE() << name << " was read";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path.string());
      EXPECT_EQ(e.place(), "");
      EXPECT_NE(std::string(e.what()).find("expected .c3d or .trc"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace hamilton
