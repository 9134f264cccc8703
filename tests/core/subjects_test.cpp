#include "core/subjects.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace hamilton {
namespace {

// A two-segment skeleton standing at `root`: pelvis with three markers, thigh with one.
Skeleton Small(const Eigen::Vector3d& root) {
  Skeleton s;
  s.name = "small";
  s.segments = {{"pelvis", -1, root}, {"thigh", 0, Eigen::Vector3d(0.1, 0.0, -0.1)}};
  s.markers = {{"LASI", 0, Eigen::Vector3d(0.1, 0.1, 0.0)},
               {"RASI", 0, Eigen::Vector3d(-0.1, 0.1, 0.0)},
               {"SACR", 0, Eigen::Vector3d(0.0, -0.1, 0.0)},
               {"LTHI", 1, Eigen::Vector3d(0.05, 0.0, -0.2)}};
  return s;
}

TEST(Subjects, PrefixedLabelsAndTheirTest) {
  EXPECT_EQ(PrefixedLabel("S1", "LASI"), "S1:LASI");
  EXPECT_EQ(PrefixedLabel("", "LASI"), "LASI");
  EXPECT_TRUE(HasSubjectPrefix("S1:LASI", "S1"));
  EXPECT_FALSE(HasSubjectPrefix("S10:LASI", "S1"));
  EXPECT_FALSE(HasSubjectPrefix("S1", "S1"));
  EXPECT_FALSE(HasSubjectPrefix("S2:LASI", "S1"));
  EXPECT_TRUE(HasSubjectPrefix("LASI", ""));
  EXPECT_FALSE(HasSubjectPrefix("S1:LASI", ""));
}

// The combined skeleton is a valid tree whose markers sit at each subject's own rest positions.
TEST(Subjects, CombinedSkeletonKeepsEverySubjectsRestPositions) {
  const Skeleton a = Small(Eigen::Vector3d(0.0, 0.0, 1.0));
  const Skeleton b = Small(Eigen::Vector3d(1.5, -0.7, 0.9));
  const Skeleton combined = CombineSkeletons({{"S1", a}, {"S2", b}});
  EXPECT_EQ(combined.Check(), "");
  ASSERT_EQ(combined.markers.size(), 8u);
  EXPECT_EQ(combined.markers[0].name, "S1:LASI");
  EXPECT_EQ(combined.markers[7].name, "S2:LTHI");
  EXPECT_EQ(combined.segments[combined.markers[7].segment].name, "S2:thigh");
  const std::vector<Eigen::Vector3d> all = MarkerPositions(combined, SkeletonPose::Rest(combined));
  const std::vector<Eigen::Vector3d> pa = MarkerPositions(a, SkeletonPose::Rest(a));
  const std::vector<Eigen::Vector3d> pb = MarkerPositions(b, SkeletonPose::Rest(b));
  for (size_t m = 0; m < 4; ++m) {
    EXPECT_LT((all[m] - pa[m]).norm(), 1e-12) << m;
    EXPECT_LT((all[4 + m] - pb[m]).norm(), 1e-12) << m;
  }
  // One subject without a prefix: the skeleton itself.
  const Skeleton same = CombineSkeletons({{"", a}});
  EXPECT_EQ(same.segments.size(), a.segments.size());
  EXPECT_EQ(same.markers[0].name, "LASI");
  EXPECT_THROW(CombineSkeletons({}), std::invalid_argument);
  EXPECT_THROW(CombineSkeletons({{"S1", a}, {"S1", b}}), std::invalid_argument);
  EXPECT_THROW(CombineSkeletons({{"S:1", a}}), std::invalid_argument);
}

TEST(Subjects, SelectSubjectKeepsItsColumnsInOrder) {
  MarkerTrajectories t;
  t.rate_hz = 100.0;
  t.labels = {"S1:LASI", "S2:LASI", "S1:RASI", "U001"};
  t.Resize(2);
  for (int m = 0; m < 4; ++m) t.Set(1, m, Eigen::Vector3d(m, 0, 0), 0.001f);
  const MarkerTrajectories s1 = SelectSubject(t, "S1");
  ASSERT_EQ(s1.labels, (std::vector<std::string>{"S1:LASI", "S1:RASI"}));
  EXPECT_EQ(s1.num_frames, 2);
  EXPECT_EQ(s1.At(1, 1).x(), 2.0);
  EXPECT_FALSE(s1.Valid(0, 0));
  EXPECT_EQ(SelectSubject(t, "S3").num_markers(), 0);
  EXPECT_EQ(SelectSubjectUnprefixed(t, "S1").labels, (std::vector<std::string>{"LASI", "RASI"}));
  EXPECT_EQ(SelectSubjectUnprefixed(t, "").labels, (std::vector<std::string>{"U001"}));
}

}  // namespace
}  // namespace hamilton
