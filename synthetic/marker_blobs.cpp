#include "synthetic/marker_blobs.h"

#include <cmath>

#include "synthetic/rig_generator.h"

namespace hamilton {

void MergeOverlappingBlobs(std::vector<ImageBlob>* blobs, int merged_source) {
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t i = 0; i < blobs->size() && !merged; ++i)
      for (size_t j = i + 1; j < blobs->size() && !merged; ++j) {
        ImageBlob& a = (*blobs)[i];
        const ImageBlob& b = (*blobs)[j];
        const double distance = (a.pixel - b.pixel).norm();
        if (distance >= a.radius + b.radius) continue;
        const double wa = a.radius * a.radius, wb = b.radius * b.radius;
        a.pixel = (wa * a.pixel + wb * b.pixel) / (wa + wb);
        a.radius = std::max({a.radius, b.radius, 0.5 * (distance + a.radius + b.radius)});
        a.source = merged_source;
        blobs->erase(blobs->begin() + static_cast<long>(j));
        merged = true;
      }
  }
}

std::string MarkerBlobOptions::Check() const {
  if (!(noise_px >= 0.0)) return "noise_px must not be negative";
  if (!(marker_radius_m > 0.0)) return "marker_radius_m must be positive";
  if (!(margin_px >= 0.0)) return "margin_px must not be negative";
  if (!(dropout >= 0.0 && dropout < 1.0)) return "dropout must be in [0, 1)";
  if (reflections_per_camera < 0) return "reflections_per_camera must not be negative";
  if (!(reflection_presence >= 0.0 && reflection_presence <= 1.0))
    return "reflection_presence must be in [0, 1]";
  if (!(reflection_radius_px > 0.0 && spurious_radius_px > 0.0))
    return "blob radii must be positive";
  if (!(spurious_per_frame >= 0.0 && spurious_per_frame < 50.0))
    return "spurious_per_frame must be in [0, 50)";
  return "";
}

std::vector<Centroid> GenerateReflections(const Camera& camera, const MarkerBlobOptions& options,
                                          Rng* rng) {
  std::vector<Centroid> reflections;
  for (int i = 0; i < options.reflections_per_camera; ++i) {
    Centroid c;
    c.pixel = Eigen::Vector2d(rng->Uniform(0.0, camera.width - 1.0),
                              rng->Uniform(0.0, camera.height - 1.0));
    c.radius = options.reflection_radius_px;
    reflections.push_back(c);
  }
  return reflections;
}

std::vector<Centroid> ImageMarkerBlobs(const Camera& camera,
                                       const std::vector<Eigen::Vector3d>& points_in_world,
                                       const std::vector<Centroid>& reflections,
                                       const MarkerBlobOptions& options, Rng* rng,
                                       std::vector<int>* source) {
  std::vector<ImageBlob> blobs;
  for (size_t m = 0; m < points_in_world.size(); ++m) {
    const Eigen::Vector3d point_in_cam = camera.cam_from_world * points_in_world[m];
    Eigen::Vector2d pixel;
    if (!ProjectsSafely(camera, point_in_cam, &pixel, options.margin_px)) continue;
    if (rng->Bernoulli(options.dropout)) continue;
    blobs.push_back(
        {pixel, camera.fx() * options.marker_radius_m / point_in_cam.z(), static_cast<int>(m)});
  }
  for (const Centroid& r : reflections)
    if (rng->Bernoulli(options.reflection_presence))
      blobs.push_back({r.pixel, r.radius, kReflectionBlob});
  const int spurious = rng->Poisson(options.spurious_per_frame);
  for (int i = 0; i < spurious; ++i)
    blobs.push_back({Eigen::Vector2d(rng->Uniform(0.0, camera.width - 1.0),
                                     rng->Uniform(0.0, camera.height - 1.0)),
                     options.spurious_radius_px, kSpuriousBlob});
  MergeOverlappingBlobs(&blobs, kMergedBlob);
  rng->Shuffle(&blobs);
  std::vector<Centroid> centroids;
  if (source) source->clear();
  for (const ImageBlob& b : blobs) {
    centroids.push_back({b.pixel + rng->Gaussian2(options.noise_px), b.radius});
    if (source) source->push_back(b.source);
  }
  return centroids;
}

}  // namespace hamilton
