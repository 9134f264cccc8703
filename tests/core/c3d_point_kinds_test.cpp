// Which C3D points are markers and which are model outputs (docs/c3d.md): on a Vicon Nexus
// Plug-in Gait file and on files built here with and without POINT:TYPE_GROUPS.
#include "core/io/c3d_point_kinds.h"

#include <map>

#include <gtest/gtest.h>

#include "tests/testing.h"

namespace hamilton {
namespace {

std::map<C3dPointKind, int> Counts(const C3dFile& file) {
  std::map<C3dPointKind, int> counts;
  for (C3dPointKind kind : ClassifyC3dPoints(file)) ++counts[kind];
  return counts;
}

C3dFile FileWithLabels(const std::vector<std::string>& labels) {
  MarkerTrajectories t;
  t.rate_hz = 100.0;
  t.labels = labels;
  t.Resize(2);
  return C3dFromTrajectories(t);
}

TEST(C3dPointKinds, PlugInGaitFileHas35MarkersAndItsModelOutputs) {
  HAMILTON_REQUIRE_SHARED(path, "c3d/btk-pig/PiG_Motion-FlatFoot-Full.c3d");
  const C3dFile file = ReadC3d(path);
  std::map<C3dPointKind, int> counts = Counts(file);
  EXPECT_EQ(counts[C3dPointKind::kMarker], 35);
  EXPECT_EQ(counts[C3dPointKind::kAngle], 26);
  EXPECT_EQ(counts[C3dPointKind::kForce], 20);
  EXPECT_EQ(counts[C3dPointKind::kMoment], 18);
  EXPECT_EQ(counts[C3dPointKind::kPower], 16);
  EXPECT_EQ(counts[C3dPointKind::kSegmentFrame], 76);  // 19 segments x O, A, L, P
  EXPECT_EQ(counts[C3dPointKind::kCentreOfMass], 2);
  const std::vector<int> markers = C3dMarkerIndices(file);
  ASSERT_EQ(markers.size(), 35u);
  EXPECT_EQ(file.PointLabels()[markers.front()], "RFHD");
  EXPECT_EQ(file.PointLabels()[markers.back()], "LFHD");  // stored after the model outputs
}

TEST(C3dPointKinds, ListedNamesWinAndSubjectPrefixesAreIgnored) {
  C3dFile file = FileWithLabels({"Sub:LASI", "Sub:LKneeAngles", "Sub:LHipPower", "PELO", "PELA",
                                 "PELL", "PELP", "CentreOfMass", "LKNO"});
  file.Set("POINT", C3dParameter::Strings("ANGLES", {"LKneeAngles"}));
  file.Set("POINT", C3dParameter::Strings("POWERS", {"Sub:LHipPower"}));
  const std::vector<C3dPointKind> kinds = ClassifyC3dPoints(file);
  const std::vector<C3dPointKind> expected = {
      C3dPointKind::kMarker,       C3dPointKind::kAngle,
      C3dPointKind::kPower,        C3dPointKind::kSegmentFrame,
      C3dPointKind::kSegmentFrame, C3dPointKind::kSegmentFrame,
      C3dPointKind::kSegmentFrame, C3dPointKind::kCentreOfMass,
      C3dPointKind::kMarker};  // LKNO alone is no segment frame: a marker named ...O
  EXPECT_EQ(kinds, expected);
}

TEST(C3dPointKinds, TypeGroupsNameTheParametersToRead) {
  C3dFile file = FileWithLabels({"LKneeAngles", "LHipPower"});
  file.Set("POINT", C3dParameter::Strings("ANGLES", {"LKneeAngles"}));
  file.Set("POINT", C3dParameter::Strings("POWERS", {"LHipPower"}));
  // TYPE_GROUPS lists only ANGLES: POWERS is not a type group of this file.
  file.Set("POINT", C3dParameter::Strings("TYPE_GROUPS", {"ANGLES", "ANGLE"}));
  const std::vector<C3dPointKind> kinds = ClassifyC3dPoints(file);
  EXPECT_EQ(kinds[0], C3dPointKind::kAngle);
  EXPECT_EQ(kinds[1], C3dPointKind::kMarker);
}

TEST(C3dPointKinds, PlainMarkerFileIsAllMarkers) {
  const C3dFile file = FileWithLabels({"A", "B", "C"});
  EXPECT_EQ(C3dMarkerIndices(file), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(WithoutSubjectPrefix("Subject:LASI"), "LASI");
  EXPECT_EQ(WithoutSubjectPrefix("LASI"), "LASI");
}

}  // namespace
}  // namespace hamilton
