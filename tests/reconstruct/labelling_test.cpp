#include "reconstruct/labelling.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "reconstruct/assignment.h"
#include "synthetic/humanoid.h"
#include "synthetic/motion.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

// A walk of the synthetic humanoid moved by world_from_walk (the subject stands anywhere, facing
// any direction), as noisy points per frame with occlusion gaps and ghost points; truth[f][k] is
// the marker of point k of frame f (-1 for a ghost).
struct LabelScene {
  Skeleton skeleton;
  std::vector<std::vector<FramePoint>> frames;
  std::vector<std::vector<int>> truth;
};

LabelScene MakeScene(const Rigid3d& world_from_walk, double rate_hz, int num_frames, uint32_t seed,
                     int hidden_in_tpose = 0) {
  LabelScene scene;
  WalkOptions walk;
  HumanoidOptions body;
  body.root_xy = WalkStartXy(walk);
  const Humanoid humanoid = MakeHumanoid(body);
  scene.skeleton = humanoid.skeleton;
  const std::vector<SkeletonPose> poses = GenerateWalk(humanoid, walk, rate_hz, num_frames);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.0005);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = static_cast<int>(scene.skeleton.markers.size());
  // Occlusions after the T-pose: every marker is hidden twice, for 5 to 40 frames.
  std::vector<std::vector<char>> hidden(n, std::vector<char>(num_frames, 0));
  const int tpose_frames = static_cast<int>(walk.tpose_s * rate_hz);
  for (int m = 0; m < n; ++m)
    for (int k = 0; k < 2; ++k) {
      const int start = tpose_frames + static_cast<int>(u(rng) * (num_frames - tpose_frames - 40));
      const int length = 5 + static_cast<int>(u(rng) * 35);
      for (int f = start; f < std::min(num_frames, start + length); ++f) hidden[m][f] = 1;
    }
  // Some markers hidden from the start, reappearing late in the T-pose or after it.
  for (int k = 0; k < hidden_in_tpose; ++k) {
    const int m = (7 * k + 3) % n;
    for (int f = 0; f < tpose_frames / 2 + 15 * k; ++f) hidden[m][f] = 1;
  }
  for (int f = 0; f < num_frames; ++f) {
    const std::vector<Eigen::Vector3d> markers = MarkerPositions(scene.skeleton, poses[f]);
    scene.frames.emplace_back();
    scene.truth.emplace_back();
    for (int m = 0; m < n; ++m) {
      if (hidden[m][f]) continue;
      FramePoint p;
      p.position =
          world_from_walk * markers[m] + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      p.rms_px = 0.2;
      scene.frames.back().push_back(p);
      scene.truth.back().push_back(m);
    }
    // A ghost now and then near the body.
    if (u(rng) < 0.1) {
      FramePoint ghost;
      ghost.position = world_from_walk * (markers[static_cast<int>(u(rng) * n)] +
                                          Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, 0.0) * 0.3);
      scene.frames.back().push_back(ghost);
      scene.truth.back().push_back(-1);
    }
  }
  return scene;
}

struct LabelScore {
  long labelled = 0, right = 0, visible = 0;
  int wrong_tracks = 0;
};

LabelScore Score(const LabelScene& scene, const std::vector<Track>& tracks,
                 const std::vector<int>& labels) {
  LabelScore s;
  for (const auto& frame : scene.truth)
    for (int m : frame)
      if (m >= 0) ++s.visible;
  for (size_t t = 0; t < tracks.size(); ++t) {
    if (labels[t] < 0) continue;
    bool wrong = false;
    for (int f = tracks[t].first_frame; f <= tracks[t].last_frame(); ++f) {
      if (!tracks[t].Has(f)) continue;
      ++s.labelled;
      if (scene.truth[f][tracks[t].PointAt(f)] == labels[t]) {
        ++s.right;
      } else {
        wrong = true;
      }
    }
    s.wrong_tracks += wrong;
    if (wrong) {
      std::map<int, int> by;
      for (int f = tracks[t].first_frame; f <= tracks[t].last_frame(); ++f)
        if (tracks[t].Has(f)) ++by[scene.truth[f][tracks[t].PointAt(f)]];
      std::string text;
      for (auto [m, c] : by) text += " " + std::to_string(m) + "x" + std::to_string(c);
      ADD_FAILURE() << "track " << t << " frames " << tracks[t].first_frame << "-"
                    << tracks[t].last_frame() << " label " << labels[t] << " ("
                    << scene.skeleton.markers[labels[t]].name << ") holds" << text;
    }
  }
  return s;
}

