#include "report/take_digest.h"

#include <algorithm>
#include <memory>

#include "core/io/joints_stream.h"
#include "core/io/marker_stream.h"
#include "report/scene.h"

namespace hamilton::report {

namespace {

// The frames of a markers file: its header's count, or (TRC, whose NumFrames is not trusted) a
// pass over it.
int MarkerFrames(const std::filesystem::path& path, MarkerStreamReader& reader, int chunk) {
  if (reader.num_frames() >= 0) return reader.num_frames();
  MarkerStreamReader counter(path);
  int frames = 0;
  for (int n; (n = counter.Read(chunk).num_frames) > 0;) frames += n;
  return frames;
}

}  // namespace

std::string TakeDigestOptions::Check() const {
  if (chunk_frames < 1) return "chunk_frames must be >= 1";
  if (chart_points < 10) return "chart_points must be >= 10";
  if (status_bins < 10) return "status_bins must be >= 10";
  if (scene_max_frames < 1) return "scene_max_frames must be >= 1";
  return "";
}

TakeDigest DigestTake(const TakeFiles& files, const TakeDigestOptions& options) {
  const std::string problem = options.Check();
  if (!problem.empty()) throw std::invalid_argument("TakeDigestOptions: " + problem);
  TakeDigest digest;
  std::unique_ptr<MarkerStreamReader> markers;
  if (!files.markers.empty()) {
    markers = std::make_unique<MarkerStreamReader>(files.markers);
    digest.labels = markers->labels();
    digest.marker_rate_hz = markers->rate_hz();
    digest.marker_frames = MarkerFrames(files.markers, *markers, options.chunk_frames);
    digest.markers.emplace(digest.labels, digest.marker_rate_hz, digest.marker_frames,
                           options.chart_points, options.status_bins, files.fills);
  }
  std::unique_ptr<JointsCsvStreamReader> joints;
  std::vector<int> order;
  if (!files.joints.empty() && files.skeleton) {
    digest.joint_frames = static_cast<int>(CountJointsCsvFrames(files.joints));
    joints = std::make_unique<JointsCsvStreamReader>(files.joints);
    order = SegmentOrder(*files.skeleton, joints->segments(), files.joints.string());
    if (files.joint_angle_charts)
      digest.joint_angles.emplace(joints->segments(), files.rate_hz, digest.joint_frames,
                                  options.chart_points);
    if (markers)
      digest.solve.emplace(
          *files.skeleton, joints->segments(), digest.labels, digest.marker_rate_hz,
          std::min(digest.marker_frames, digest.joint_frames), options.chart_points);
  }
  Scene& scene = digest.scene;
  const int take_frames = std::max(digest.marker_frames, digest.joint_frames);
  scene.rate_hz = files.rate_hz;
  scene.frame_step = SceneFrameStep(take_frames, options.scene_max_frames);
  scene.num_frames = (take_frames + scene.frame_step - 1) / scene.frame_step;
  if (scene.frame_step > 1) scene.take_frames = take_frames;
  scene.marker_labels = digest.labels;
  scene.marker_segments.assign(digest.labels.size(), -1);
  for (int begin = 0;; begin += options.chunk_frames) {
    const MarkerTrajectories chunk =
        markers ? markers->Read(options.chunk_frames) : MarkerTrajectories{};
    const std::vector<SkeletonPose> poses =
        joints ? joints->Read(options.chunk_frames) : std::vector<SkeletonPose>{};
    if (chunk.num_frames == 0 && poses.empty()) break;
    if (chunk.num_frames > 0) {
      digest.markers->Add(chunk);
      AppendMarkerFrames(chunk, begin, &scene);
    }
    if (poses.empty()) continue;
    if (digest.joint_angles) digest.joint_angles->Add(poses, begin);
    AppendSkeletonFrames(*files.skeleton, order, poses, begin, &scene);
    if (digest.solve)
      for (int i = 0; i < std::min(chunk.num_frames, static_cast<int>(poses.size())); ++i)
        digest.solve->Add(begin + i, poses[i], chunk, i);
  }
  return digest;
}

}  // namespace hamilton::report
