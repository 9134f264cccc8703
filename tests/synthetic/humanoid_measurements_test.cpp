// The lab measurements of the synthetic humanoid are those of its construction: the nominal body's
// widths follow from its marker table (synthetic/humanoid.cpp) and the rules'
// depths (synthetic/humanoid_anatomy.h).
#include "synthetic/humanoid_measurements.h"

#include <gtest/gtest.h>

#include "synthetic/humanoid_anatomy.h"

namespace hamilton {
namespace {

TEST(HumanoidMeasurements, TheNominalBody) {
  const SubjectMeasurements m = HumanoidMeasurements(MakeHumanoid(), 0.014);
  EXPECT_DOUBLE_EQ(*m.Get("MarkerDiameter"), 14.0);
  EXPECT_DOUBLE_EQ(*m.Get("Height"), 1765.0);  // the head capsule: 1.68 m + 0.085 m
  // Knee markers 110 mm apart (LKNE x = -0.145, mirrored through the knee at -0.09), less 14 mm.
  EXPECT_DOUBLE_EQ(*m.Get("LeftKneeWidth"), 96.0);
  EXPECT_DOUBLE_EQ(*m.Get("RightAnkleWidth"), 80.0 - 14.0);
  EXPECT_DOUBLE_EQ(*m.Get("LeftShoulderOffset"), 1000.0 * kShoulderDropM - 7.0);
  EXPECT_DOUBLE_EQ(*m.Get("RightElbowWidth"), 2000.0 * kElbowDropM - 14.0);
  EXPECT_GT(*m.Get("LeftLegLength"), 800.0);
  EXPECT_LT(*m.Get("LeftLegLength"), 1000.0);
}

TEST(HumanoidMeasurements, ScaleWithTheBody) {
  HumanoidOptions options;
  options.scale = 0.9;
  const SubjectMeasurements m = HumanoidMeasurements(MakeHumanoid(options), 0.014);
  EXPECT_NEAR(*m.Get("Height"), 0.9 * 1765.0, 0.1);
  EXPECT_NEAR(*m.Get("LeftKneeWidth"), 0.9 * 110.0 - 14.0, 0.1);
}

}  // namespace
}  // namespace hamilton