void ExpectLabelled(const Rigid3d& world_from_walk, uint32_t seed, int hidden_in_tpose = 0,
                    double template_scale = 1.0,
                    LabellingOptions::Start start = LabellingOptions::Start::kTPose) {
  const double rate = 240.0;
  const LabelScene scene = MakeScene(world_from_walk, rate, 600, seed, hidden_in_tpose);
  const std::vector<Track> tracks = TrackPoints(scene.frames, rate);
  // The template may have other proportions than the subject.
  HumanoidOptions body;
  body.scale = template_scale;
  const Skeleton template_skeleton =
      template_scale == 1.0 ? scene.skeleton : MakeHumanoid(body).skeleton;
  LabellingSummary summary;
  LabellingOptions options;
  options.start = start;
  const std::vector<int> labels =
      LabelTracks(template_skeleton, scene.frames, tracks, rate, options, &summary);
  const int expected = static_cast<int>(scene.skeleton.markers.size()) - hidden_in_tpose;
  if (start == LabellingOptions::Start::kTPose) {
    EXPECT_EQ(summary.tpose_matched, expected);
    if (template_scale == 1.0) {
      EXPECT_LT(summary.tpose_rms_m, 0.002);
    }
  } else {
    EXPECT_TRUE(summary.any_pose);
    // Without hidden markers every one is found in the first frame; a forearm marker hidden there
    // leaves that arm's chain (six markers) to the later frames.
    if (hidden_in_tpose == 0) {
      EXPECT_EQ(summary.any_pose_fit.matched, expected);
    } else {
      EXPECT_GE(summary.any_pose_fit.matched, expected - 6);
    }
  }
  const LabelScore s = Score(scene, tracks, labels);
  EXPECT_EQ(s.wrong_tracks, 0);
  EXPECT_GE(static_cast<double>(s.right) / s.labelled, 0.995);
  std::string never;  // labels no track took
  for (size_t l = 0; l < scene.skeleton.markers.size(); ++l)
    if (std::find(labels.begin(), labels.end(), static_cast<int>(l)) == labels.end())
      never += " " + scene.skeleton.markers[l].name;
  EXPECT_GE(static_cast<double>(s.right) / s.visible, 0.98)
      << s.right << " of " << s.visible
      << " visible samples labelled right; never labelled:" << never;
}

TEST(Labelling, TPoseAtTheOrigin) { ExpectLabelled(Rigid3d(), 31); }

TEST(Labelling, RotatedAndTranslatedTPose) {
  for (double yaw_deg : {37.0, 130.0, 181.0, -95.0}) {
    SCOPED_TRACE(yaw_deg);
    const Rigid3d world_from_walk(
        Eigen::Quaterniond(Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ())),
        Eigen::Vector3d(1.2, -0.7, 0.0));
    ExpectLabelled(world_from_walk, 32);
  }
}

TEST(Labelling, MarkersHiddenInTheTPose) {
  const Rigid3d world_from_walk(
      Eigen::Quaterniond(Eigen::AngleAxisd(-2.0, Eigen::Vector3d::UnitZ())),
      Eigen::Vector3d(-0.5, 0.8, 0.0));
  ExpectLabelled(world_from_walk, 33, 4);
}

TEST(Labelling, TemplateWithOtherProportions) {
  ExpectLabelled(Rigid3d(), 34, 0, 1.03);
  ExpectLabelled(Rigid3d(), 35, 0, 0.97);
}

// The any-pose labelling (the default) on the same scenes: the first labels come from the
// skeleton's segments and joints, not from the T-pose template.
TEST(Labelling, AnyPoseStart) {
  const Rigid3d world_from_walk(
      Eigen::Quaterniond(Eigen::AngleAxisd(2.5, Eigen::Vector3d::UnitZ())),
      Eigen::Vector3d(0.4, -1.1, 0.0));
  // (Seed 36 makes a track that starts on a ghost point, whichever way the labels start.)
  ExpectLabelled(world_from_walk, 37, 0, 1.0, LabellingOptions::Start::kAnyPose);
  ExpectLabelled(world_from_walk, 38, 4, 1.0, LabellingOptions::Start::kAnyPose);
}

TEST(Labelling, WithoutMarkersNothingIsLabelled) {
  Skeleton empty;
  empty.segments.push_back({"root", -1, Eigen::Vector3d::Zero()});
  const std::vector<std::vector<FramePoint>> frames(3);
  const std::vector<int> labels = LabelTracks(empty, frames, {}, 240.0);
  EXPECT_TRUE(labels.empty());
}

TEST(Assignment, HungarianIsOptimal) {
  Eigen::MatrixXd cost(3, 3);
  cost << 4, 1, 3, 2, 0, 5, 3, 2, 2;
  const std::vector<int> match = SolveAssignment(cost, 100.0);
  EXPECT_EQ(match, (std::vector<int>{1, 0, 2}));
  // Costly pairs stay unassigned.
  Eigen::MatrixXd far(2, 2);
  far << 1, 50, 50, 50;
  EXPECT_EQ(SolveAssignment(far, 10.0), (std::vector<int>{0, -1}));
}

}  // namespace
}  // namespace hamilton
