#include "report/capture_volume.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "report/format.h"

namespace hamilton::report {

std::string CaptureVolumeOptions::Check() const {
  if (min_cameras < 1) return "CaptureVolumeOptions: min_cameras must be >= 1";
  if (!(voxel_m > 0.0)) return "CaptureVolumeOptions: voxel_m must be positive";
  if (max_voxels < 1) return "CaptureVolumeOptions: max_voxels must be >= 1";
  if (!(min_depth_m >= 0.0)) return "CaptureVolumeOptions: min_depth_m must be >= 0";
  return "";
}

namespace {

// The distorted radius of a normalised radius r (OpenCV's radial model, rational terms included).
double DistortedRadius(const Camera& camera, double r) {
  const auto& k = camera.intrinsics;
  const double r2 = r * r, r4 = r2 * r2, r6 = r4 * r2;
  return r * (1.0 + k[kK1] * r2 + k[kK2] * r4 + k[kK3] * r6) /
         (1.0 + k[kK4] * r2 + k[kK5] * r4 + k[kK6] * r6);
}

// Seen by the camera: in front, inside the image, and where the lens model has not folded over
// (the distorted radius still grows with the radius).
bool Sees(const Camera& camera, const Eigen::Vector3d& point, double min_depth_m) {
  const Eigen::Vector3d in_cam = camera.cam_from_world * point;
  if (in_cam.z() <= min_depth_m) return false;
  const std::optional<Eigen::Vector2d> pixel = camera.Project(point, min_depth_m);
  if (!pixel || !camera.InImage(*pixel)) return false;
  const double r = in_cam.head<2>().norm() / in_cam.z();
  return DistortedRadius(camera, r * 1.001 + 1e-9) > DistortedRadius(camera, r);
}

}  // namespace

CaptureVolume FindCaptureVolume(const Rig& rig, const CaptureVolumeOptions& options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  CaptureVolume volume;
  if (static_cast<int>(rig.cameras.size()) < options.min_cameras) return volume;
  Eigen::Vector3d low = Eigen::Vector3d::Constant(INFINITY);
  Eigen::Vector3d high = -low;
  for (const Camera& camera : rig.cameras) {
    low = low.cwiseMin(camera.CenterInWorld());
    high = high.cwiseMax(camera.CenterInWorld());
  }
  low.z() = 0.0;
  high.z() = std::max(high.z(), 0.0);
  const Eigen::Vector3d span = (high - low).cwiseMax(0.0);
  double step = options.voxel_m;
  const auto count = [&](double s) {
    return std::ceil(span.x() / s + 1) * std::ceil(span.y() / s + 1) * std::ceil(span.z() / s + 1);
  };
  while (count(step) > options.max_voxels) step *= 1.25;
  const Eigen::Vector3i n(((span / step).array() - 1e-9).ceil().cast<int>().cwiseMax(1));
  volume.voxel_m = step;
  volume.min = Eigen::Vector3d::Constant(INFINITY);
  volume.max = -volume.min;
  for (int i = 0; i < n.x(); ++i)
    for (int j = 0; j < n.y(); ++j)
      for (int k = 0; k < n.z(); ++k) {
        const Eigen::Vector3d centre =
            low + step * (Eigen::Vector3d(i, j, k).array() + 0.5).matrix();
        int seen = 0;
        for (const Camera& camera : rig.cameras) seen += Sees(camera, centre, options.min_depth_m);
        if (seen < options.min_cameras) continue;
        ++volume.voxels;
        volume.min = volume.min.cwiseMin(centre);
        volume.max = volume.max.cwiseMax(centre);
      }
  if (volume.voxels == 0) {
    volume.min = volume.max = Eigen::Vector3d::Zero();
    return volume;
  }
  // The box of the voxels, not of their centres.
  volume.min.array() -= step / 2;
  volume.max.array() += step / 2;
  volume.volume_m3 = volume.voxels * step * step * step;
  return volume;
}

std::string CaptureVolumeNote(const CaptureVolume& volume, int min_cameras) {
  const std::string seen = "seen by >= " + std::to_string(min_cameras) + " cameras";
  if (volume.empty()) return "Capture volume (" + seen + "): none.";
  const auto range = [](double a, double b) {
    return Format("%.1f", a) + ".." + Format("%.1f", b);
  };
  return "Capture volume (" + seen + "): " + Format("%.1f", volume.volume_m3) + " m3; x " +
         range(volume.min.x(), volume.max.x()) + " m, y " + range(volume.min.y(), volume.max.y()) +
         " m, z " + range(volume.min.z(), volume.max.z()) + " m (" +
         Format("%.2f", volume.voxel_m) + " m voxels); drawn as a box in the 3D view.";
}

}  // namespace hamilton::report
