// The hard capture conditions: static reflections, merges as a detector sees them, long
// occlusions, and the truth file of centroid kinds.
#include "synthetic/capture_artifacts.h"

#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "synthetic/capture.h"
#include "synthetic/motion.h"
#include "synthetic/rig_generator.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

struct Scene {
  Rig rig = GenerateSyntheticRig({}, 5);
  Humanoid humanoid;
  std::vector<SkeletonPose> poses;
  explicit Scene(int frames) {
    WalkOptions walk;
    HumanoidOptions options;
    options.root_xy = WalkStartXy(walk);
    humanoid = MakeHumanoid(options);
    poses = GenerateWalk(humanoid, walk, 120.0, frames);
  }
};

TEST(CaptureArtifacts, LongOcclusionsLieInsideTheTakeAfterItsFirstQuarter) {
  Rng rng(3);
  const std::vector<LongOcclusion> occlusions =
      ScheduleLongOcclusions(50, 30, 120, 45, 8, 480, &rng);
  ASSERT_EQ(occlusions.size(), 50u);
  for (const LongOcclusion& o : occlusions) {
    EXPECT_GE(o.first_frame, 120);
    EXPECT_LT(o.last_frame, 480);
    EXPECT_GE(o.last_frame - o.first_frame + 1, 30);
    EXPECT_LE(o.last_frame - o.first_frame + 1, 120);
    EXPECT_TRUE(o.marker >= 0 && o.marker < 45 && o.camera >= 0 && o.camera < 8);
    EXPECT_FALSE(HiddenByLongOcclusion({o}, o.camera, o.marker, o.first_frame));
    EXPECT_TRUE(HiddenByLongOcclusion({o}, (o.camera + 1) % 8, o.marker, o.last_frame));
    EXPECT_FALSE(HiddenByLongOcclusion({o}, (o.camera + 1) % 8, o.marker, o.last_frame + 1));
  }
  EXPECT_TRUE(ScheduleLongOcclusions(0, 30, 120, 45, 8, 480, &rng).empty());
}

TEST(CaptureArtifacts, OverlappingBlobsMergeAtTheirAreaWeightedCentre) {
  std::vector<ImageBlob> blobs = {{Eigen::Vector2d(100.0, 100.0), 2.0, 0},
                                  {Eigen::Vector2d(103.0, 100.0), 1.0, 1},  // touches (3 = 2 + 1)
                                  {Eigen::Vector2d(200.0, 50.0), 2.0, 2},
                                  {Eigen::Vector2d(202.5, 50.0), 1.0, 3}};  // 2.5 < 3: merges
  MergeOverlappingBlobs(&blobs, -9);
  ASSERT_EQ(blobs.size(), 3u);
  EXPECT_EQ(blobs[0].source, 0);
  EXPECT_EQ(blobs[1].source, 1);
  EXPECT_EQ(blobs[2].source, -9);
  // Weights 4 and 1 (radius squared): x = (4 * 200 + 202.5) / 5.
  EXPECT_NEAR(blobs[2].pixel.x(), 200.5, 1e-12);
  EXPECT_NEAR(blobs[2].pixel.y(), 50.0, 1e-12);
}

TEST(CaptureArtifacts, AHardTakeHoldsEveryKindWhereItShould) {
  const Scene scene(240);
  CaptureOptions options;
  options.reflections_per_camera = 3;
  options.reflection_presence = 0.9;
  options.ghosts_per_frame = 1.0;
  options.merge_overlapping = true;
  options.long_occlusions = 3;
  options.long_occlusion_min_frames = 60;
  options.long_occlusion_max_frames = 120;
  const CaptureTake take = GenerateCaptureTake(scene.rig, scene.humanoid, scene.poses, options, 4);
  const std::vector<std::vector<Centroid>> reflections =
      GenerateCaptureReflections(scene.rig, 3, options.reflection_radius_px, 4);
  std::map<int, long> kinds;
  for (size_t c = 0; c < take.source.size(); ++c)
    for (int f = 0; f < take.num_frames; ++f)
      for (size_t k = 0; k < take.source[c][f].size(); ++k) {
        const int source = take.source[c][f][k];
        ++kinds[source < 0 ? source : 0];
        if (source != kReflectionCentroid) continue;
        // A reflection is at one of its camera's fixed pixels (plus centroid noise).
        double nearest = 1e9;
        for (const Centroid& r : reflections[c])
          nearest = std::min(nearest, (r.pixel - take.centroids[c].frames[f][k].pixel).norm());
        EXPECT_LT(nearest, 6.0 * options.noise_px);
      }
  const double camera_frames = static_cast<double>(take.source.size()) * take.num_frames;
  // 3 reflections in 90 % of frames, less the few that merged with something.
  EXPECT_NEAR(kinds[kReflectionCentroid] / camera_frames, 2.7, 0.15);
  EXPECT_NEAR(kinds[kGhostCentroid] / camera_frames, 1.0, 0.15);
  EXPECT_GT(kinds[kMergedCentroid], 0);
  // The long occlusions: no scheduled marker is seen by more than one camera.
  Rng rng = Rng::Stream(4, "capture_long_occlusions");
  const std::vector<LongOcclusion> occlusions =
      ScheduleLongOcclusions(3, 60, 120, take.num_markers,
                             static_cast<int>(scene.rig.cameras.size()), take.num_frames, &rng);
  for (const LongOcclusion& o : occlusions)
    for (int f = o.first_frame; f <= o.last_frame; ++f)
      EXPECT_LE(take.cameras_seeing[static_cast<size_t>(f) * take.num_markers + o.marker], 1);
}

TEST(CaptureArtifacts, CentroidKindsFileListsEveryCentroidInOrder) {
  Skeleton skeleton;
  skeleton.markers.push_back({"LASI", 0, Eigen::Vector3d::Zero()});
  const std::filesystem::path path = testing::TempDir() / "cam_01.csv";
  WriteCentroidKindsCsv(path, skeleton,
                        {{0, kGhostCentroid}, {}, {kReflectionCentroid, kMergedCentroid}});
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text,
            "frame,index,kind,marker\n0,0,marker,LASI\n0,1,ghost,\n2,0,reflection,\n"
            "2,1,merged,\n");
}

}  // namespace
}  // namespace hamilton
