#include "core/io/bvh.h"

#include <cmath>
#include <iterator>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Quaterniond Axis(int axis, double degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * kDeg, Eigen::Vector3d::Unit(axis)));
}

// The largest distance between corresponding joints over all frames, and the skeleton's extent.
double MaxPositionDifference(const BvhMotion& a, int frame_a, const BvhMotion& b, int frame_b,
                             double scale_b = 1.0) {
  const std::vector<Eigen::Vector3d> pa = BvhJointPositions(a, frame_a);
  const std::vector<Eigen::Vector3d> pb = BvhJointPositions(b, frame_b);
  EXPECT_EQ(pa.size(), pb.size());
  double worst = 0.0;
  for (size_t j = 0; j < pa.size() && j < pb.size(); ++j) {
    worst = std::max(worst, (pa[j] - scale_b * pb[j]).norm());
  }
  return worst;
}

double Extent(const BvhMotion& m, int frame) {
  const std::vector<Eigen::Vector3d> p = BvhJointPositions(m, frame);
  Eigen::Vector3d lo = p.front(), hi = p.front();
  for (const Eigen::Vector3d& x : p) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  return (hi - lo).norm();
}

// The line an InputError names (-1 when none is thrown).
int ErrorLine(const std::string& text) {
  try {
    ParseBvh(text, "bad.bvh");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.bvh");
    EXPECT_EQ(e.place().rfind("line ", 0), 0u) << e.what();
    return e.place().rfind("line ", 0) == 0 ? std::stoi(e.place().substr(5)) : 0;
  }
  ADD_FAILURE() << "no InputError for\n" << text;
  return -1;
}

// A small file: root with 6 channels, a child with positions and rotations in an unusual order,
// an end site. 2 frames.
const char* kSmall =
    "HIERARCHY\r\n"
    "ROOT Hips\r\n"
    "{\r\n"
    "\tOFFSET 1 2 3\r\n"
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\r\n"
    "\tJOINT Spine Upper\r\n"
    "\t{\r\n"
    "\t\tOFFSET 0 10 0\r\n"
    "\t\tCHANNELS 4 Xrotation Zposition Yrotation Zrotation\r\n"
    "\t\tEnd Site\r\n"
    "\t\t{\r\n"
    "\t\t\tOFFSET 0 5 0\r\n"
    "\t\t}\r\n"
    "\t}\r\n"
    "}\r\n"
    "MOTION\r\n"
    "Frames: 2\r\n"
    "Frame Time: 0.01\r\n"
    "10 20 30 90 0 0 0 7 0 0\r\n"
    "0 0 0 10 20 30 40 -1 50 60\r\n";

TEST(Bvh, ReadsAnyChannelOrderPositionsOnNonRootJointsAndEndSites) {
  const BvhMotion m = ParseBvh(kSmall);
  ASSERT_EQ(m.joints.size(), 3u);
  EXPECT_EQ(m.joints[0].name, "Hips");
  EXPECT_EQ(m.joints[1].name, "Spine Upper");
  EXPECT_EQ(m.joints[2].name, "Spine Upper_End");
  EXPECT_TRUE(m.joints[2].end_site);
  EXPECT_EQ(m.joints[1].parent, 0);
  EXPECT_EQ(m.joints[2].parent, 1);
  EXPECT_EQ(m.joints[1].channels,
            (std::vector<BvhChannel>{BvhChannel::kXrotation, BvhChannel::kZposition,
                                     BvhChannel::kYrotation, BvhChannel::kZrotation}));
  ASSERT_EQ(m.num_frames(), 2);
  EXPECT_DOUBLE_EQ(m.frame_time_s, 0.01);
  // Frame 0: root at (10, 20, 30) (position channels replace the OFFSET), turned 90 deg about Z;
  // the child's Zposition channel is 7, its X and Y come from its OFFSET (0, 10).
  EXPECT_MATRIX_NEAR(m.translations[0][0], Eigen::Vector3d(10, 20, 30), 0.0);
  EXPECT_MATRIX_NEAR(m.translations[0][1], Eigen::Vector3d(0, 10, 7), 0.0);
  EXPECT_MATRIX_NEAR(m.translations[0][2], Eigen::Vector3d(0, 5, 0), 0.0);
  const std::vector<Eigen::Vector3d> p0 = BvhJointPositions(m, 0);
  EXPECT_MATRIX_NEAR(p0[1], Eigen::Vector3d(0, 20, 37), 1e-12);
  EXPECT_MATRIX_NEAR(p0[2], Eigen::Vector3d(-5, 20, 37), 1e-12);
  // Frame 1: R_root = Rz(10) Rx(20) Ry(30); R_child = Rx(40) Ry(50) Rz(60).
  const Eigen::Quaterniond root = Axis(2, 10) * Axis(0, 20) * Axis(1, 30);
  const Eigen::Quaterniond child = Axis(0, 40) * Axis(1, 50) * Axis(2, 60);
  EXPECT_NEAR(m.rotations[1][0].angularDistance(root), 0.0, 1e-12);
  EXPECT_NEAR(m.rotations[1][1].angularDistance(child), 0.0, 1e-12);
  const std::vector<Eigen::Vector3d> p1 = BvhJointPositions(m, 1);
  EXPECT_MATRIX_NEAR(p1[2], root * (Eigen::Vector3d(0, 10, -1) + child * Eigen::Vector3d(0, 5, 0)),
                     1e-12);
}

