// Whole synthetic sessions: the folder reads back through the core readers, and the seed decides
// every byte.
#include "synthetic/synthetic_session.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/subject_io.h"
#include "core/io/text_io.h"
#include "core/io/trc.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// Every file of a folder, by relative path.
std::map<std::string, std::string> Contents(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file())
      files[fs::relative(entry.path(), dir).string()] = Slurp(entry.path());
  return files;
}

TEST(SyntheticSession, TinyPresetWritesAFolderTheReadersRead) {
  const fs::path dir = testing::TempDir() / "tiny";
  const SyntheticSession session = GenerateSyntheticSession(SyntheticPreset("tiny"));
  const SyntheticWriteSummary summary = WriteSyntheticSession(session, dir);
  const SessionPaths paths(dir);

  const SessionConfig config = ReadSessionToml(paths.session_toml());
  EXPECT_EQ(config.name, "tiny");
  EXPECT_EQ(config.rate_hz, 120.0);
  EXPECT_EQ(config.frames, 120);
  ASSERT_EQ(config.cameras.size(), 6u);
  EXPECT_EQ(config.cameras[0], "cam_01");
  EXPECT_EQ(config.image_size[0], 1280);
  EXPECT_EQ(config.image_size[1], 1024);
  ASSERT_TRUE(config.board.has_value());
  EXPECT_EQ(config.board->type, BoardType::kCharuco);
  EXPECT_EQ(config.board->cols, 8);
  EXPECT_EQ(config.board->rows, 6);
  EXPECT_DOUBLE_EQ(config.board->square_m, 0.10);
  EXPECT_DOUBLE_EQ(config.board->marker_m, 0.075);
  EXPECT_FALSE(fs::exists(paths.rig_toml())) << "the true rig must stay in truth/";

  const Rig rig = ReadRigToml(paths.truth() / "rig.toml");
  ASSERT_EQ(rig.cameras.size(), 6u);
  for (size_t c = 0; c < rig.cameras.size(); ++c) {
    EXPECT_EQ(rig.cameras[c].name, session.rig.cameras[c].name);
    for (int k = 0; k < kNumIntrinsics; ++k)
      EXPECT_NEAR(rig.cameras[c].intrinsics[k], session.rig.cameras[c].intrinsics[k], 1e-9);
    EXPECT_LT((rig.cameras[c].CenterInWorld() - session.rig.cameras[c].CenterInWorld()).norm(),
              1e-9);
  }

  // The true skeleton stays in truth/: the subject is calibrated from the static take, which
  // session.toml [subject] names with the model, and subject.toml's measurements.
  EXPECT_FALSE(fs::exists(paths.skeleton_toml())) << "the true skeleton must stay in truth/";
  const Skeleton skeleton = ReadSkeletonToml(paths.truth() / "skeleton.toml");
  EXPECT_EQ(skeleton.Check(), "");
  EXPECT_EQ(skeleton.segments.size(), 22u);
  EXPECT_EQ(skeleton.markers.size(), 45u);
  ASSERT_TRUE(config.subject.has_value());
  EXPECT_EQ(config.subject->model, "humanoid");
  EXPECT_EQ(config.subject->static_take, "static");
  const SubjectMeasurements subject = ReadSubjectToml(paths.subject_toml());
  for (const SubjectValue& v : {*subject.Find("Height"), *subject.Find("LeftKneeWidth")})
    EXPECT_GT(v.value, 50.0);
  ASSERT_EQ(session.static_poses.size(), 120u);  // 1 s at 120 Hz
  const CameraCentroids still = ReadCentroidCsv(paths.static_csv("static", "cam_01"), 0);
  EXPECT_EQ(still.frames.size(), 120u);
  const JointsTake static_joints = ReadJointsCsv(paths.truth() / "static_joints.csv");
  EXPECT_EQ(static_joints.poses.size(), 120u);

  size_t centroids = 0, corners = 0;
  for (size_t c = 0; c < config.cameras.size(); ++c) {
    const std::string& name = config.cameras[c];
    const CameraCentroids read = ReadCentroidCsv(paths.capture_csv(name), config.frames);
    ASSERT_EQ(read.frames.size(), 120u);
    for (int f = 0; f < config.frames; ++f) {
      ASSERT_EQ(read.frames[f].size(), session.capture.centroids[c].frames[f].size());
      for (size_t r = 0; r < read.frames[f].size(); ++r)
        EXPECT_LT(
            (read.frames[f][r].pixel - session.capture.centroids[c].frames[f][r].pixel).norm(),
            1e-6);
      centroids += read.frames[f].size();
    }
    const CameraCorners calibration = ReadCornersCsv(paths.calibration_corners(name));
    for (const auto& frame : calibration.frames) corners += frame.size();
    const CameraCorners floor = ReadCornersCsv(paths.floor_corners(name));
    ASSERT_EQ(floor.frames.size(), static_cast<size_t>(session.options.calibration.floor_frames));
    for (const auto& frame : floor.frames) EXPECT_GE(frame.size(), 6u);
  }
  EXPECT_EQ(centroids, summary.centroids);
  EXPECT_EQ(corners, summary.corners);

  const MarkerTrajectories markers = ReadTrc(paths.truth() / "markers.trc");
  EXPECT_EQ(markers.num_frames, 120);
  ASSERT_EQ(markers.num_markers(), 45);
  EXPECT_EQ(markers.labels[0], "LFHD");
  for (int f = 0; f < markers.num_frames; f += 17)
    for (int m = 0; m < markers.num_markers(); ++m)
      EXPECT_LT((markers.At(f, m) - session.markers.At(f, m)).norm(), 1e-8);

  const JointsTake joints = ReadJointsCsv(paths.truth() / "joints.csv");
  ASSERT_EQ(joints.poses.size(), 120u);
  ASSERT_EQ(joints.segments.size(), 22u);
  EXPECT_EQ(joints.segments[0], "pelvis");
  for (size_t f = 0; f < joints.poses.size(); f += 13) {
    EXPECT_LT((joints.poses[f].root_translation - session.poses[f].root_translation).norm(), 1e-9);
    for (size_t s = 0; s < 22; ++s)
      EXPECT_GT(std::abs(joints.poses[f].rotations[s].dot(session.poses[f].rotations[s])),
                1.0 - 1e-12);
  }

  // visibility.csv: one row per frame and marker, matching the capture take.
  std::istringstream visibility(Slurp(paths.truth() / "visibility.csv"));
  std::string line;
  std::getline(visibility, line);
  EXPECT_EQ(line, "frame,marker,cameras");
  size_t rows = 0;
  while (std::getline(visibility, line)) ++rows;
  EXPECT_EQ(rows, 120u * 45u);
  std::printf(
      "tiny: %zu files, %.2f MB, %zu centroids, %zu corners, seen by >= 2 cameras %.2f %%\n",
      summary.files, summary.bytes / 1e6, summary.centroids, summary.corners,
      100.0 * session.capture.ShareSeenBy(2));
  EXPECT_GT(session.capture.ShareSeenBy(2), 0.95);
}

