#include "reconstruct/capture_reflections.h"

#include <algorithm>

#include "core/error.h"
#include "reconstruct/triangulation.h"

namespace hamilton {

std::string CaptureReflectionOptions::Check() const {
  const std::string problem = mask.Check();
  if (!problem.empty()) return "reflections: " + problem;
  if (!(marker_max_rms_px > 0.0)) return "reflections.marker_max_rms_px must be positive";
  return "";
}

namespace {

// True when spot `pixel` of camera a triangulates with some static spot of another camera.
bool MeetsAnotherStaticSpot(const Rig& rig, int a, const Eigen::Vector2d& pixel,
                            const std::vector<ReflectionMask>& spots, double max_rms_px) {
  const PointView view_a{a, pixel, rig.cameras[a].UndistortToNormalized(pixel)};
  for (int b = 0; b < static_cast<int>(spots.size()); ++b) {
    if (b == a) continue;
    for (const Eigen::Vector2d& other : spots[b].centers) {
      const PointView view_b{b, other, rig.cameras[b].UndistortToNormalized(other)};
      const std::optional<TriangulatedPoint> point = Triangulate(rig, {view_a, view_b});
      if (point && point->rms_px <= max_rms_px) return true;
    }
  }
  return false;
}

}  // namespace

std::vector<ReflectionMask> FindCaptureReflections(const Rig& rig,
                                                   const std::vector<CameraCentroids>& centroids,
                                                   const CaptureReflectionOptions& options,
                                                   CaptureReflectionSummary* summary) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  CheckArgument(centroids.size() == rig.cameras.size(),
                "FindCaptureReflections: one centroid list per rig camera is needed");
  std::vector<ReflectionMask> spots(centroids.size());
  if (!options.enabled) return spots;
  for (size_t c = 0; c < centroids.size(); ++c)
    spots[c] = FindStaticReflections(centroids[c], options.mask);
  return MasksFromStaticSpots(rig, spots, options, summary);
}

std::vector<ReflectionMask> MasksFromStaticSpots(const Rig& rig,
                                                 const std::vector<ReflectionMask>& spots,
                                                 const CaptureReflectionOptions& options,
                                                 CaptureReflectionSummary* summary) {
  CheckArgument(spots.size() == rig.cameras.size(),
                "MasksFromStaticSpots: one spot list per rig camera is needed");
  std::vector<ReflectionMask> masks(spots.size());
  CaptureReflectionSummary s;
  s.camera_reflections.assign(spots.size(), 0);
  for (size_t c = 0; c < spots.size(); ++c) {
    masks[c].radius_px = spots[c].radius_px;
    for (const Eigen::Vector2d& spot : spots[c].centers) {
      if (MeetsAnotherStaticSpot(rig, static_cast<int>(c), spot, spots,
                                 options.marker_max_rms_px)) {
        ++s.still_markers;
      } else {
        masks[c].centers.push_back(spot);
        ++s.reflections;
        ++s.camera_reflections[c];
      }
    }
  }
  if (summary) *summary = s;
  return masks;
}

std::vector<CameraCentroids> ApplyReflectionMasks(const std::vector<CameraCentroids>& centroids,
                                                  const std::vector<ReflectionMask>& masks,
                                                  CaptureReflectionSummary* summary) {
  CheckArgument(masks.size() == centroids.size(),
                "ApplyReflectionMasks: one mask per camera is needed");
  std::vector<CameraCentroids> kept(centroids.size());
  long masked = 0;
  std::vector<long> camera_masked(centroids.size(), 0);
  for (size_t c = 0; c < centroids.size(); ++c) {
    kept[c].frames.reserve(centroids[c].frames.size());
    for (const std::vector<Centroid>& frame : centroids[c].frames) {
      kept[c].frames.push_back(masks[c].Apply(frame));
      camera_masked[c] += static_cast<long>(frame.size() - kept[c].frames.back().size());
    }
    masked += camera_masked[c];
  }
  if (summary) {
    summary->masked_centroids = masked;
    summary->camera_masked_centroids = std::move(camera_masked);
  }
  return kept;
}

const std::vector<CameraCentroids>& MaskedCentroids(const std::vector<CameraCentroids>& centroids,
                                                    const std::vector<ReflectionMask>& masks,
                                                    std::vector<CameraCentroids>* storage,
                                                    CaptureReflectionSummary* summary) {
  CheckArgument(masks.size() == centroids.size(), "MaskedCentroids: one mask per camera is needed");
  const bool any = std::any_of(masks.begin(), masks.end(),
                               [](const ReflectionMask& m) { return !m.centers.empty(); });
  if (any) {
    *storage = ApplyReflectionMasks(centroids, masks, summary);
    return *storage;
  }
  if (summary) {
    summary->masked_centroids = 0;
    summary->camera_masked_centroids.assign(centroids.size(), 0);
  }
  return centroids;
}

}  // namespace hamilton
