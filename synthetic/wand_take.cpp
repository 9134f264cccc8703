#include "synthetic/wand_take.h"

#include <cmath>
#include <stdexcept>

#include "core/error.h"
#include "synthetic/motion.h"
#include "synthetic/random.h"

namespace hamilton {

namespace {

struct WandKey {
  Eigen::Vector3d middle;     // world, metres
  Eigen::Vector3d direction;  // unit, from the first marker to the last
};

std::vector<WandKey> WandKeys(const WandTakeOptions& options, Rng* rng) {
  const int num_keys = options.num_frames / options.frames_per_key + 2;
  std::vector<WandKey> keys;
  for (int k = 0; k < num_keys; ++k) {
    const double r = options.volume_radius_m * std::sqrt(rng->Uniform());
    const double phi = rng->Uniform(0.0, 2.0 * M_PI);
    const Eigen::Vector3d middle(options.volume_center.x() + r * std::cos(phi),
                                 options.volume_center.y() + r * std::sin(phi),
                                 rng->Uniform(options.height_min_m, options.height_max_m));
    Eigen::Vector3d direction = rng->UnitVector();
    // Successive keys turn by less than 90 degrees, as a hand waving the wand does.
    if (!keys.empty() && direction.dot(keys.back().direction) < 0.0) direction = -direction;
    keys.push_back({middle, direction});
  }
  return keys;
}

}  // namespace

std::vector<double> StandardWandMarkers(int num_markers) {
  switch (num_markers) {
    case 1:
      return {0.0};
    case 2:
      return {0.0, 0.50};
    case 3:
      return {0.0, 0.12, 0.50};
    default:
      throw std::invalid_argument("StandardWandMarkers: 1, 2 or 3 markers");
  }
}

std::string WandTakeOptions::Check() const {
  if (markers_m.empty()) return "markers_m needs at least one marker";
  for (size_t i = 1; i < markers_m.size(); ++i)
    if (!(markers_m[i] > markers_m[i - 1])) return "markers_m must be strictly increasing";
  if (num_frames < 1) return "num_frames must be at least 1";
  if (frames_per_key < 1) return "frames_per_key must be at least 1";
  if (!(volume_radius_m >= 0.0)) return "volume_radius_m must not be negative";
  if (!(height_min_m > 0.0 && height_max_m >= height_min_m))
    return "need 0 < height_min_m <= height_max_m";
  const std::string problem = blobs.Check();
  return problem.empty() ? "" : "blobs: " + problem;
}

WandTake GenerateWandTake(const Rig& rig, const WandTakeOptions& options, uint64_t seed) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "WandTakeOptions: " + problem);
  CheckArgument(!rig.cameras.empty(), "GenerateWandTake: the rig has no cameras");
  Rng motion = Rng::Stream(seed, "wand_motion");
  Rng room = Rng::Stream(seed, "wand_reflections");
  Rng noise = Rng::Stream(seed, "wand_blobs");
  const std::vector<WandKey> keys = WandKeys(options, &motion);
  const double middle_m = 0.5 * (options.markers_m.front() + options.markers_m.back());

  WandTake take;
  const size_t num_cameras = rig.cameras.size();
  for (const Camera& camera : rig.cameras)
    take.reflections.push_back(GenerateReflections(camera, options.blobs, &room));
  take.centroids.resize(num_cameras);
  take.source.resize(num_cameras);
  for (size_t c = 0; c < num_cameras; ++c) {
    take.centroids[c].frames.resize(options.num_frames);
    take.source[c].resize(options.num_frames);
  }
  for (int frame = 0; frame < options.num_frames; ++frame) {
    const int k = frame / options.frames_per_key;
    const double s =
        Smoothstep(static_cast<double>(frame % options.frames_per_key) / options.frames_per_key);
    const Eigen::Vector3d middle = (1.0 - s) * keys[k].middle + s * keys[k + 1].middle;
    const Eigen::Vector3d direction =
        ((1.0 - s) * keys[k].direction + s * keys[k + 1].direction).normalized();
    std::vector<Eigen::Vector3d>& markers = take.markers_in_world.emplace_back();
    for (double d : options.markers_m) markers.push_back(middle + (d - middle_m) * direction);
    for (size_t c = 0; c < num_cameras; ++c)
      take.centroids[c].frames[frame] =
          ImageMarkerBlobs(rig.cameras[c], markers, take.reflections[c], options.blobs, &noise,
                           &take.source[c][frame]);
  }
  return take;
}

std::vector<CameraCentroids> GenerateLFrameTake(
    const Rig& rig, const std::vector<Eigen::Vector3d>& markers_in_world, int num_frames,
    const std::vector<std::vector<Centroid>>& reflections, const MarkerBlobOptions& options,
    uint64_t seed) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "MarkerBlobOptions: " + problem);
  CheckArgument(num_frames >= 1, "GenerateLFrameTake: num_frames must be at least 1");
  CheckArgument(reflections.size() == rig.cameras.size(),
                "GenerateLFrameTake: one reflection list per camera");
  // The L-frame lies still: no marker is lost at random while nothing moves.
  MarkerBlobOptions still = options;
  still.dropout = 0.0;
  Rng noise = Rng::Stream(seed, "lframe_blobs");
  std::vector<CameraCentroids> take(rig.cameras.size());
  for (size_t c = 0; c < rig.cameras.size(); ++c) {
    take[c].frames.resize(num_frames);
    for (int f = 0; f < num_frames; ++f)
      take[c].frames[f] =
          ImageMarkerBlobs(rig.cameras[c], markers_in_world, reflections[c], still, &noise);
  }
  return take;
}

}  // namespace hamilton
