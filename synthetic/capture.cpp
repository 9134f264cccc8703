#include "synthetic/capture.h"

#include <cmath>
#include <numeric>

#include "core/error.h"
#include "synthetic/capture_artifacts.h"
#include "synthetic/random.h"
#include "synthetic/rig_generator.h"

namespace hamilton {

namespace {

using Blob = ImageBlob;

// Merges blobs closer than `distance` (transitively) into one at their mean, marked
// kMergedCentroid.
std::vector<Blob> MergeBlobs(std::vector<Blob> blobs, double distance) {
  const size_t n = blobs.size();
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  bool any = false;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if ((blobs[i].pixel - blobs[j].pixel).squaredNorm() < distance * distance) {
        parent[find(static_cast<int>(i))] = find(static_cast<int>(j));
        any = true;
      }
  if (!any) return blobs;
  std::vector<Blob> merged;
  std::vector<int> count(n, 0);
  std::vector<Blob> sum(n, Blob{Eigen::Vector2d::Zero(), 0.0, 0});
  for (size_t i = 0; i < n; ++i) {
    const int root = find(static_cast<int>(i));
    sum[root].pixel += blobs[i].pixel;
    sum[root].radius = std::max(sum[root].radius, blobs[i].radius);
    sum[root].source = blobs[i].source;
    ++count[root];
  }
  for (size_t i = 0; i < n; ++i) {
    if (count[i] == 0) continue;
    Blob b = sum[i];
    b.pixel /= count[i];
    if (count[i] > 1) b.source = kMergedCentroid;
    merged.push_back(b);
  }
  return merged;
}

// The markers and the body capsules of one frame, world frame, metres.
struct BodyInWorld {
  std::vector<Eigen::Vector3d> markers;
  std::vector<WorldCapsule> capsules;

  // Every performer's markers and capsules in frame `frame`, performer after performer.
  BodyInWorld(const std::vector<Performer>& performers, int frame) {
    for (const Performer& performer : performers) {
      const Humanoid& humanoid = *performer.humanoid;
      const std::vector<Rigid3d> world_from_segment =
          ForwardKinematics(humanoid.skeleton, (*performer.poses)[frame]);
      for (const MarkerAttachment& m : humanoid.skeleton.markers)
        markers.push_back(world_from_segment[m.segment] * m.offset_in_segment);
      const std::vector<WorldCapsule> body = CapsulesInWorld(humanoid, world_from_segment);
      capsules.insert(capsules.end(), body.begin(), body.end());
    }
  }
};

// Random occlusion: a two-state Markov chain per camera and marker with a stationary start;
// P(hidden -> visible) = 1 / run, P(visible -> hidden) chosen so that the hidden share is `share`.
class DropoutChains {
 public:
  DropoutChains(int num_cameras, int num_markers, double share, double mean_run, Rng* rng)
      : num_markers_(num_markers),
        p_recover_(1.0 / mean_run),
        p_hide_(share / (1.0 - share) / mean_run),
        rng_(rng),
        hidden_(static_cast<size_t>(num_cameras) * num_markers) {
    for (uint8_t& h : hidden_) h = rng_->Bernoulli(share) ? 1 : 0;
  }
  // Advances the chain of (camera, marker) to the next frame (unless frame 0) and says whether the
  // marker is hidden from the camera in that frame.
  bool Hidden(int camera, int marker, int frame) {
    uint8_t& h = hidden_[static_cast<size_t>(camera) * num_markers_ + marker];
    if (frame > 0)
      h = h ? (rng_->Bernoulli(p_recover_) ? 0 : 1) : (rng_->Bernoulli(p_hide_) ? 1 : 0);
    return h != 0;
  }

