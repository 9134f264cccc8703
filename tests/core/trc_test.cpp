#include "core/io/trc.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

// A small TRC in OpenSim's layout with `units` and `rows` (each "frame\ttime\t...").
std::string SmallTrc(const std::string& units, const std::string& rows,
                     const std::string& names = "Frame#\tTime\tA\t\t\tB\t\t") {
  return "PathFileType\t4\t(X/Y/Z)\tsmall.trc\n"
         "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
         "OrigNumFrames\n"
         "100\t100\t2\t2\t" +
         units + "\t100\t1\t2\n" + names + "\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\n" + rows;
}

// The line an InputError names, or -1.
int ErrorLine(const std::string& text) {
  try {
    ParseTrc(text, "bad.trc");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.trc");
    if (e.place().rfind("line ", 0) == 0) return std::stoi(e.place().substr(5));
    return 0;
  }
  ADD_FAILURE() << "no InputError";
  return -1;
}

int CountValid(const MarkerTrajectories& t) {
  int valid = 0;
  for (int f = 0; f < t.num_frames; ++f)
    for (int m = 0; m < t.num_markers(); ++m) valid += t.Valid(f, m) ? 1 : 0;
  return valid;
}

void ExpectSameTrajectories(const MarkerTrajectories& a, const MarkerTrajectories& b, double tol) {
  ASSERT_EQ(a.labels, b.labels);
  ASSERT_EQ(a.num_frames, b.num_frames);
  EXPECT_EQ(a.first_frame, b.first_frame);
  EXPECT_DOUBLE_EQ(a.rate_hz, b.rate_hz);
  for (int f = 0; f < a.num_frames; ++f) {
    for (int m = 0; m < a.num_markers(); ++m) {
      ASSERT_EQ(a.Valid(f, m), b.Valid(f, m)) << "frame " << f << " marker " << m;
      if (a.Valid(f, m)) {
        ASSERT_LE((a.At(f, m) - b.At(f, m)).cwiseAbs().maxCoeff(), tol)
            << "frame " << f << " marker " << m;
      } else {
        ASSERT_TRUE(b.At(f, m).array().isNaN().all());
      }
    }
  }
}

TEST(Trc, ReadsGaitTrustingTheNamesRowOverNumMarkers) {
  HAMILTON_REQUIRE_SHARED(path, "trc/Gait.trc");
  const MarkerTrajectories t = ReadTrc(path);
  EXPECT_EQ(t.num_markers(), 33);  // the header says 66
  EXPECT_EQ(t.num_frames, 487);
  EXPECT_EQ(t.first_frame, 0);  // frame 1 of the file
  EXPECT_DOUBLE_EQ(t.rate_hz, 100.0);
  EXPECT_EQ(t.labels.front(), "R.Shoulder");
  EXPECT_FALSE(t.Valid(0, 0));  // the first rows are all empty cells
  EXPECT_TRUE(t.At(0, 0).array().isNaN().all());
  // Line 200 is frame 194: R.Shoulder = (1388.38232, 110.73420, 1379.49219) mm.
  ASSERT_TRUE(t.Valid(193, 0));
  EXPECT_MATRIX_NEAR(t.At(193, 0), Eigen::Vector3d(1.38838232, 0.11073420, 1.37949219), 1e-12);
  const double valid_share = CountValid(t) / static_cast<double>(t.num_frames * t.num_markers());
  EXPECT_GT(valid_share, 0.3);
  EXPECT_LT(valid_share, 0.8);
}

TEST(Trc, ReadsRajagopalWithIrregularHeaderWhitespace) {
  HAMILTON_REQUIRE_SHARED(path, "trc/rajagopal_motion_capture_walk.trc");
  const MarkerTrajectories t = ReadTrc(path);
  EXPECT_EQ(t.num_markers(), 41);
  EXPECT_EQ(t.num_frames, 238);
  EXPECT_DOUBLE_EQ(t.rate_hz, 100.0);
  EXPECT_EQ(t.labels[1], "L.Shoulder");
  EXPECT_MATRIX_NEAR(t.At(0, 0), Eigen::Vector3d(-0.652630, 1.529542, -0.094520), 1e-12);
  EXPECT_EQ(CountValid(t), t.num_frames * t.num_markers());
}

TEST(Trc, ReadsMotekFiles) {
  HAMILTON_REQUIRE_SHARED(tpose, "trc/MOTEK/T.trc");
  const MarkerTrajectories t = ReadTrc(tpose);
  EXPECT_EQ(t.num_markers(), 41);
  EXPECT_EQ(t.num_frames, 89);
  EXPECT_DOUBLE_EQ(t.rate_hz, 30.0);
  EXPECT_EQ(t.labels.front(), "RFHD");
  HAMILTON_REQUIRE_SHARED(ballet, "trc/MOTEK/ballet_reduced.trc");
  const MarkerTrajectories b = ReadTrc(ballet);
  EXPECT_EQ(b.num_frames, 100);
  EXPECT_MATRIX_NEAR(b.At(0, 0), Eigen::Vector3d(0.09308053, 1.54235255, -0.12198482), 1e-12);
}