TEST(Bvh, WriterKeepsChannelOrdersAndRoundTrips) {
  const BvhMotion m = ParseBvh(kSmall);
  const fs::path path = testing::TempDir() / "small.bvh";
  WriteBvh(path, m);
  const BvhMotion back = ReadBvh(path);
  ASSERT_EQ(back.joints.size(), m.joints.size());
  for (size_t j = 0; j < m.joints.size(); ++j) {
    EXPECT_EQ(back.joints[j].name, m.joints[j].name);
    EXPECT_EQ(back.joints[j].channels, m.joints[j].channels);
    EXPECT_EQ(back.joints[j].parent, m.joints[j].parent);
    EXPECT_MATRIX_NEAR(back.joints[j].offset, m.joints[j].offset, 0.0);
  }
  for (int f = 0; f < 2; ++f) EXPECT_LT(MaxPositionDifference(m, f, back, f), 1e-5);
  const std::string text = ReadFileToString(path);
  EXPECT_NE(text.find("CHANNELS 4 Xrotation Zposition Yrotation Zrotation"), std::string::npos);
  EXPECT_NE(text.find("Frame Time: 0.01\n"), std::string::npos);
  EXPECT_NE(text.find("\n10.000000 20.000000 30.000000 90.000000 0.000000 0.000000 0.000000 "
                      "7.000000 0.000000 0.000000\n"),
            std::string::npos);
}

TEST(Bvh, ReadWriteReadKeepsTheJointPositionsOfCmu131) {
  HAMILTON_REQUIRE_SHARED(path, "bvh/131_01.bvh");
  const BvhMotion m = ReadBvh(path);
  EXPECT_EQ(m.num_frames(), 994);
  EXPECT_EQ(m.joints.size(), 38u);  // 31 joints, 7 end sites
  EXPECT_NEAR(m.frame_time_s, 0.0083333, 1e-12);
  EXPECT_EQ(m.joints[0].channels.size(), 6u);
  EXPECT_MATRIX_NEAR(m.translations[0][0], Eigen::Vector3d(5.23, 16.9002, -33.8986), 1e-12);
  const Eigen::Quaterniond root = Axis(2, -5.4029) * Axis(1, 9.8098) * Axis(0, 10.4956);
  EXPECT_NEAR(m.rotations[0][0].angularDistance(root), 0.0, 1e-12);
  // Quaternion series keep to one hemisphere.
  for (int f = 1; f < m.num_frames(); ++f) {
    for (size_t j = 0; j < m.joints.size(); ++j) {
      ASSERT_GE(m.rotations[f][j].dot(m.rotations[f - 1][j]), 0.0);
    }
  }

  const fs::path out = testing::TempDir() / "131_01.bvh";
  WriteBvh(out, m);
  const BvhMotion back = ReadBvh(out);
  ASSERT_EQ(back.num_frames(), m.num_frames());
  ASSERT_EQ(back.joints.size(), m.joints.size());
  double worst = 0.0;
  for (int f = 0; f < m.num_frames(); ++f) {
    worst = std::max(worst, MaxPositionDifference(m, f, back, f) / Extent(m, f));
  }
  EXPECT_LT(worst, 1e-6);
}