TEST(SyntheticSession, TPoseFramesAreTheRestPose) {
  const SyntheticSession session = GenerateSyntheticSession(SyntheticPreset("tiny"));
  const SkeletonPose rest = SkeletonPose::Rest(session.humanoid.skeleton);
  const int tpose_frames = static_cast<int>(session.options.walk.tpose_s * session.options.rate_hz);
  ASSERT_GE(tpose_frames, 25);
  for (int f = 0; f < tpose_frames; ++f) {
    EXPECT_EQ(session.poses[f].root_translation, rest.root_translation);
    for (const Eigen::Quaterniond& q : session.poses[f].rotations)
      EXPECT_EQ(q.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  }
  EXPECT_NE(session.poses.back().root_translation, rest.root_translation);
}

// motion_start_s cuts the motion's first seconds: the take starts in motion, its first frame the
// motion's frame at that time, and no frame is the rest pose.
TEST(SyntheticSession, StartInMotion) {
  SyntheticSessionOptions options = SyntheticPreset("tiny");
  const SyntheticSession from_start = GenerateSyntheticSession(options);
  options.motion_start_s = 0.5;
  const SyntheticSession later = GenerateSyntheticSession(options);
  ASSERT_EQ(later.poses.size(), from_start.poses.size());
  const int skipped = 60;  // 0.5 s at 120 Hz
  for (size_t j = 0; j < later.poses[0].rotations.size(); ++j)
    EXPECT_NEAR(later.poses[0].rotations[j].angularDistance(from_start.poses[skipped].rotations[j]),
                0.0, 1e-12);
  EXPECT_EQ(later.poses[0].root_translation, from_start.poses[skipped].root_translation);
  options.motion_start_s = 1.0;
  const SyntheticSession moving = GenerateSyntheticSession(options);
  // The arms hang down (78 degrees from the T-pose) from the end of the blend on.
  const int upperarm = *moving.humanoid.skeleton.FindSegment("upperarm_l");
  for (const SkeletonPose& pose : moving.poses)
    EXPECT_GT(pose.rotations[upperarm].angularDistance(Eigen::Quaterniond::Identity()), 1.0);
  options.motion_start_s = -1.0;
  EXPECT_FALSE(options.Check().empty());
}

TEST(SyntheticSession, SameSeedSameBytesOtherSeedOtherBytes) {
  const fs::path root = testing::TempDir();
  SyntheticSessionOptions options = SyntheticPreset("tiny");
  options.duration_s = 0.5;
  options.calibration.num_frames = 20;
  WriteSyntheticSession(GenerateSyntheticSession(options), root / "a");
  WriteSyntheticSession(GenerateSyntheticSession(options), root / "b");
  options.seed = 2;
  WriteSyntheticSession(GenerateSyntheticSession(options), root / "c");
  const auto a = Contents(root / "a"), b = Contents(root / "b"), c = Contents(root / "c");
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b);
  for (const char* file :
       {"capture/cam_01.csv", "calibration/cam_01.corners.csv", "truth/rig.toml"}) {
    ASSERT_TRUE(a.count(file) && c.count(file)) << file;
    EXPECT_NE(a.at(file), c.at(file)) << file;
  }
}