TEST(Trc, WriteReadRoundTripsRealFiles) {
  for (const char* name :
       {"trc/Gait.trc", "trc/rajagopal_motion_capture_walk.trc", "trc/MOTEK/ballet_reduced.trc"}) {
    HAMILTON_REQUIRE_SHARED(path, name);
    const MarkerTrajectories original = ReadTrc(path);
    const fs::path out = testing::TempDir() / "out.trc";
    WriteTrc(out, original);
    ExpectSameTrajectories(original, ReadTrc(out), 1e-9);  // 6 decimals of mm
    TrcWriteOptions exact;
    exact.decimals = -1;
    WriteTrc(out, original, exact);
    ExpectSameTrajectories(original, ReadTrc(out), 1e-15);
  }
}

TEST(Trc, WritesMillimetresTabsAndEmptyCellsForGaps) {
  MarkerTrajectories t;
  t.rate_hz = 120.0;
  t.first_frame = 0;
  t.labels = {"LASI", "RASI"};
  t.Resize(3);
  t.Set(0, 0, Eigen::Vector3d(0.1, 0.2, 0.3), 0.001f);
  t.Set(0, 1, Eigen::Vector3d(-1.0, 0.0, 2.5), 0.0f);
  t.Set(2, 1, Eigen::Vector3d(0.0005, 0.0, 0.0), 0.0f);
  t.Set(1, 0, Eigen::Vector3d(1.0, 1.0, 1.0), -1.0f);  // marked missing
  const fs::path path = testing::TempDir() / "gaps.trc";
  WriteTrc(path, t);
  const std::string text = ReadFileToString(path);
  EXPECT_NE(text.find("PathFileType\t4\t(X/Y/Z)\tgaps.trc\n"), std::string::npos);
  EXPECT_NE(text.find("120\t120\t3\t2\tmm\t120\t1\t3\n"), std::string::npos);
  EXPECT_NE(text.find("Frame#\tTime\tLASI\t\t\tRASI\t\t\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\n"),
            std::string::npos);
  EXPECT_NE(text.find("\n1\t0.000000\t100.000000\t200.000000\t300.000000\t-1000.000000\t"
                      "0.000000\t2500.000000\n"),
            std::string::npos);
  EXPECT_NE(text.find("\n2\t0.008333\t\t\t\t\t\t\n"), std::string::npos);
  EXPECT_NE(text.find("\n3\t0.016667\t\t\t\t0.500000\t0.000000\t0.000000\n"), std::string::npos);

  const MarkerTrajectories back = ReadTrc(path);
  EXPECT_EQ(back.labels, t.labels);
  EXPECT_EQ(back.num_frames, 3);
  EXPECT_TRUE(back.Valid(0, 0));
  EXPECT_FALSE(back.Valid(1, 0));
  EXPECT_FALSE(back.Valid(1, 1));
  EXPECT_FALSE(back.Valid(2, 0));
  EXPECT_MATRIX_NEAR(back.At(2, 1), Eigen::Vector3d(0.0005, 0.0, 0.0), 1e-15);
}

TEST(Trc, HonoursUnits) {
  const std::string row = "1\t0\t1\t2\t3\t4\t5\t6\n";
  EXPECT_MATRIX_NEAR(ParseTrc(SmallTrc("mm", row)).At(0, 1), Eigen::Vector3d(0.004, 0.005, 0.006),
                     1e-15);
  EXPECT_MATRIX_NEAR(ParseTrc(SmallTrc("cm", row)).At(0, 1), Eigen::Vector3d(0.04, 0.05, 0.06),
                     1e-15);
  EXPECT_MATRIX_NEAR(ParseTrc(SmallTrc("m", row)).At(0, 1), Eigen::Vector3d(4, 5, 6), 1e-15);
  EXPECT_MATRIX_NEAR(ParseTrc(SmallTrc("M", row)).At(0, 0), Eigen::Vector3d(1, 2, 3), 1e-15);
  EXPECT_EQ(ErrorLine(SmallTrc("inch", row)), 3);
}

