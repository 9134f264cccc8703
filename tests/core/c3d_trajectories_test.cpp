// MarkerTrajectories <-> C3D: metres in memory, millimetres on disk, residual and camera mask
// conventions, long takes and label continuations.

#include <cmath>
#include <random>

#include "core/error.h"
#include "core/io/c3d.h"
#include "tests/core/trajectories_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

using testing::RandomTrajectories;

void ExpectSameTrajectories(const MarkerTrajectories& a, const MarkerTrajectories& b,
                            float residual_step_m) {
  ASSERT_EQ(a.num_frames, b.num_frames);
  ASSERT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.first_frame, b.first_frame);
  EXPECT_NEAR(a.rate_hz, b.rate_hz, 1e-9);
  for (size_t i = 0; i < a.positions.size(); ++i) {
    ASSERT_EQ(a.residuals[i] >= 0, b.residuals[i] >= 0) << i;
    if (a.residuals[i] < 0) {
      ASSERT_TRUE(b.positions[i].array().isNaN().all()) << i;
      ASSERT_EQ(b.residuals[i], -1.0f);
      continue;
    }
    // Millimetres as floats: 6 m is kept to about 0.5 µm.
    ASSERT_LT((a.positions[i] - b.positions[i]).cwiseAbs().maxCoeff(), 1e-6) << i;
    ASSERT_NEAR(a.residuals[i], b.residuals[i], residual_step_m / 2 * 1.001) << i;
    ASSERT_EQ(a.residuals[i] == 0.0f, b.residuals[i] == 0.0f) << i;  // filled stays filled
    ASSERT_EQ(a.camera_masks[i], b.camera_masks[i]) << i;
  }
}

TEST(C3dTrajectories, RoundTripThroughAFile) {
  const MarkerTrajectories t = RandomTrajectories(12, 300, 7);
  const fs::path path = testing::TempDir() / "markers.c3d";
  WriteC3dTrajectories(path, t);
  const C3dFile file = ReadC3d(path);
  EXPECT_EQ(file.processor, C3dProcessor::kIntel);
  EXPECT_TRUE(file.float_storage());
  EXPECT_EQ(file.PointUnits(), "mm");
  EXPECT_EQ(file.first_frame, 18);  // C3D counts from 1
  EXPECT_TRUE(file.warnings.empty());
  // The largest residual (4 mm) fits the residual byte: |scale| = 4 / 255 mm.
  const float step_m = std::fabs(file.scale) * 1e-3f;
  EXPECT_NEAR(std::fabs(file.scale), 4.0 / 255, 1e-3);
  ExpectSameTrajectories(t, ReadC3dTrajectories(path), step_m);
}

TEST(C3dTrajectories, MillimetresOnDisk) {
  MarkerTrajectories t;
  t.rate_hz = 100.0;
  t.labels = {"LASI"};
  t.Resize(2);
  t.Set(1, 0, Eigen::Vector3d(0.25, -1.5, 0.9), 0.0012f, 0b101);
  const C3dFile file = C3dFromTrajectories(t);
  EXPECT_FALSE(file.Point(0, 0).Valid());
  const C3dPoint& p = file.Point(1, 0);
  EXPECT_FLOAT_EQ(p.x, 250.0f);
  EXPECT_FLOAT_EQ(p.y, -1500.0f);
  EXPECT_FLOAT_EQ(p.z, 900.0f);
  EXPECT_FLOAT_EQ(p.residual, 1.2f);
  EXPECT_EQ(p.camera_mask, 0b101);
  // And the residual word as the standard packs it: mask << 8 | residual / |scale|.
  const C3dFile back = ParseC3d(SerializeC3d(file), "t");
  EXPECT_EQ(back.Point(1, 0).camera_mask, 0b101);
  EXPECT_NEAR(back.Point(1, 0).residual, 1.2f, 0.01f);
  EXPECT_EQ(back.Point(0, 0).residual, -1.0f);
}

TEST(C3dTrajectories, TinyResidualStaysPositive) {
  MarkerTrajectories t;
  t.rate_hz = 100.0;
  t.labels = {"A", "B"};
  t.Resize(1);
  t.Set(0, 0, Eigen::Vector3d(1, 2, 3), 0.0f);   // filled
  t.Set(0, 1, Eigen::Vector3d(1, 2, 3), 1e-7f);  // far below one residual step
  const MarkerTrajectories back =
      C3dToTrajectories(ParseC3d(SerializeC3d(C3dFromTrajectories(t)), "t"));
  EXPECT_EQ(back.residuals[0], 0.0f);
  EXPECT_GT(back.residuals[1], 0.0f);
}

