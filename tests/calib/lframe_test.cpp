// RigFromWorldByLFrame on an L-frame take of the synthetic generator seen by a rig given in another
// frame: the transform comes back within the noise; reflections and stray blobs do not matter;
// LFrameScale gives a rig of unknown scale its scale.
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "calib/wand/lframe.h"
#include "core/error.h"
#include "core/rotation/conversions.h"
#include "synthetic/rig_generator.h"
#include "synthetic/wand_take.h"

namespace hamilton {
namespace {

const std::vector<Eigen::Vector3d> kLayout = {
    {0.0, 0.0, 0.012}, {0.20, 0.0, 0.012}, {0.45, 0.0, 0.012}, {0.0, 0.30, 0.012}};

TEST(LFrame, RecoversTheWorldFrame) {
  const Rig truth = GenerateSyntheticRig({}, 11);
  MarkerBlobOptions blobs;  // 0.2 px noise, 3 reflections per camera, 0.3 spurious blobs a frame
  Rng rng(11);
  std::vector<std::vector<Centroid>> reflections;
  for (const Camera& camera : truth.cameras)
    reflections.push_back(GenerateReflections(camera, blobs, &rng));
  const std::vector<CameraCentroids> take =
      GenerateLFrameTake(truth, kLayout, 60, reflections, blobs, 11);
  // The rig as a calibration leaves it: in the frame of some camera, here an arbitrary one.
  const Rigid3d rig_from_world(
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())),
      Eigen::Vector3d(0.4, -1.2, 3.1));
  std::vector<Camera> cameras = truth.cameras;
  for (Camera& camera : cameras)
    camera.cam_from_world = camera.cam_from_world * rig_from_world.Inverse();
  const std::vector<ReflectionMask> masks(cameras.size());  // unmasked: reflections stay steady
  LFrameSummary summary;
  const Rigid3d found = RigFromWorldByLFrame(cameras, std::vector<bool>(cameras.size(), true), take,
                                             masks, kLayout, "lframe", {}, &summary);
  EXPECT_LT((found.translation - rig_from_world.translation).norm(), 1e-3);
  EXPECT_LT(AngularDistance(found.rotation, rig_from_world.rotation), 1e-3);
  ASSERT_EQ(summary.cameras_per_marker.size(), 4u);
  for (int n : summary.cameras_per_marker) EXPECT_GE(n, 3);
  EXPECT_LT(summary.rms_fit_m, 1e-3);
  // The steady blobs behind the match: at most one per camera and marker, each the mean of its
  // frames, within 5 sigma of the mean's noise (0.2 px / sqrt(frames) per axis; the Rayleigh tail
  // beyond 5 sigma is exp(-12.5)) of the truth.
  ASSERT_GE(summary.sightings.size(), 3u * 4u);
  std::set<std::pair<int, int>> seen;
  for (const LFrameSighting& s : summary.sightings) {
    EXPECT_TRUE(seen.insert({s.camera, s.marker}).second) << s.camera << " " << s.marker;
    EXPECT_GE(s.frames, 30);
    const Eigen::Vector2d truth_pixel = *truth.cameras[s.camera].Project(kLayout[s.marker]);
    EXPECT_LT((s.pixel - truth_pixel).norm(), 5.0 * blobs.noise_px / std::sqrt(s.frames))
        << s.camera << " " << s.marker;
  }
}

// A rig of unknown scale (a one-marker wand's): the L-frame's distances give it. The tolerance:
// each steady blob averages 60 frames of 0.2 px noise, which at 5 m with f ~ 1150 px moves a
// marker by 0.2 / sqrt(60) / 1150 * 5 m ~ 0.11 mm in one view; three of those over the shortest
// distance of the layout (0.2 m) bounds the relative error of the scale.
TEST(LFrame, GivesARigOfUnknownScaleItsScale) {
  const Rig truth = GenerateSyntheticRig({}, 11);
  MarkerBlobOptions blobs;
  Rng rng(11);
  std::vector<std::vector<Centroid>> reflections;
  for (const Camera& camera : truth.cameras)
    reflections.push_back(GenerateReflections(camera, blobs, &rng));
  const int frames = 60;
  const std::vector<CameraCentroids> take =
      GenerateLFrameTake(truth, kLayout, frames, reflections, blobs, 11);
  for (double units_per_m : {0.27, 1.0, 2.5}) {
    std::vector<Camera> cameras = truth.cameras;
    for (Camera& camera : cameras) camera.cam_from_world.translation *= units_per_m;
    const double scale =
        LFrameScale(cameras, std::vector<bool>(cameras.size(), true), take,
                    std::vector<ReflectionMask>(cameras.size()), kLayout, "lframe", {});
    const double tolerance = 3.0 * blobs.noise_px / std::sqrt(frames) / 1150.0 * 5.0 / 0.2;
    EXPECT_NEAR(scale * units_per_m, 1.0, tolerance) << units_per_m;
  }
}

TEST(LFrame, NoMatchingLayoutNamesTheFile) {
  const Rig truth = GenerateSyntheticRig({}, 12);
  MarkerBlobOptions blobs;
  blobs.spurious_per_frame = 0.0;
  const std::vector<std::vector<Centroid>> none(truth.cameras.size());
  const std::vector<CameraCentroids> take = GenerateLFrameTake(truth, kLayout, 10, none, blobs, 12);
  const std::vector<Eigen::Vector3d> other = {{0, 0, 0}, {0.6, 0, 0}, {0, 0.6, 0}};
  try {
    RigFromWorldByLFrame(truth.cameras, std::vector<bool>(truth.cameras.size(), true), take,
                         std::vector<ReflectionMask>(truth.cameras.size()), other, "lframe/", {});
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "lframe/");
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos);
  }
}

}  // namespace
}  // namespace hamilton