TEST(SyntheticSession, PresetsAndOptions) {
  EXPECT_EQ(SyntheticPreset("small").rig.num_cameras, 8);
  EXPECT_EQ(SyntheticPreset("small").NumFrames(), 480);
  EXPECT_EQ(SyntheticPreset("tiny").NumFrames(), 120);
  for (const auto& [name, description] : SyntheticPresets())
    EXPECT_EQ(SyntheticPreset(name).Check(), "") << name;
  try {
    SyntheticPreset("huge");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tiny, small"), std::string::npos) << e.what();
  }
  SyntheticSessionOptions options;
  options.capture.noise_px = -1.0;
  EXPECT_NE(options.Check(), "");
  EXPECT_THROW(GenerateSyntheticSession(options), std::invalid_argument);
}

TEST(SyntheticSession, SmallPresetIsTheDemo) {
  const SyntheticSession session = GenerateSyntheticSession(SyntheticPreset("small"));
  EXPECT_EQ(session.rig.cameras.size(), 8u);
  EXPECT_EQ(session.config.frames, 480);
  EXPECT_EQ(session.config.rate_hz, 240.0);
  std::printf("small: %zu centroids, seen by >= 2 cameras %.2f %%, >= 3 %.2f %%\n",
              session.capture.NumCentroids(), 100.0 * session.capture.ShareSeenBy(2),
              100.0 * session.capture.ShareSeenBy(3));
  EXPECT_GT(session.capture.ShareSeenBy(2), 0.97);
}

}  // namespace
}  // namespace hamilton