TEST(C3dTrajectories, LongTakeBeyond65535Frames) {
  const int frames = 70001;
  MarkerTrajectories t;
  t.rate_hz = 1000.0;
  t.labels = {"A", "B"};
  t.Resize(frames);
  for (int f = 0; f < frames; ++f) {
    if (f % 1000 == 3) continue;
    t.Set(f, 0, Eigen::Vector3d(f * 1e-5, 0.5, 1.0), 0.001f, 1);
    t.Set(f, 1, Eigen::Vector3d(-0.2, f * 1e-5, 1.0), 0.0f, 2);
  }
  const fs::path path = testing::TempDir() / "long.c3d";
  WriteC3dTrajectories(path, t);
  const C3dFile file = ReadC3d(path);
  EXPECT_EQ(file.num_frames, frames);
  ASSERT_NE(file.Find("TRIAL", "ACTUAL_END_FIELD"), nullptr);
  ASSERT_NE(file.Find("POINT", "FRAMES"), nullptr);
  EXPECT_EQ(file.Find("POINT", "FRAMES")->type, C3dType::kFloat);
  EXPECT_EQ(file.Find("POINT", "FRAMES")->Number(), frames);
  const MarkerTrajectories back = ReadC3dTrajectories(path);
  ExpectSameTrajectories(t, back, std::fabs(file.scale) * 1e-3f);
  EXPECT_NEAR(back.At(frames - 1, 0).x(), (frames - 1) * 1e-5, 1e-7);

  // Writers that let the header's last frame wrap around instead of saturating.
  std::vector<uint8_t> bytes = SerializeC3d(file);
  const uint16_t wrapped = static_cast<uint16_t>(frames & 0xFFFF);
  bytes[8] = static_cast<uint8_t>(wrapped);
  bytes[9] = static_cast<uint8_t>(wrapped >> 8);
  EXPECT_EQ(ParseC3d(bytes, "wrapped").num_frames, frames);

  // Frame numbers past 65535 too (first frame 70000).
  t.first_frame = 69999;
  WriteC3dTrajectories(path, t);
  const MarkerTrajectories shifted = ReadC3dTrajectories(path);
  EXPECT_EQ(shifted.first_frame, 69999);
  EXPECT_EQ(shifted.num_frames, frames);
}

TEST(C3dTrajectories, ManyLabelsUseContinuations) {
  const MarkerTrajectories t = RandomTrajectories(600, 3, 11);
  const C3dFile file = ParseC3d(SerializeC3d(C3dFromTrajectories(t)), "t");
  ASSERT_NE(file.Find("POINT", "LABELS2"), nullptr);
  ASSERT_NE(file.Find("POINT", "LABELS3"), nullptr);
  EXPECT_EQ(file.Find("POINT", "LABELS")->Strings().size(), 255u);
  EXPECT_EQ(file.PointLabels(), t.labels);
  EXPECT_NE(file.Find("POINT", "DESCRIPTIONS3"), nullptr);
  ExpectSameTrajectories(t, C3dToTrajectories(file), std::fabs(file.scale) * 1e-3f);
}

TEST(C3dTrajectories, EmptyTakes) {
  MarkerTrajectories none;
  none.rate_hz = 50.0;
  const MarkerTrajectories back =
      C3dToTrajectories(ParseC3d(SerializeC3d(C3dFromTrajectories(none)), "t"));
  EXPECT_EQ(back.num_frames, 0);
  EXPECT_EQ(back.num_markers(), 0);
  MarkerTrajectories no_frames;
  no_frames.rate_hz = 50.0;
  no_frames.labels = {"A"};
  no_frames.Resize(0);
  EXPECT_EQ(C3dToTrajectories(ParseC3d(SerializeC3d(C3dFromTrajectories(no_frames)), "t")).labels,
            no_frames.labels);
}

TEST(C3dTrajectories, BadTrajectoriesAreRefused) {
  MarkerTrajectories t;
  t.rate_hz = 100.0;
  t.labels = {"A"};
  t.Resize(2);
  t.residuals[0] = 0.001f;  // valid, but its position is NaN
  EXPECT_THROW(C3dFromTrajectories(t), std::invalid_argument);
  t.Resize(2);
  t.positions.pop_back();
  EXPECT_THROW(C3dFromTrajectories(t), std::invalid_argument);
}

TEST(C3dTrajectories, RealFileInMetres) {
  HAMILTON_REQUIRE_SHARED(path, "c3d/c3d.org/sample01/Eb015pi.c3d");
  const MarkerTrajectories t = ReadC3dTrajectories(path);
  EXPECT_EQ(t.rate_hz, 50.0);
  EXPECT_EQ(t.first_frame, 0);
  EXPECT_NEAR(t.At(0, 0).x(), 0.24858334, 1e-7);
  EXPECT_NEAR(t.At(0, 0).y(), 0.22683334, 1e-7);
  EXPECT_NEAR(t.At(0, 0).z(), 0.03741667, 1e-7);
  size_t missing = 0;
  for (size_t i = 0; i < t.residuals.size(); ++i)
    if (t.residuals[i] < 0) {
      ++missing;
      EXPECT_TRUE(std::isnan(t.positions[i].x()));
    }
  EXPECT_GT(missing, 0u);
}

TEST(C3dTrajectories, UnreadableFileNamesItself) {
  const fs::path path = testing::TempDir() / "bad.c3d";
  FILE* f = std::fopen(path.c_str(), "wb");
  std::fputs("not a c3d file", f);
  std::fclose(f);
  try {
    ReadC3dTrajectories(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(e.place(), "byte 0");
  }
  EXPECT_THROW(ReadC3dTrajectories(testing::TempDir() / "absent.c3d"), InputError);
}

}  // namespace
}  // namespace hamilton