// The Euler triplets of the motion section of `text`, per frame and joint (joints with three
// rotation channels only), in degrees, in channel order.
std::vector<std::vector<Eigen::Vector3d>> WrittenTriplets(const BvhMotion& m,
                                                          const std::string& text) {
  std::istringstream in(text.substr(text.find('\n', text.find("Frame Time:")) + 1));
  std::vector<std::vector<Eigen::Vector3d>> out;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream values(line);
    const std::vector<double> v{std::istream_iterator<double>(values),
                                std::istream_iterator<double>()};
    out.emplace_back(m.joints.size(), Eigen::Vector3d::Constant(std::nan("")));
    size_t i = 0;
    for (size_t j = 0; j < m.joints.size(); ++j) {
      int r = 0;
      for (BvhChannel c : m.joints[j].channels) {
        if (c >= BvhChannel::kXrotation && r < 3) out.back()[j][r++] = v[i];
        ++i;
      }
    }
  }
  return out;
}

TEST(Bvh, WrittenAnglesAreContinuousWhereTheRotationIs) {
  HAMILTON_REQUIRE_SHARED(path, "bvh/131_01.bvh");
  const BvhMotion m = ReadBvh(path);
  const std::vector<std::vector<Eigen::Vector3d>> angles = WrittenTriplets(m, FormatBvh(m));
  ASSERT_EQ(static_cast<int>(angles.size()), m.num_frames());
  // Where a joint turns by less than 5 degrees in a frame and is far from gimbal lock, its
  // channels change by little: no 360 degree wraps, no jumps to the other Euler solution. (The
  // CMU data itself has real jumps of the finger joints near gimbal lock.)
  int checked = 0;
  for (int f = 1; f < m.num_frames(); ++f) {
    for (size_t j = 0; j < m.joints.size(); ++j) {
      const Eigen::Vector3d& a = angles[f - 1][j];
      const Eigen::Vector3d& b = angles[f][j];
      if (a.hasNaN() || std::abs(a[1]) > 75.0 || std::abs(b[1]) > 75.0) continue;
      const double turn = m.rotations[f][j].angularDistance(m.rotations[f - 1][j]) / kDeg;
      if (turn > 5.0) continue;
      ++checked;
      ASSERT_LT((a - b).cwiseAbs().maxCoeff(), 4.0 * turn + 1e-4)
          << "frame " << f << " joint " << j;
    }
  }
  EXPECT_GT(checked, 25000);
}

TEST(Bvh, ContinuousAnglesPastHalfATurnAndGimbalLock) {
  BvhMotion m = ParseBvh(kSmall);
  const auto rotations0 = m.rotations[0];
  const auto translations0 = m.translations[0];
  m.rotations.assign(80, rotations0);
  m.translations.assign(80, translations0);
  for (int f = 0; f < 80; ++f) {
    // Root spins about Y by 9 deg a frame (720 deg in all); the child passes gimbal lock
    // (its middle channel, Y, at 90 deg) at frame 40.
    m.rotations[f][0] = Axis(2, 0) * Axis(0, 0) * Axis(1, 9.0 * f);
    m.rotations[f][1] = Axis(0, 20) * Axis(1, 50.0 + f) * Axis(2, 5);
  }
  const std::string text = FormatBvh(m);
  const BvhMotion back = ParseBvh(text);
  for (int f = 0; f < 80; ++f) {
    EXPECT_NEAR(back.rotations[f][0].angularDistance(m.rotations[f][0]), 0.0, 1e-7);
    EXPECT_NEAR(back.rotations[f][1].angularDistance(m.rotations[f][1]), 0.0, 1e-7);
  }
  // The root's Yrotation channel (value 6 of each frame) climbs steadily to 711 degrees.
  std::istringstream in(text.substr(text.find("Frame Time:")));
  std::string line;
  std::getline(in, line);
  double previous_y = -9.0;
  for (int f = 0; f < 80; ++f) {
    std::getline(in, line);
    std::istringstream values(line);
    std::vector<double> v{std::istream_iterator<double>(values), std::istream_iterator<double>()};
    ASSERT_EQ(v.size(), 10u);
    EXPECT_NEAR(v[5] - previous_y, 9.0, 1e-6) << "frame " << f;
    previous_y = v[5];
  }
}

