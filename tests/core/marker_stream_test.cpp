// MarkerStreamReader: its chunks joined are what ReadMarkerTrajectories (or ReadMarkersOnly) reads
// of the whole file, for a C3D and a TRC; another extension is an InputError.

#include "core/io/marker_stream.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/c3d.h"
#include "core/io/markers_io.h"
#include "core/io/trc.h"
#include "tests/core/trajectories_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

void ExpectStreamReadsAsWhole(const fs::path& path, bool markers_only, int chunk) {
  SCOPED_TRACE(path.string() + (markers_only ? ", markers only" : "") + ", chunks of " +
               std::to_string(chunk));
  const MarkerTrajectories whole =
      markers_only ? ReadMarkersOnly(path) : ReadMarkerTrajectories(path);
  MarkerStreamReader reader(path, markers_only);
  EXPECT_EQ(reader.labels(), whole.labels);
  EXPECT_EQ(reader.rate_hz(), whole.rate_hz);
  testing::ExpectSameTrajectories(testing::ReadInChunks(reader, chunk), whole);
}

TEST(MarkerStream, ReadsAWrittenC3dAndTrcAsTheWholeFileReaders) {
  const fs::path dir = testing::TempDir();
  const MarkerTrajectories t = testing::RandomTrajectories(5, 50, 3);
  WriteC3dTrajectories(dir / "markers.c3d", t);
  TrcWriteOptions exact;
  exact.decimals = -1;
  WriteTrc(dir / "markers.TRC", t, exact);
  for (int chunk : {1, 16, 1000}) {
    ExpectStreamReadsAsWhole(dir / "markers.c3d", false, chunk);
    ExpectStreamReadsAsWhole(dir / "markers.TRC", false, chunk);
  }
  EXPECT_EQ(MarkerStreamReader(dir / "markers.c3d").num_frames(), 50);
  EXPECT_EQ(MarkerStreamReader(dir / "markers.TRC").num_frames(), -1);
}

TEST(MarkerStream, MarkersOnlyLeavesOutAPigC3dsModelOutputs) {
  HAMILTON_REQUIRE_SHARED(path, "c3d/btk-pig/PiG_Motion-FlatFoot-Full.c3d");
  ExpectStreamReadsAsWhole(path, true, 37);
  ExpectStreamReadsAsWhole(path, false, 37);
  EXPECT_LT(MarkerStreamReader(path, true).labels().size(),
            MarkerStreamReader(path, false).labels().size());
}

TEST(MarkerStream, AnotherExtensionIsAnInputError) {
  EXPECT_THROW(MarkerStreamReader(testing::TempDir() / "markers.csv"), InputError);
}

}  // namespace
}  // namespace hamilton
