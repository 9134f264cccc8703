#include "calib/wand/wand_statistics.h"

#include <algorithm>
#include <cmath>

#include "calib/pose_averaging.h"
#include "calib/wand/ray_triangulation.h"

namespace hamilton {

namespace {

Ray RayOf(const Camera& camera, const Eigen::Vector2d& pixel) {
  return {camera.CenterInWorld(), camera.RayInWorld(pixel)};
}

double DistanceToCentroidRay(const Camera& camera, const Eigen::Vector2d& pixel,
                             const Eigen::Vector3d& point) {
  return DistanceToRay(RayOf(camera, pixel), point);
}

}  // namespace

std::optional<Eigen::Vector3d> TriangulateWandMarker(const std::vector<Camera>& cameras,
                                                     const std::vector<bool>& active,
                                                     const WandSightings& sightings, int frame,
                                                     int m) {
  std::vector<Ray> rays;
  for (size_t c = 0; c < cameras.size(); ++c) {
    if (!active[c]) continue;
    const auto it = sightings[c].find(frame);
    if (it != sightings[c].end()) rays.push_back(RayOf(cameras[c], it->second[m]));
  }
  return NearestPointToRays(rays);
}

void SummariseWandResiduals(const std::vector<WandObservation>& observations,
                            const std::vector<double>& markers_m, const WandAdjustmentState& state,
                            int num_free_parameters, WandCalibrationSummary* summary) {
  const std::vector<double> errors = WandReprojectionErrors(observations, markers_m, state);
  std::vector<double> sum2(state.cameras.size(), 0.0), ray_sum(state.cameras.size(), 0.0);
  double total2 = 0.0, total_ray = 0.0;
  for (size_t i = 0; i < observations.size(); ++i) {
    const WandObservation& o = observations[i];
    WandCameraSummary& camera = summary->cameras[o.camera];
    const Eigen::Vector3d point = state.wands[o.wand].Marker(markers_m[o.marker] - markers_m[0]);
    const double ray = DistanceToCentroidRay(state.cameras[o.camera], o.pixel, point);
    ++camera.points_used;
    camera.pixels.push_back(o.pixel);
    sum2[o.camera] += errors[i] * errors[i];
    ray_sum[o.camera] += ray;
    total2 += errors[i] * errors[i];
    total_ray += ray;
  }
  for (size_t c = 0; c < state.cameras.size(); ++c) {
    WandCameraSummary& camera = summary->cameras[c];
    if (camera.points_used == 0) continue;
    camera.rms_px = std::sqrt(sum2[c] / (2.0 * camera.points_used));
    camera.mean_ray_error_mm = 1000.0 * ray_sum[c] / camera.points_used;
  }
  const double n = static_cast<double>(observations.size());
  summary->points_used = static_cast<int>(observations.size());
  summary->rms_px = n > 0 ? std::sqrt(total2 / (2.0 * n)) : 0.0;
  summary->mean_ray_error_mm = n > 0 ? 1000.0 * total_ray / n : 0.0;
  const double dof = 2.0 * n - num_free_parameters;
  summary->sigma_estimate_px = dof > 0 ? std::sqrt(total2 / dof) : 0.0;
}

void SummariseWandLength(const std::vector<Camera>& cameras, const std::vector<bool>& active,
                         const WandSightings& sightings, int last, int num_frames,
                         WandCalibrationSummary* summary) {
  std::vector<double> lengths;
  for (int frame = 0; frame < num_frames; ++frame) {
    const std::optional<Eigen::Vector3d> first =
        TriangulateWandMarker(cameras, active, sightings, frame, 0);
    const std::optional<Eigen::Vector3d> end =
        TriangulateWandMarker(cameras, active, sightings, frame, last);
    if (first && end) lengths.push_back(1000.0 * (*end - *first).norm());
  }
  summary->wand_length_samples_mm.clear();
  if (lengths.empty()) return;
  // Misidentified frames would dominate a plain mean: the statistics use the frames within 5 %
  // of the median.
  const double median = Median(lengths);
  double sum = 0.0, sum2 = 0.0;
  int count = 0;
  for (double l : lengths) {
    if (std::abs(l - median) > 0.05 * median) continue;
    sum += l;
    sum2 += l * l;
    ++count;
    summary->wand_length_samples_mm.push_back(l);
  }
  summary->wand_length_frames = count;
  summary->wand_length_mean_mm = sum / count;
  summary->wand_length_sd_mm = std::sqrt(std::max(0.0, sum2 / count - std::pow(sum / count, 2)));
}

}  // namespace hamilton
