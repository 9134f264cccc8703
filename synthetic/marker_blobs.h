#pragma once
// How a mocap camera turns the markers in front of it into centroids, for the wand and L-frame
// takes: Gaussian centroid noise, markers lost at random, two blobs that overlap in the image
// (closer than the sum of their radii) merged into one centroid at their area-weighted centre,
// static reflections (fixed bright spots in the camera's view, present in most frames) and
// random spurious blobs.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/camera.h"
#include "core/centroids.h"
#include "synthetic/random.h"

namespace hamilton {

struct MarkerBlobOptions {
  double noise_px = 0.2;              // standard deviation of the centroid noise per axis, pixels
  double marker_radius_m = 0.0075;    // blob radius in pixels = fx * marker_radius_m / depth
  double margin_px = 1.0;             // blobs closer than this to the image border are not seen
  double dropout = 0.02;              // probability that one marker's blob is lost in one frame
  int reflections_per_camera = 3;     // static reflections, at random fixed pixels per camera
  double reflection_presence = 0.9;   // share of frames in which a reflection shows
  double reflection_radius_px = 2.5;  // their blob radius, pixels
  double spurious_per_frame = 0.3;    // mean number of random spurious blobs per camera and frame
  double spurious_radius_px = 1.5;

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

// Where a blob came from (truth): the marker index, or one of these.
constexpr int kReflectionBlob = -1;
constexpr int kSpuriousBlob = -2;
constexpr int kMergedBlob = -3;

// A blob in one camera's image before noise: its centre and radius (pixels) and where it came
// from (a marker index or a negative kind).
struct ImageBlob {
  Eigen::Vector2d pixel;
  double radius;
  int source;
};

// Merges overlapping blobs (distance below the sum of the radii), pairwise until none overlap, as
// a detector sees them: one centroid at the blob-area-weighted centre, a radius covering both,
// source `merged_source`.
void MergeOverlappingBlobs(std::vector<ImageBlob>* blobs, int merged_source);

// The fixed reflections of one camera: options.reflections_per_camera pixels uniform inside the
// image.
std::vector<Centroid> GenerateReflections(const Camera& camera, const MarkerBlobOptions& options,
                                          Rng* rng);

// The centroids `camera` reports in one frame of markers at `points_in_world` (metres), with
// `reflections` of that camera, shuffled. `source`, when given, receives one entry per centroid
// (marker index, kReflectionBlob, kSpuriousBlob or kMergedBlob).
std::vector<Centroid> ImageMarkerBlobs(const Camera& camera,
                                       const std::vector<Eigen::Vector3d>& points_in_world,
                                       const std::vector<Centroid>& reflections,
                                       const MarkerBlobOptions& options, Rng* rng,
                                       std::vector<int>* source = nullptr);

}  // namespace hamilton