 private:
  int num_markers_;
  double p_recover_, p_hide_;
  Rng* rng_;
  std::vector<uint8_t> hidden_;
};

// The blobs of the markers that camera `c` sees in `frame` (before merging and noise).
std::vector<Blob> VisibleBlobs(const Camera& camera, int c, int frame, const BodyInWorld& body,
                               const CaptureOptions& options, DropoutChains* dropout,
                               const std::vector<LongOcclusion>& occlusions) {
  const Eigen::Vector3d center = camera.CenterInWorld();
  std::vector<Blob> blobs;
  for (int m = 0; m < static_cast<int>(body.markers.size()); ++m) {
    if (dropout->Hidden(c, m, frame)) continue;
    if (HiddenByLongOcclusion(occlusions, c, m, frame)) continue;
    const Eigen::Vector3d in_cam = camera.cam_from_world * body.markers[m];
    Eigen::Vector2d pixel;
    if (!ProjectsSafely(camera, in_cam, &pixel, options.margin_px)) continue;
    if (options.self_occlusion && Occluded(center, body.markers[m], body.capsules)) continue;
    blobs.push_back({pixel, camera.fx() * options.marker_radius_m / in_cam.z(), m});
  }
  return blobs;
}

// Poisson(ghosts_per_frame) spurious blobs uniform over the image.
void AddGhosts(const Camera& camera, const CaptureOptions& options, Rng* rng,
               std::vector<Blob>* blobs) {
  const int ghosts = options.ghosts_per_frame > 0.0 ? rng->Poisson(options.ghosts_per_frame) : 0;
  for (int g = 0; g < ghosts; ++g)
    blobs->push_back({Eigen::Vector2d(rng->Uniform(0.0, camera.width - 1.0),
                                      rng->Uniform(0.0, camera.height - 1.0)),
                      rng->Uniform(1.5, 5.0), kGhostCentroid});
}

}  // namespace

std::string CaptureOptions::Check() const {
  if (!(noise_px >= 0.0)) return "noise_px must not be negative";
  if (!(marker_radius_m > 0.0)) return "marker_radius_m must be positive";
  if (!(margin_px >= 0.0)) return "margin_px must not be negative";
  if (!(dropout_share >= 0.0 && dropout_share < 1.0)) return "dropout_share must be in [0, 1)";
  if (!(dropout_mean_run_frames >= 1.0)) return "dropout_mean_run_frames must be at least 1";
  if (dropout_share > 0.0 && dropout_share / (1.0 - dropout_share) / dropout_mean_run_frames > 1.0)
    return "dropout_share too high for dropout_mean_run_frames (visible runs would be shorter than "
           "one frame)";
  if (!(merge_distance_px >= 0.0)) return "merge_distance_px must not be negative";
  if (!(ghosts_per_frame >= 0.0 && ghosts_per_frame < 100.0))
    return "ghosts_per_frame must be in [0, 100)";
  if (reflections_per_camera < 0 || reflections_per_camera > 100)
    return "reflections_per_camera must be in [0, 100]";
  if (!(reflection_presence >= 0.0 && reflection_presence <= 1.0))
    return "reflection_presence must be in [0, 1]";
  if (!(reflection_radius_px > 0.0)) return "reflection_radius_px must be positive";
  if (long_occlusions < 0) return "long_occlusions must not be negative";
  if (long_occlusion_min_frames < 1 || long_occlusion_max_frames < long_occlusion_min_frames)
    return "long occlusions need 1 <= long_occlusion_min_frames <= long_occlusion_max_frames";
  for (const LongOcclusion& b : blackouts)
    if (b.marker < 0 || b.first_frame < 0 || b.last_frame < b.first_frame || b.camera != -1)
      return "a blackout needs a marker index, 0 <= first_frame <= last_frame and camera -1";
  return CheckCameraBumps(bumps);
}

double CaptureTake::ShareSeenBy(int n) const {
  if (cameras_seeing.empty()) return 0.0;
  size_t count = 0;
  for (int c : cameras_seeing) count += c >= n ? 1 : 0;
  return static_cast<double>(count) / static_cast<double>(cameras_seeing.size());
}

size_t CaptureTake::NumCentroids() const {
  size_t n = 0;
  for (const CameraCentroids& camera : centroids)
    for (const auto& frame : camera.frames) n += frame.size();
  return n;
}

std::vector<std::vector<Eigen::Vector3d>> MarkerPositionsOverTake(
    const Skeleton& skeleton, const std::vector<SkeletonPose>& poses) {
  std::vector<std::vector<Eigen::Vector3d>> positions;
  positions.reserve(poses.size());
  for (const SkeletonPose& pose : poses) positions.push_back(MarkerPositions(skeleton, pose));
  return positions;
}

CaptureTake GenerateCaptureTake(const Rig& rig, const Humanoid& humanoid,
                                const std::vector<SkeletonPose>& poses,
                                const CaptureOptions& options, uint64_t seed) {
  return GenerateCaptureTake(rig, {Performer{&humanoid, &poses}}, options, seed);
}

CaptureTake GenerateCaptureTake(const Rig& rig, const std::vector<Performer>& performers,
                                const CaptureOptions& options, uint64_t seed) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "CaptureOptions: " + problem);
  CheckArgument(!performers.empty(), "GenerateCaptureTake: no performer");
  int num_markers = 0;
  for (const Performer& performer : performers) {
    for (const SkeletonPose& pose : *performer.poses)
      CheckArgument(pose.rotations.size() == performer.humanoid->skeleton.segments.size(),
                    "GenerateCaptureTake: a pose does not fit the skeleton");
    CheckArgument(performer.poses->size() == performers.front().poses->size(),
                  "GenerateCaptureTake: the performers' motions differ in length");
    num_markers += static_cast<int>(performer.humanoid->skeleton.markers.size());
  }
  const int num_cameras = static_cast<int>(rig.cameras.size());
  const int num_frames = static_cast<int>(performers.front().poses->size());
  const std::string bump_problem = CheckCameraBumps(options.bumps, num_cameras);
  CheckArgument(bump_problem.empty(), "CaptureOptions: " + bump_problem);
  Rng dropout_rng = Rng::Stream(seed, "capture_dropout");
  Rng noise_rng = Rng::Stream(seed, "capture_noise");
  Rng ghost_rng = Rng::Stream(seed, "capture_ghosts");
  Rng shuffle_rng = Rng::Stream(seed, "capture_shuffle");
  Rng reflection_rng = Rng::Stream(seed, "capture_reflection_presence");
  Rng occlusion_rng = Rng::Stream(seed, "capture_long_occlusions");
  std::vector<LongOcclusion> occlusions = ScheduleLongOcclusions(
      options.long_occlusions, options.long_occlusion_min_frames, options.long_occlusion_max_frames,
      num_markers, num_cameras, num_frames, &occlusion_rng);
  occlusions.insert(occlusions.end(), options.blackouts.begin(), options.blackouts.end());
  const std::vector<std::vector<Centroid>> reflections = GenerateCaptureReflections(
      rig, options.reflections_per_camera, options.reflection_radius_px, seed);

  CaptureTake take;
  take.num_frames = num_frames;
  take.num_markers = num_markers;
  take.centroids.resize(num_cameras);
  take.source.resize(num_cameras);
  for (int c = 0; c < num_cameras; ++c) {
    take.centroids[c].frames.resize(num_frames);
    take.source[c].resize(num_frames);
  }
  take.cameras_seeing.assign(static_cast<size_t>(num_frames) * num_markers, 0);

  DropoutChains dropout(num_cameras, num_markers, options.dropout_share,
                        options.dropout_mean_run_frames, &dropout_rng);
  for (int frame = 0; frame < num_frames; ++frame) {
    const BodyInWorld body(performers, frame);
    for (int c = 0; c < num_cameras; ++c) {
      Camera camera = rig.cameras[c];
      if (!options.bumps.empty()) camera = CameraAtFrame(rig, options.bumps, c, frame);
      std::vector<Blob> blobs = VisibleBlobs(camera, c, frame, body, options, &dropout, occlusions);
      if (!options.merge_overlapping)
        blobs = MergeBlobs(std::move(blobs), options.merge_distance_px);
      AddGhosts(camera, options, &ghost_rng, &blobs);
      AddReflectionBlobs(reflections[c], options.reflection_presence, kReflectionCentroid,
                         &reflection_rng, &blobs);
      // A detector merges whatever overlaps: markers, ghosts and reflections alike.
      if (options.merge_overlapping) MergeOverlappingBlobs(&blobs, kMergedCentroid);
      shuffle_rng.Shuffle(&blobs);
      for (const Blob& b : blobs) {
        Centroid centroid;
        centroid.pixel = b.pixel + noise_rng.Gaussian2(options.noise_px);
        centroid.radius = b.radius;
        take.centroids[c].frames[frame].push_back(centroid);
        take.source[c][frame].push_back(b.source);
        if (b.source >= 0)
          ++take.cameras_seeing[static_cast<size_t>(frame) * num_markers + b.source];
      }
    }
  }
  return take;
}

}  // namespace hamilton
