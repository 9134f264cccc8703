#include "tests/report/report_testing.h"

#include <numbers>

#include <Eigen/Geometry>

#include "core/io/c3d.h"

namespace hamilton::testing {

Skeleton ReportSkeleton() {
  Skeleton skeleton;
  skeleton.name = "chain";
  skeleton.segments = {
      {"pelvis", -1, {0, 0, 1.0}}, {"thigh", 0, {0, 0, -0.4}}, {"shank", 1, {0, 0, -0.4}}};
  skeleton.markers = {{"PEL", 0, {0.1, 0, 0}, 1.0},
                      {"THI", 1, {0.05, 0, -0.2}, 1.0},
                      {"SHA", 2, {0.05, 0, -0.2}, 1.0},
                      {"TOE", 2, {0.1, 0, -0.4}, 1.0}};
  return skeleton;
}

JointsTake ReportMotion(const Skeleton& skeleton) {
  JointsTake motion;
  for (const Segment& s : skeleton.segments) motion.segments.push_back(s.name);
  for (int f = 0; f < kReportFrames; ++f) {
    SkeletonPose pose = SkeletonPose::Rest(skeleton);
    pose.root_translation = Eigen::Vector3d(0.01 * f, 0, 1.0);
    const double angle = std::numbers::pi / 6 * f / kReportFrames;
    pose.rotations[1] = Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()));
    motion.poses.push_back(pose);
  }
  return motion;
}

MarkerTrajectories ReportMarkers(const Skeleton& skeleton, const JointsTake& motion) {
  MarkerTrajectories markers;
  markers.rate_hz = kReportRateHz;
  markers.first_frame = 1;
  for (const MarkerAttachment& m : skeleton.markers) markers.labels.push_back(m.name);
  markers.labels.push_back("U001");
  markers.Resize(kReportFrames);
  for (int f = 0; f < kReportFrames; ++f) {
    const std::vector<Eigen::Vector3d> p = MarkerPositions(skeleton, motion.poses[f]);
    for (int m = 0; m < 4; ++m) {
      if (m == 1 && f >= 10 && f < 20) continue;
      markers.Set(f, m, p[m], (m == 2 && f >= 30 && f < 35) ? 0.0f : 0.0005f);
    }
    markers.Set(f, 4, Eigen::Vector3d(2, 2, 0), 0.0005f);
  }
  return markers;
}

Rig ReportRig() {
  Rig rig;
  rig.adjusted = true;
  rig.error_px = 0.25;
  Eigen::Matrix3d K;
  K << 1000, 0, 640, 0, 1000, 512, 0, 0, 1;
  // Camera 1 at (0, -4, 1) looking along +y (world), x to the right, y down.
  Eigen::Matrix3d cam_from_world;
  cam_from_world << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  const Eigen::Quaterniond q(cam_from_world);
  const Eigen::Vector3d centre(0, -4, 1);
  rig.cameras.push_back(
      MakeCamera("cam_01", 1280, 1024, K, {-0.1, 0.01, 0, 0, 0}, Rigid3d(q, -(q * centre))));
  const Eigen::Vector3d centre2(1, -4, 1);
  rig.cameras.push_back(MakeCamera("cam_02", 1280, 1024, K, {}, Rigid3d(q, -(q * centre2))));
  return rig;
}

void WriteReportSession(const std::filesystem::path& dir, const ReportSessionFiles& files) {
  SessionConfig session;
  session.name = "report_test";
  session.rate_hz = kReportRateHz;
  session.frames = kReportFrames;
  session.cameras = {"cam_01", "cam_02"};
  WriteSessionToml(dir / "session.toml", session);
  const Skeleton skeleton = ReportSkeleton();
  const JointsTake motion = ReportMotion(skeleton);
  if (files.rig) WriteRigToml(dir / "rig.toml", ReportRig());
  if (files.skeleton) WriteSkeletonToml(dir / "skeleton.toml", skeleton);
  if (files.markers)
    WriteC3dTrajectories(dir / "results" / "markers.c3d", ReportMarkers(skeleton, motion));
  if (files.joints) WriteJointsCsv(dir / "results" / "joints.csv", motion);
}

}  // namespace hamilton::testing
