#include "core/io/asf_amc.h"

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

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Matrix3d Rot(int axis, double degrees) {
  return Eigen::AngleAxisd(degrees * kDeg, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}

// The line an InputError names (-1 when none is thrown).
template <typename F>
int ErrorLine(F parse) {
  try {
    parse();
  } catch (const InputError& e) {
    EXPECT_EQ(e.place().rfind("line ", 0), 0u) << e.what();
    return e.place().rfind("line ", 0) == 0 ? std::stoi(e.place().substr(5)) : 0;
  }
  ADD_FAILURE() << "no InputError";
  return -1;
}

const char* kSmallAsf =
    ":version 1.10\n"               // 1
    ":name test\n"                  // 2
    ":units\n"                      // 3
    "  length 0.45\n"               // 4
    "  angle deg\n"                 // 5
    ":root\n"                       // 6
    "   order TX TY TZ RX RY RZ\n"  // 7
    "   axis XYZ\n"                 // 8
    "   position 0 0 0\n"           // 9
    "   orientation 0 0 0\n"        // 10
    ":bonedata\n"                   // 11
    "  begin\n"                     // 12
    "     id 1\n"                   // 13
    "     name thigh\n"             // 14
    "     direction 0 -2 0\n"       // 15
    "     length 4\n"               // 16
    "     axis 0 0 30  XYZ\n"       // 17
    "    dof rx ry rz\n"            // 18
    "    limits (-160.0 20.0)\n"    // 19
    "           (-70.0 70.0)\n"     // 20
    "           (-60.0 70.0)\n"     // 21
    "  end\n"                       // 22
    "  begin\n"                     // 23
    "     name shin\n"              // 24
    "     direction 0 0 1\n"        // 25
    "     length 3\n"               // 26
    "     axis 90 0 0 XYZ\n"        // 27
    "    dof rx\n"                  // 28
    "  end\n"                       // 29
    ":hierarchy\n"                  // 30
    "  begin\n"                     // 31
    "    root thigh\n"              // 32
    "    thigh shin\n"              // 33
    "  end\n";                      // 34

const char* kSmallAmc =
    "# comment\n"            // 1
    ":FULLY-SPECIFIED\n"     // 2
    ":DEGREES\n"             // 3
    "1\n"                    // 4
    "root 1 2 3 10 20 30\n"  // 5
    "thigh 5 -10 15\n"       // 6
    "shin 40\n"              // 7
    "2\n"                    // 8
    "root 1 2 3 0 0 0\n"     // 9
    "thigh 0 0 0\n"          // 10
    "shin -40\n";            // 11

TEST(AsfAmc, ReadsASmallSkeletonAndMotion) {
  const AsfSkeleton s = ParseAsf(kSmallAsf);
  ASSERT_EQ(s.bones.size(), 3u);
  EXPECT_EQ(s.name, "test");
  EXPECT_EQ(s.bones[0].name, "root");
  EXPECT_EQ(s.bones[1].name, "thigh");
  EXPECT_EQ(s.bones[2].parent, 1);
  EXPECT_NEAR(s.MetresPerUnit(), 0.0254 / 0.45, 1e-15);
  EXPECT_MATRIX_NEAR(s.bones[1].direction, Eigen::Vector3d(0, -1, 0), 1e-15);
  EXPECT_MATRIX_NEAR(s.bones[1].axis.toRotationMatrix(), Rot(2, 30), 1e-12);
  const AmcMotion m = ParseAmc(kSmallAmc, s);
  ASSERT_EQ(m.num_frames(), 2);
  EXPECT_EQ(m.first_frame, 1);
  EXPECT_MATRIX_NEAR(m.root_positions[0], Eigen::Vector3d(1, 2, 3), 0.0);
  EXPECT_MATRIX_NEAR(m.rotations[0][0].toRotationMatrix(), Rot(2, 30) * Rot(1, 20) * Rot(0, 10),
                     1e-12);
  EXPECT_MATRIX_NEAR(m.rotations[0][1].toRotationMatrix(), Rot(2, 15) * Rot(1, -10) * Rot(0, 5),
                     1e-12);

  // Forward kinematics of the BVH against the ASF/AMC rule G = G_parent C M C^T.
  const BvhMotion bvh = AsfAmcToBvh(s, m);
  ASSERT_EQ(bvh.joints.size(), 4u);  // root, thigh, shin, shin_End
  EXPECT_TRUE(bvh.joints[3].end_site);
  for (int f = 0; f < 2; ++f) {
    const Eigen::Matrix3d g_root = m.rotations[f][0].toRotationMatrix();
    const Eigen::Matrix3d c1 = Rot(2, 30), c2 = Rot(0, 90);
    const Eigen::Matrix3d g1 = g_root * c1 * m.rotations[f][1].toRotationMatrix() * c1.transpose();
    const Eigen::Matrix3d g2 = g1 * c2 * Rot(0, f == 0 ? 40 : -40) * c2.transpose();
    const Eigen::Vector3d thigh_end = m.root_positions[f] + 4.0 * g1 * Eigen::Vector3d(0, -1, 0);
    const Eigen::Vector3d shin_end = thigh_end + 3.0 * g2 * Eigen::Vector3d(0, 0, 1);
    const std::vector<Eigen::Vector3d> p = BvhJointPositions(bvh, f);
    EXPECT_MATRIX_NEAR(p[1], m.root_positions[f], 1e-12);
    EXPECT_MATRIX_NEAR(p[2], thigh_end, 1e-12);
    EXPECT_MATRIX_NEAR(p[3], shin_end, 1e-12);
  }
}

TEST(AsfAmc, BadInputNamesTheLine) {
  auto asf = [](const std::string& from, const std::string& to) {
    std::string s = kSmallAsf;
    s.replace(s.find(from), from.size(), to);
    return [s] { ParseAsf(s, "bad.asf"); };
  };
  EXPECT_EQ(ErrorLine(asf("thigh shin", "thigh calf")), 33);
  EXPECT_EQ(ErrorLine(asf("length 4", "length x4")), 16);
  EXPECT_EQ(ErrorLine(asf("dof rx\n", "dof rx l\n")), 28);
  EXPECT_EQ(ErrorLine(asf("axis 90 0 0 XYZ", "axis 90 0 0 XXZ")), 27);
  EXPECT_EQ(ErrorLine(asf("    thigh shin\n", "")), 23);  // shin is not connected
  EXPECT_EQ(ErrorLine(asf("     name shin", "     name thigh")), 23);
  EXPECT_EQ(ErrorLine(asf("  end\n:hierarchy", ":hierarchy")), 29);
  const AsfSkeleton s = ParseAsf(kSmallAsf);
  auto amc = [&s](const std::string& from, const std::string& to) {
    std::string text = kSmallAmc;
    text.replace(text.find(from), from.size(), to);
    return [text, &s] { ParseAmc(text, s, "bad.amc"); };
  };
  EXPECT_EQ(ErrorLine(amc("shin -40", "shin -40 3")), 11);
  EXPECT_EQ(ErrorLine(amc("shin -40", "shin nan")), 11);
  EXPECT_EQ(ErrorLine(amc("shin -40", "foot -40")), 11);
  EXPECT_EQ(ErrorLine(amc("thigh 5 -10 15", "thigh 5 -1o 15")), 6);
  EXPECT_EQ(ErrorLine(amc("2\n", "3\n")), 8);
  EXPECT_EQ(ErrorLine(amc("1\nroot", "root")), 4);
}

TEST(AsfAmc, ReadsTheCmuBackflip) {
  HAMILTON_REQUIRE_SHARED(asf_path, "asfamc/backflip.asf");
  HAMILTON_REQUIRE_SHARED(amc_path, "asfamc/backflip.amc");
  const AsfSkeleton s = ReadAsf(asf_path);
  EXPECT_EQ(s.bones.size(), 31u);
  EXPECT_EQ(s.name, "VICON");
  const int lfemur = s.Find("lfemur");
  ASSERT_GE(lfemur, 0);
  EXPECT_EQ(s.bones[static_cast<size_t>(lfemur)].parent, s.Find("lhipjoint"));
  EXPECT_NEAR(s.bones[static_cast<size_t>(lfemur)].length, 6.84027, 1e-12);
  for (size_t b = 1; b < s.bones.size(); ++b) EXPECT_LT(s.bones[b].parent, static_cast<int>(b));

  const AmcMotion m = ReadAmc(amc_path, s);
  ASSERT_EQ(m.num_frames(), 247);
  EXPECT_EQ(m.first_frame, 1);
  // Frame 1: "lfemur 2.521 -31.6599 -25.4895", "root 18.8993 16.4465 0.252748 88.8627 ...".
  EXPECT_MATRIX_NEAR(m.rotations[0][static_cast<size_t>(lfemur)].toRotationMatrix(),
                     Rot(2, -25.4895) * Rot(1, -31.6599) * Rot(0, 2.521), 1e-12);
  EXPECT_MATRIX_NEAR(m.root_positions[0], Eigen::Vector3d(18.8993, 16.4465, 0.252748), 1e-12);

  // Quaternion sign continuity across frames, through the acrobatics.
  double max_root_angle = 0.0, max_step = 0.0;
  for (int f = 0; f < m.num_frames(); ++f) {
    max_root_angle = std::max(max_root_angle, m.rotations[f][0].angularDistance(m.rotations[0][0]));
    if (f == 0) continue;
    max_step = std::max(max_step, m.rotations[f][0].angularDistance(m.rotations[f - 1][0]));
    for (size_t b = 0; b < s.bones.size(); ++b) {
      ASSERT_GE(m.rotations[f][b].dot(m.rotations[f - 1][b]), 0.0) << "frame " << f << " " << b;
    }
  }
  EXPECT_GT(max_root_angle / kDeg, 131.0);
  EXPECT_LT(max_step / kDeg, 17.0);

  // As a BVH: continuous quaternions, a write/read round trip keeps the positions, and the
  // written root angles do not jump.
  const BvhMotion bvh = AsfAmcToBvh(s, m);
  EXPECT_EQ(bvh.num_frames(), 247);
  for (int f = 1; f < bvh.num_frames(); ++f) {
    for (size_t j = 0; j < bvh.joints.size(); ++j) {
      ASSERT_GE(bvh.rotations[f][j].dot(bvh.rotations[f - 1][j]), 0.0);
    }
  }
  const std::string text = FormatBvh(bvh);
  const BvhMotion back = ParseBvh(text);
  double worst_position = 0.0;
  for (int f = 0; f < bvh.num_frames(); ++f) {
    const std::vector<Eigen::Vector3d> a = BvhJointPositions(bvh, f);
    const std::vector<Eigen::Vector3d> b = BvhJointPositions(back, f);
    for (size_t j = 0; j < a.size(); ++j) {
      worst_position = std::max(worst_position, (a[j] - b[j]).norm());
    }
  }
  EXPECT_LT(worst_position, 1e-5);  // ASF units (5.6 cm): well below a micrometre

  // The written root channels `Zrotation Yrotation Xrotation` are the AMC's own root angles
  // (rz, ry, rx), which CMU unwrapped (down to -351 degrees) through near gimbal lock (ry ~ 87
  // degrees, where they jump by up to 92 degrees a frame): the same continuous branch.
  std::istringstream written(text.substr(text.find('\n', text.find("Frame Time:")) + 1));
  std::istringstream amc(ReadFileToString(amc_path));
  std::string line;
  double worst_angle = 0.0;
  for (int f = 0; f < bvh.num_frames(); ++f) {
    std::getline(written, line);
    std::istringstream values(line);
    const std::vector<double> v{std::istream_iterator<double>(values),
                                std::istream_iterator<double>()};
    while (std::getline(amc, line) && line.rfind("root ", 0) != 0) {
    }
    std::istringstream root(line.substr(5));
    const std::vector<double> r{std::istream_iterator<double>(root),
                                std::istream_iterator<double>()};
    ASSERT_EQ(r.size(), 6u);
    worst_angle = std::max(
        {worst_angle, std::abs(v[3] - r[5]), std::abs(v[4] - r[4]), std::abs(v[5] - r[3])});
  }
  EXPECT_LT(worst_angle, 1e-4);
}

}  // namespace
}  // namespace hamilton