TEST(Trc, ReadsGapsShortRowsNanCellsCrlfAndSpaces) {
  const std::string rows =
      "1\t0.00\t1\t2\t3\t\t\t\r\n"    // B empty
      "2\t0.01\t1\t\t3\t4\t5\t6\r\n"  // A partly empty: a gap
      "3\t0.02\t1\t2\t3\r\n"          // short row: B a gap
      "4\t0.03\tNaN\tNaN\tNaN\t 4 \t5\t6\r\n"
      "\r\n";
  const MarkerTrajectories t = ParseTrc(SmallTrc("mm", rows));
  ASSERT_EQ(t.num_frames, 4);
  EXPECT_TRUE(t.Valid(0, 0));
  EXPECT_FALSE(t.Valid(0, 1));
  EXPECT_FALSE(t.Valid(1, 0));
  EXPECT_TRUE(t.Valid(1, 1));
  EXPECT_FALSE(t.Valid(2, 1));
  EXPECT_FALSE(t.Valid(3, 0));
  EXPECT_TRUE(t.At(3, 0).array().isNaN().all());
  EXPECT_MATRIX_NEAR(t.At(3, 1), Eigen::Vector3d(0.004, 0.005, 0.006), 1e-15);

  // Whitespace-only separation (no tabs) in every row.
  const std::string spaced =
      "PathFileType 4 (X/Y/Z) s.trc\nDataRate CameraRate NumFrames NumMarkers Units\n"
      "  60.0   60.0  1  1  m\nFrame# Time M1\n X1 Y1 Z1\n  7  0.1  1.5 2.5 3.5\n";
  const MarkerTrajectories s = ParseTrc(spaced);
  EXPECT_DOUBLE_EQ(s.rate_hz, 60.0);
  EXPECT_EQ(s.first_frame, 6);  // frame number 7 counted from 1

  // A take that starts later: frame numbers and times follow first_frame.
  MarkerTrajectories later = s;
  later.first_frame = 119;
  const std::string text = FormatTrc(later);
  EXPECT_NE(text.find("\n60\t60\t1\t1\tmm\t60\t120\t1\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n120\t1.983333\t"), std::string::npos) << text;
  EXPECT_EQ(ParseTrc(text).first_frame, 119);
  EXPECT_MATRIX_NEAR(s.At(0, 0), Eigen::Vector3d(1.5, 2.5, 3.5), 1e-15);
  // Without the X1 Y1 Z1 row, line 5 is data.
  std::string no_axes = spaced;
  no_axes.erase(no_axes.find(" X1 Y1 Z1\n"), 10);
  const MarkerTrajectories n = ParseTrc(no_axes);
  ASSERT_EQ(n.num_frames, 1);
  EXPECT_MATRIX_NEAR(n.At(0, 0), Eigen::Vector3d(1.5, 2.5, 3.5), 1e-15);
}

TEST(Trc, BadInputNamesTheLine) {
  const std::string good = "1\t0\t1\t2\t3\t4\t5\t6\n";
  EXPECT_EQ(ErrorLine(SmallTrc("mm", good + "2\t0.01\t1\tx2\t3\t4\t5\t6\n")), 8);
  EXPECT_EQ(ErrorLine(SmallTrc("mm", good + "2.5\t0.01\t1\t2\t3\t4\t5\t6\n")), 8);
  EXPECT_EQ(ErrorLine(SmallTrc("mm", "1\t0\t1\tinf\t3\n")), 7);
  EXPECT_EQ(ErrorLine(SmallTrc("mm", good, "Name\tTime\tA")), 4);
  EXPECT_EQ(ErrorLine("hello\n"), 1);
  EXPECT_EQ(ErrorLine(""), 1);
  EXPECT_EQ(ErrorLine("PathFileType\t4\nDataRate\tUnits\n100\nFrame#\tTime\n\n"), 3);
  EXPECT_EQ(ErrorLine("PathFileType\t4\nDataRate\tUnits\n100\n"), 4);
  EXPECT_EQ(ErrorLine("PathFileType\t4\nDataRate\tUnits\n-5\tmm\nFrame#\tTime\n\n"), 3);
  EXPECT_EQ(ErrorLine("PathFileType\t4\nUnits\nmm\nFrame#\tTime\n\n"), 2);
}

TEST(Trc, WriterRejectsUnwritableTrajectoriesAndLeavesTheFileAlone) {
  const fs::path path = testing::TempDir() / "keep.trc";
  { std::ofstream(path) << "old"; }
  MarkerTrajectories t;
  t.rate_hz = 100.0;
  t.labels = {"bad\tlabel"};
  t.Resize(1);
  EXPECT_THROW(WriteTrc(path, t), std::invalid_argument);
  t.labels = {"ok"};
  t.rate_hz = 0.0;
  EXPECT_THROW(WriteTrc(path, t), std::invalid_argument);
  EXPECT_EQ(ReadFileToString(path), "old");
}

}  // namespace
}  // namespace hamilton