TEST(Bvh, ScaledFileAgreesTimes1772) {
  HAMILTON_REQUIRE_SHARED(path, "bvh/131_01.bvh");
  HAMILTON_REQUIRE_SHARED(scaled_path, "bvh/scaled_131_01.bvh");
  const BvhMotion m = ReadBvh(path);
  const BvhMotion scaled = ReadBvh(scaled_path);
  ASSERT_EQ(scaled.num_frames(), m.num_frames() + 1);
  ASSERT_EQ(scaled.joints.size(), m.joints.size());
  // The extra frame is the last one of the scaled file. The factor is CMU's length unit, 0.45 /
  // 0.0254 = 17.7165 (17.72 rounded: that agrees to 4e-4 of the skeleton's size only).
  const double factor = 0.45 / 0.0254;
  double worst = 0.0, worst_rounded = 0.0;
  for (int f = 0; f < m.num_frames(); ++f) {
    worst = std::max(worst, MaxPositionDifference(m, f, scaled, f, factor) / Extent(m, f));
    worst_rounded =
        std::max(worst_rounded, MaxPositionDifference(m, f, scaled, f, 17.72) / Extent(m, f));
  }
  EXPECT_LT(worst, 3e-5);  // the rounding of both files
  EXPECT_LT(worst_rounded, 4e-4);
  // ScaleBvh gives the same numbers.
  BvhMotion rescaled = scaled;
  ScaleBvh(&rescaled, factor);
  for (int f = 0; f < m.num_frames(); f += 50) {
    EXPECT_LT(MaxPositionDifference(m, f, rescaled, f) / Extent(m, f), 3e-5);
  }
}

TEST(Bvh, YUpToZUpRotatesEveryPositionAndStaysWritable) {
  HAMILTON_REQUIRE_SHARED(path, "bvh/131_01.bvh");
  const BvhMotion m = ReadBvh(path);
  BvhMotion z_up = m;
  BvhYUpToZUp(&z_up);
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_MATRIX_NEAR(r * Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), 1e-15);
  EXPECT_MATRIX_NEAR(r * Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY(), 1e-15);
  EXPECT_EQ(z_up.joints[1].channels,
            (std::vector<BvhChannel>{BvhChannel::kYrotation, BvhChannel::kZrotation,
                                     BvhChannel::kXrotation}));
  const BvhMotion back = ParseBvh(FormatBvh(z_up));
  for (int f = 0; f < m.num_frames(); f += 7) {
    const std::vector<Eigen::Vector3d> p = BvhJointPositions(m, f);
    const std::vector<Eigen::Vector3d> q = BvhJointPositions(z_up, f);
    const std::vector<Eigen::Vector3d> b = BvhJointPositions(back, f);
    for (size_t j = 0; j < p.size(); ++j) {
      ASSERT_LT((r * p[j] - q[j]).norm(), 1e-9);
      ASSERT_LT((b[j] - q[j]).norm(), 1e-4);
    }
  }
}

TEST(Bvh, YUpToZUpKeepsOneChannelJointsRepresentable) {
  const std::string text =
      "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n"
      " JOINT knee\n {\n  OFFSET 0 -4 1\n  CHANNELS 1 Yrotation\n"
      "  End Site\n  {\n   OFFSET 2 0 0\n  }\n }\n}\n"
      "MOTION\nFrames: 3\nFrame Time: 0.5\n1 2 3 0\n1 2 3 45\n0 0 0 170\n";
  const BvhMotion m = ParseBvh(text);
  BvhMotion z_up = m;
  BvhYUpToZUp(&z_up);
  EXPECT_EQ(z_up.joints[0].channels,
            (std::vector<BvhChannel>{BvhChannel::kXposition, BvhChannel::kZposition,
                                     BvhChannel::kYposition}));
  EXPECT_EQ(z_up.joints[1].channels, std::vector<BvhChannel>{BvhChannel::kZrotation});
  const BvhMotion back = ParseBvh(FormatBvh(z_up));
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (int f = 0; f < 3; ++f) {
    const std::vector<Eigen::Vector3d> p = BvhJointPositions(m, f);
    const std::vector<Eigen::Vector3d> b = BvhJointPositions(back, f);
    for (size_t j = 0; j < p.size(); ++j) EXPECT_LT((r * p[j] - b[j]).norm(), 1e-5);
  }
}

