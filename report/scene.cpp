#include "report/scene.h"

#include <algorithm>
#include <limits>

#include "core/error.h"

namespace hamilton::report {

namespace {

void PushPoint(const Eigen::Vector3d& p, std::vector<float>* out) {
  for (int k = 0; k < 3; ++k) out->push_back(static_cast<float>(p[k]));
}

std::array<float, 3> ToFloats(const Eigen::Vector3d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
}

}  // namespace

Scene SceneFromTrajectories(const MarkerTrajectories& markers) {
  Scene scene;
  scene.rate_hz = markers.rate_hz;
  scene.num_frames = markers.num_frames;
  scene.marker_positions.reserve(markers.positions.size() * 3);
  scene.marker_residuals_mm.reserve(markers.residuals.size());
  AppendMarkerFrames(markers, 0, &scene);
  return scene;
}

int SceneFrameStep(int frames, int max_frames) {
  if (max_frames <= 0 || frames <= max_frames) return 1;
  return (frames + max_frames - 1) / max_frames;
}

void AppendMarkerFrames(const MarkerTrajectories& chunk, int first_frame, Scene* scene) {
  if (scene->marker_labels != chunk.labels) {
    scene->marker_labels = chunk.labels;
    scene->marker_segments.assign(chunk.labels.size(), -1);
  }
  const int step = std::max(1, scene->frame_step);
  for (int f = (step - first_frame % step) % step; f < chunk.num_frames; f += step)
    for (int m = 0; m < chunk.num_markers(); ++m) {
      const size_t i = chunk.Index(f, m);
      PushPoint(chunk.positions[i], &scene->marker_positions);
      const float r = chunk.residuals[i];
      scene->marker_residuals_mm.push_back(r > 0.0f ? 1000.0f * r : r);
    }
}

std::vector<int> SegmentOrder(const Skeleton& skeleton,
                              const std::vector<std::string>& joints_segments,
                              const std::string& joints_file) {
  std::vector<int> order(skeleton.segments.size(), -1);
  for (size_t j = 0; j < joints_segments.size(); ++j) {
    const std::optional<int> s = skeleton.FindSegment(joints_segments[j]);
    CheckInput(s.has_value(), joints_file, "joint '" + joints_segments[j] + "'",
               "not a segment of skeleton.toml");
    order[*s] = static_cast<int>(j);
  }
  return order;
}

void AppendSkeletonFrames(const Skeleton& skeleton, const std::vector<int>& order,
                          const std::vector<SkeletonPose>& poses, int first_frame, Scene* scene) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int step = std::max(1, scene->frame_step);
  SkeletonPose pose = SkeletonPose::Rest(skeleton);
  for (int f = (step - first_frame % step) % step; f < static_cast<int>(poses.size()); f += step) {
    const SkeletonPose& row = poses[f];
    pose.root_translation = row.root_translation;
    for (size_t s = 0; s < order.size(); ++s)
      pose.rotations[s] = order[s] >= 0 ? row.rotations[order[s]] : Eigen::Quaterniond::Identity();
    for (const Rigid3d& world_from_segment : ForwardKinematics(skeleton, pose)) {
      const bool solved = world_from_segment.rotation.coeffs().allFinite();
      PushPoint(solved ? world_from_segment.translation : Eigen::Vector3d::Constant(nan),
                &scene->segment_positions);
    }
  }
}

void AddSkeletonModel(const Skeleton& skeleton, Scene* scene) {
  scene->segment_names.clear();
  scene->segment_parents.clear();
  for (const Segment& segment : skeleton.segments) {
    scene->segment_names.push_back(segment.name);
    scene->segment_parents.push_back(segment.parent);
  }
  scene->marker_segments.assign(scene->marker_labels.size(), -1);
  for (size_t m = 0; m < scene->marker_labels.size(); ++m)
    if (const std::optional<int> a = skeleton.FindMarker(scene->marker_labels[m]))
      scene->marker_segments[m] = skeleton.markers[*a].segment;
}

void AddSkeletonMotion(const Skeleton& skeleton, const JointsTake& joints,
                       const std::string& joints_file, Scene* scene) {
  const std::vector<int> order = SegmentOrder(skeleton, joints.segments, joints_file);
  scene->segment_positions.clear();
  scene->segment_positions.reserve(joints.poses.size() * skeleton.segments.size() * 3);
  AppendSkeletonFrames(skeleton, order, joints.poses, 0, scene);
  scene->num_frames = std::max(scene->num_frames, static_cast<int>(joints.poses.size()));
}

void AddCameras(const Rig& rig, double depth_m, Scene* scene) {
  for (const Camera& camera : rig.cameras) {
    CameraGlyph glyph;
    glyph.name = camera.name;
    const Rigid3d world_from_cam = camera.cam_from_world.Inverse();
    glyph.center = ToFloats(world_from_cam.translation);
    const double w = camera.width > 0 ? camera.width : 2.0 * camera.cx();
    const double h = camera.height > 0 ? camera.height : 2.0 * camera.cy();
    const double u[4] = {-0.5, w - 0.5, w - 0.5, -0.5};
    const double v[4] = {-0.5, -0.5, h - 0.5, h - 0.5};
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d in_cam((u[i] - camera.cx()) / camera.fx() * depth_m,
                                   (v[i] - camera.cy()) / camera.fy() * depth_m, depth_m);
      glyph.corners[i] = ToFloats(world_from_cam * in_cam);
    }
    scene->cameras.push_back(glyph);
  }
}

void AddCaptureVolume(const CaptureVolume& volume, Scene* scene) {
  scene->volume_box.clear();
  if (volume.empty()) return;
  for (const Eigen::Vector3d* corner : {&volume.min, &volume.max})
    for (int i = 0; i < 3; ++i) scene->volume_box.push_back(static_cast<float>((*corner)[i]));
}

}  // namespace hamilton::report
