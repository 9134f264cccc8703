// DigestTake: the test session's markers.c3d and joints.csv read a chunk at a time give, for any
// chunk size, what the whole-take functions give of the files read whole; the 3D scene keeps
// every frame up to its budget and every k-th frame above.
#include "report/take_digest.h"

#include <cstring>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/markers_io.h"
#include "core/io/text_io.h"
#include "report/scene.h"
#include "tests/report/report_testing.h"
#include "tests/testing.h"

namespace hamilton::report {
namespace {

namespace fs = std::filesystem;

bool SameFloats(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

void ExpectSameCharts(const std::vector<Chart>& a, const std::vector<Chart>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t c = 0; c < a.size(); ++c) {
    EXPECT_EQ(a[c].title, b[c].title);
    EXPECT_TRUE(SameFloats(a[c].time_s, b[c].time_s)) << a[c].title;
    ASSERT_EQ(a[c].series.size(), b[c].series.size());
    for (size_t s = 0; s < a[c].series.size(); ++s)
      EXPECT_TRUE(SameFloats(a[c].series[s], b[c].series[s])) << a[c].title << " " << s;
  }
}

struct Session {
  fs::path dir;
  Skeleton skeleton;
  MarkerTrajectories markers;  // as read whole
  JointsTake joints;
  TakeFiles files;
};

Session MakeSession() {
  Session s;
  s.dir = testing::TempDir();
  testing::WriteReportSession(s.dir);
  s.skeleton = ReadSkeletonToml(s.dir / "skeleton.toml");
  s.markers = ReadMarkerTrajectories(s.dir / "results" / "markers.c3d");
  s.markers.first_frame = 0;
  s.joints = ReadJointsCsv(s.dir / "results" / "joints.csv");
  s.files.markers = s.dir / "results" / "markers.c3d";
  s.files.joints = s.dir / "results" / "joints.csv";
  s.files.skeleton = &s.skeleton;
  s.files.joint_angle_charts = true;
  s.files.rate_hz = testing::kReportRateHz;
  return s;
}

TEST(DigestTake, ChunksGiveTheWholeTakesChartsTablesAndScene) {
  const Session s = MakeSession();
  Section whole_solve;
  AddSolveResiduals(s.skeleton, s.joints, s.markers, 20, &whole_solve);
  Scene whole_scene = SceneFromTrajectories(s.markers);
  AddSkeletonMotion(s.skeleton, s.joints, "joints.csv", &whole_scene);
  for (const int chunk : {1, 7, 50, 1000}) {
    SCOPED_TRACE(chunk);
    TakeDigestOptions options;
    options.chunk_frames = chunk;
    options.chart_points = 20;  // 50 frames: the envelope
    const TakeDigest take = DigestTake(s.files, options);
    EXPECT_EQ(take.marker_frames, testing::kReportFrames);
    EXPECT_EQ(take.joint_frames, testing::kReportFrames);
    ExpectSameCharts({take.markers->ResidualChart()}, {ResidualChart(s.markers, 20)});
    ExpectSameCharts(take.joint_angles->Finish(),
                     JointAngleCharts(s.joints, testing::kReportRateHz, 20));
    Section solve;
    take.solve->Finish(&solve);
    EXPECT_EQ(solve.notes, whole_solve.notes);
    EXPECT_EQ(solve.tables[0].rows, whole_solve.tables[0].rows);
    ExpectSameCharts(solve.charts, whole_solve.charts);
    EXPECT_EQ(take.scene.frame_step, 1);
    EXPECT_EQ(take.scene.num_frames, whole_scene.num_frames);
    EXPECT_EQ(take.scene.marker_labels, whole_scene.marker_labels);
    EXPECT_TRUE(SameFloats(take.scene.marker_positions, whole_scene.marker_positions));
    EXPECT_TRUE(SameFloats(take.scene.marker_residuals_mm, whole_scene.marker_residuals_mm));
    EXPECT_TRUE(SameFloats(take.scene.segment_positions, whole_scene.segment_positions));
  }
}

TEST(DigestTake, AboveItsBudgetTheSceneKeepsEveryKthFrame) {
  const Session s = MakeSession();
  Scene whole = SceneFromTrajectories(s.markers);
  AddSkeletonMotion(s.skeleton, s.joints, "joints.csv", &whole);
  TakeDigestOptions options;
  options.chunk_frames = 7;  // not a multiple of the step
  options.scene_max_frames = 20;
  const TakeDigest take = DigestTake(s.files, options);
  const Scene& scene = take.scene;
  ASSERT_EQ(scene.frame_step, 3);   // ceil(50 / 20)
  EXPECT_EQ(scene.num_frames, 17);  // frames 0, 3, ..., 48
  EXPECT_EQ(scene.take_frames, 50);
  const size_t markers = scene.marker_labels.size(), segments = s.skeleton.segments.size();
  ASSERT_EQ(scene.marker_residuals_mm.size(), 17 * markers);
  ASSERT_EQ(scene.segment_positions.size(), 17 * segments * 3);
  for (int f = 0; f < 17; ++f) {
    const size_t take_frame = 3 * static_cast<size_t>(f);
    for (size_t i = 0; i < 3 * markers; ++i) {
      const float a = scene.marker_positions[f * 3 * markers + i];
      const float b = whole.marker_positions[take_frame * 3 * markers + i];
      EXPECT_TRUE(std::memcmp(&a, &b, sizeof a) == 0) << f << " " << i;
    }
    for (size_t i = 0; i < 3 * segments; ++i)
      EXPECT_EQ(scene.segment_positions[f * 3 * segments + i],
                whole.segment_positions[take_frame * 3 * segments + i]);
  }
}

TEST(DigestTake, NamesAJointsFileWhoseFramesAreOutOfOrder) {
  const Session s = MakeSession();
  // Frames 0 and 1 written in the other order: ReadJointsCsv takes it, the stream does not.
  std::string text = ReadFileToString(s.dir / "results" / "joints.csv");
  const size_t one = text.find("\n1,root"), two = text.find("\n2,root");
  const std::string header = "frame,joint,w,x,y,z\n";
  text = header + text.substr(one + 1, two - one) +
         text.substr(header.size(), one + 1 - header.size()) + text.substr(two + 1);
  WriteFileAtomically(s.dir / "results" / "joints.csv", [&](std::ostream& out) { out << text; });
  try {
    DigestTake(s.files, {});
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("joints.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("frame 1 where frame 0 was expected"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hamilton::report