TEST(Bvh, BadInputNamesFileAndLine) {
  const std::string good = kSmall;
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  // Truncated hierarchy.
  EXPECT_EQ(ErrorLine(good.substr(0, good.find("\t}\r\n}"))), 13);
  EXPECT_EQ(ErrorLine(replace("MOTION", "}\r\nMOTION")), 16);
  // Wrong channel counts.
  EXPECT_EQ(ErrorLine(replace("CHANNELS 4", "CHANNELS 5")), 9);
  EXPECT_EQ(ErrorLine(replace("CHANNELS 4", "CHANNELS 9")), 9);
  EXPECT_EQ(ErrorLine(replace("Zposition Yrotation", "Zposition Wrotation")), 9);
  EXPECT_EQ(ErrorLine(replace("Xrotation Yrotation\r\n", "Xrotation Xrotation\r\n")), 5);
  EXPECT_EQ(ErrorLine(replace("40 -1 50 60", "40 -1 50")), 20);
  EXPECT_EQ(ErrorLine(replace("40 -1 50 60", "40 -1 50 60 70")), 20);
  // Missing MOTION, frames.
  EXPECT_EQ(ErrorLine(good.substr(0, good.find("MOTION"))), 15);
  EXPECT_EQ(ErrorLine(replace("Frames: 2", "Frames: 3")), 20);
  EXPECT_EQ(ErrorLine(replace("Frames: 2", "Frames: 1")), 20);
  EXPECT_EQ(ErrorLine(replace("Frames: 2", "Frames: x")), 17);
  EXPECT_EQ(ErrorLine(replace("Frame Time: 0.01", "Frame Time: -1")), 18);
  EXPECT_EQ(ErrorLine(replace("Frame Time: 0.01", "Time: 0.01")), 18);
  // Bad numbers and NaN.
  EXPECT_EQ(ErrorLine(replace("40 -1 50 60", "40 -1 5x0 60")), 20);
  EXPECT_EQ(ErrorLine(replace("40 -1 50 60", "40 nan 50 60")), 20);
  EXPECT_EQ(ErrorLine(replace("40 -1 50 60", "40 inf 50 60")), 20);
  EXPECT_EQ(ErrorLine(replace("OFFSET 0 10 0", "OFFSET 0 NaN 0")), 8);
  EXPECT_EQ(ErrorLine(replace("OFFSET 0 10 0", "OFFSET 0 10")), 8);
  // Structure.
  EXPECT_EQ(ErrorLine(replace("HIERARCHY", "HIERARCHX")), 1);
  EXPECT_EQ(ErrorLine(replace("\tOFFSET 0 5 0\r\n", "")), 12);
  EXPECT_EQ(ErrorLine(replace("JOINT Spine Upper\r\n\t{", "JOINT Spine Upper\r\n\tOFFSET")), 7);
  EXPECT_EQ(ErrorLine(replace("End Site\r\n\t\t{", "End Site\r\n\t\t{ CHANNELS 1 Xrotation")), 11);
  EXPECT_EQ(ErrorLine(""), 1);
  EXPECT_EQ(ErrorLine("HIERARCHY\nMOTION\n"), 2);
}

TEST(Bvh, WriterRejectsBadMotionsAndLeavesTheFileAlone) {
  BvhMotion m = ParseBvh(kSmall);
  const fs::path path = testing::TempDir() / "keep.bvh";
  WriteBvh(path, m);
  const std::string before = ReadFileToString(path);
  BvhMotion bad = m;
  bad.rotations[1].pop_back();
  EXPECT_THROW(WriteBvh(path, bad), std::invalid_argument);
  bad = m;
  bad.joints[1].name = "a\nb";
  EXPECT_THROW(WriteBvh(path, bad), std::invalid_argument);
  bad = m;
  bad.frame_time_s = 0.0;
  EXPECT_THROW(WriteBvh(path, bad), std::invalid_argument);
  EXPECT_EQ(ReadFileToString(path), before);
}

}  // namespace
}  // namespace hamilton
