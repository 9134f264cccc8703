#include "solve/cgm1_skeleton_toml.h"

#include <fstream>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

Cgm1Side Side(double k, bool is_left) {
  Cgm1Side s;
  s.leg_length_m = 0.8 + k;
  s.asis_trochanter_m = 0.0545 + k;
  s.knee_width_m = 0.105 + k;
  s.ankle_width_m = 0.055 + k;
  s.tibial_torsion_rad = 0.1 + k;
  s.thigh_rotation_rad = -0.12 + k;
  s.shank_rotation_rad = 0.07 + k;
  s.flat_foot = is_left;
  s.shoulder_offset_m = 0.05;
  s.elbow_width_m = 0.08;
  s.wrist_width_m = 0.04;
  s.hand_thickness_m = 0.03;
  s.hip_centre_in_pelvis = Eigen::Vector3d(-0.05, is_left ? 0.07 : -0.07, -0.08 - k);
  s.static_plantar_flexion_rad = 0.11 + k;
  s.static_rotation_offset_rad = -0.02 + k;
  // The foot offset that calibration derives from those two angles (Vicon's signs).
  const double x = is_left ? -s.static_rotation_offset_rad : s.static_rotation_offset_rad;
  s.foot_offset = (Eigen::AngleAxisd(-s.static_plantar_flexion_rad, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(x, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  return s;
}

TEST(Cgm1SkeletonToml, RoundTripIsExact) {
  Cgm1SkeletonFile file;
  file.model = "cgm1-lower";
  file.static_trial = "static.c3d";
  file.subject.marker_diameter_m = 0.016;
  file.subject.inter_asis_m = 0.1999019927978515625;
  file.subject.head_offset_rad = 0.35;
  file.subject.left = Side(0.001, true);
  file.subject.right = Side(0.002, false);
  const std::filesystem::path path = testing::TempDir() / "skeleton.toml";
  WriteCgm1SkeletonToml(path, file);
  const Cgm1SkeletonFile back = ReadCgm1SkeletonToml(path);
  EXPECT_EQ(back.model, "cgm1-lower");
  EXPECT_EQ(back.static_trial, "static.c3d");
  EXPECT_EQ(SkeletonModelName(path), "cgm1-lower");
  EXPECT_DOUBLE_EQ(back.subject.inter_asis_m, file.subject.inter_asis_m);
  EXPECT_EQ(back.subject.head_offset_rad, 0.35);
  for (bool is_left : {true, false}) {
    const Cgm1Side& a = file.subject.side(is_left);
    const Cgm1Side& b = back.subject.side(is_left);
    EXPECT_DOUBLE_EQ(b.leg_length_m, a.leg_length_m);
    EXPECT_DOUBLE_EQ(b.knee_width_m, a.knee_width_m);
    EXPECT_EQ(b.tibial_torsion_rad, a.tibial_torsion_rad);
    EXPECT_EQ(b.thigh_rotation_rad, a.thigh_rotation_rad);
    EXPECT_EQ(b.shank_rotation_rad, a.shank_rotation_rad);
    EXPECT_EQ(b.flat_foot, a.flat_foot);
    EXPECT_EQ(b.hip_centre_in_pelvis, a.hip_centre_in_pelvis);
    EXPECT_EQ(b.static_plantar_flexion_rad, a.static_plantar_flexion_rad);
    EXPECT_MATRIX_NEAR(b.foot_offset, a.foot_offset, 1e-15);
  }
}

// SCoRE's centres (solve/functional_centres.h) in [functional], read back exactly; a file
// without the table has none.
TEST(Cgm1SkeletonToml, FunctionalCentresRoundTrip) {
  Cgm1SkeletonFile file;
  file.model = "cgm1";
  file.subject.left = Side(0.001, true);
  file.subject.right = Side(0.002, false);
  file.subject.functional_centres["LHJC"] = Eigen::Vector3d(-0.0517, 0.0683, -0.0795);
  file.subject.functional_centres["RHJC"] = Eigen::Vector3d(-0.0521, -0.0679, -0.0801);
  const std::filesystem::path path = testing::TempDir() / "skeleton.toml";
  WriteCgm1SkeletonToml(path, file);
  const Cgm1SkeletonFile back = ReadCgm1SkeletonToml(path);
  EXPECT_EQ(back.subject.functional_centres, file.subject.functional_centres);
  file.subject.functional_centres.clear();
  WriteCgm1SkeletonToml(path, file);
  EXPECT_TRUE(ReadCgm1SkeletonToml(path).subject.functional_centres.empty());
  std::ofstream(path, std::ios::app) << "\n[functional]\nLHJC = [0.1, 0.2]\n";
  try {
    ReadCgm1SkeletonToml(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("LHJC"), std::string::npos) << e.what();
  }
}

TEST(Cgm1SkeletonToml, PlainSkeletonHasNoModelAndBadValuesNameTheKey) {
  const std::filesystem::path path = testing::TempDir() / "skeleton.toml";
  std::ofstream(path) << "[[segment]]\nname = \"pelvis\"\noffset = [0.0, 0.0, 1.0]\n";
  EXPECT_FALSE(SkeletonModelName(path).has_value());
  std::ofstream(path) << "[model]\nname = \"cgm1\"\n[subject]\nMarkerDiameter = \"big\"\n"
                         "[computed]\n";
  try {
    ReadCgm1SkeletonToml(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("MarkerDiameter"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hamilton
