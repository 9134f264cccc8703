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

// joints.csv's segments in skeleton order: order[i] is the joints.csv column of skeleton segment i.
std::vector<int> SegmentOrder(const Skeleton& skeleton, const JointsTake& joints,
                              const std::string& joints_file) {
  std::vector<int> order(skeleton.segments.size(), -1);
  for (size_t j = 0; j < joints.segments.size(); ++j) {
    const std::optional<int> s = skeleton.FindSegment(joints.segments[j]);
    CheckInput(s.has_value(), joints_file, "joint '" + joints.segments[j] + "'",
               "not a segment of skeleton.toml");
    order[*s] = static_cast<int>(j);
  }
  return order;
}

}  // namespace

Scene SceneFromTrajectories(const MarkerTrajectories& markers) {
  Scene scene;
  scene.rate_hz = markers.rate_hz;
  scene.num_frames = markers.num_frames;
  scene.marker_labels = markers.labels;
  scene.marker_segments.assign(markers.labels.size(), -1);
  scene.marker_positions.reserve(markers.positions.size() * 3);
  for (const Eigen::Vector3d& p : markers.positions) PushPoint(p, &scene.marker_positions);
  scene.marker_residuals_mm.reserve(markers.residuals.size());
  for (const float r : markers.residuals)
    scene.marker_residuals_mm.push_back(r > 0.0f ? 1000.0f * r : r);
  return scene;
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
  const std::vector<int> order = SegmentOrder(skeleton, joints, joints_file);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  scene->segment_positions.clear();
  scene->segment_positions.reserve(joints.poses.size() * skeleton.segments.size() * 3);
  SkeletonPose pose = SkeletonPose::Rest(skeleton);
  for (const SkeletonPose& row : joints.poses) {
    pose.root_translation = row.root_translation;
    for (size_t s = 0; s < order.size(); ++s)
      pose.rotations[s] = order[s] >= 0 ? row.rotations[order[s]] : Eigen::Quaterniond::Identity();
    for (const Rigid3d& world_from_segment : ForwardKinematics(skeleton, pose)) {
      const bool solved = world_from_segment.rotation.coeffs().allFinite();
      PushPoint(solved ? world_from_segment.translation : Eigen::Vector3d::Constant(nan),
                &scene->segment_positions);
    }
  }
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