namespace hamilton {
namespace {

// Two subjects (docs/two_subjects.md): the first is the single-subject session's body and motion,
// the second has its own body on the other side of the walk; every marker is in the truth with
// its prefix and each subject has its own static take, measurements and truth folder.
TEST(SyntheticSession, TwoSubjects) {
  SyntheticSessionOptions options = SyntheticPreset("tiny");
  options.duration_s = 0.5;
  options.calibration.num_frames = 20;
  const SyntheticSession one = GenerateSyntheticSession(options);
  options.subjects = 2;
  const SyntheticSession two = GenerateSyntheticSession(options);
  ASSERT_EQ(two.more_subjects.size(), 1u);
  const SyntheticSession::Subject& s2 = two.more_subjects[0];
  EXPECT_EQ(s2.name, "S2");
  // Subject 1 unchanged; subject 2 another body.
  EXPECT_EQ(two.humanoid.skeleton.segments[3].offset_in_parent,
            one.humanoid.skeleton.segments[3].offset_in_parent);
  EXPECT_EQ(two.poses.back().root_translation, one.poses.back().root_translation);
  EXPECT_GT((s2.humanoid.skeleton.segments[3].offset_in_parent -
             one.humanoid.skeleton.segments[3].offset_in_parent)
                .norm(),
            1e-4);
  // Half a turn about the volume centre: the pelvises stay at least 1.5 m apart.
  for (size_t f = 0; f < two.poses.size(); ++f)
    EXPECT_GT((two.poses[f].root_translation - s2.poses[f].root_translation).head<2>().norm(), 1.5)
        << f;
  const size_t n = one.humanoid.skeleton.markers.size();
  ASSERT_EQ(two.marker_set.markers.size(), 2 * n);
  EXPECT_EQ(two.markers.labels[0], "S1:" + one.markers.labels[0]);
  EXPECT_EQ(two.markers.labels[n], "S2:" + one.markers.labels[0]);
  EXPECT_EQ(two.capture.num_markers, static_cast<int>(2 * n));
  EXPECT_FALSE(two.config.subject.has_value());
  ASSERT_EQ(two.config.subjects.size(), 2u);
  EXPECT_EQ(two.config.subjects[1].static_take, "static_S2");
  // Subject 2's markers are seen.
  long seen = 0;
  for (int f = 0; f < two.capture.num_frames; ++f)
    for (size_t m = n; m < 2 * n; ++m) seen += two.capture.cameras_seeing[f * 2 * n + m] >= 2;
  EXPECT_GT(seen, static_cast<long>(0.9 * n * two.capture.num_frames));

  const fs::path dir = testing::TempDir();
  WriteSyntheticSession(two, dir);
  for (const char* file : {"static_S1/cam_01.csv", "static_S2/cam_01.csv", "subject_S1.toml",
                           "subject_S2.toml", "truth/S1/skeleton.toml", "truth/S2/joints.csv",
                           "truth/S2/static_joints.csv", "truth/markers.trc"})
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  EXPECT_FALSE(fs::exists(dir / "subject.toml"));
  EXPECT_FALSE(fs::exists(dir / "truth" / "skeleton.toml"));
  const SessionConfig config = ReadSessionToml(dir / "session.toml");
  ASSERT_EQ(config.subjects.size(), 2u);
  EXPECT_EQ(config.subjects[0].prefix, "S1");
  EXPECT_EQ(ReadTrc(dir / "truth" / "markers.trc").labels, two.markers.labels);
  EXPECT_EQ(ReadSkeletonToml(dir / "truth" / "S2" / "skeleton.toml").markers.size(), n);
  options.subjects = 5;
  EXPECT_FALSE(options.Check().empty());
}

}  // namespace
}  // namespace hamilton
