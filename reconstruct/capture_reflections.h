#pragma once
// Static reflections in a capture take: a bright spot at the same pixel in most frames of a camera
// (a shiny fixture, another camera's strobe) is masked before correspondence, with the wand take's
// logic (core/reflection_mask.h). One difference: a capture take may hold markers that stand still
// (a static trial). A static spot whose viewing ray meets a static spot of another camera (the two
// triangulate within a pixel) is such a marker and stays unmasked; the reflections of different
// cameras are unrelated pixels, whose rays hardly ever meet.

#include <string>
#include <vector>

#include "core/centroids.h"
#include "core/reflection_mask.h"
#include "core/rig.h"

namespace hamilton {

struct CaptureReflectionOptions {
  bool enabled = true;
  // A spot is static when a 3 x 3 block of cell_px cells holds a blob in min_share of the frames.
  ReflectionMaskOptions mask = {.cell_px = 4.0, .min_share = 0.5, .mask_radius_px = 4.0};
  // Two static spots of two cameras that triangulate with an RMS reprojection error at most this
  // (pixels) are one marker standing still.
  double marker_max_rms_px = 1.0;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct CaptureReflectionSummary {
  int reflections = 0;        // spots masked, over all cameras
  int still_markers = 0;      // static spots kept because another camera's spot meets them
  long masked_centroids = 0;  // centroids removed
  // Per camera, in the rig's order (empty when the masks did not run).
  std::vector<int> camera_reflections;        // spots masked
  std::vector<long> camera_masked_centroids;  // centroids removed
};

// The reflection mask of every camera (centroids[c] belongs to rig.cameras[c]); empty masks when
// disabled. Throws std::invalid_argument on invalid options.
std::vector<ReflectionMask> FindCaptureReflections(const Rig& rig,
                                                   const std::vector<CameraCentroids>& centroids,
                                                   const CaptureReflectionOptions& options,
                                                   CaptureReflectionSummary* summary = nullptr);

// The masks from each camera's static spots (FindStaticReflections or StaticSpotGrid of
// centroids[c] with options.mask): the spots that meet another camera's are still markers and
// stay unmasked. FindCaptureReflections is FindStaticReflections per camera, then this.
std::vector<ReflectionMask> MasksFromStaticSpots(const Rig& rig,
                                                 const std::vector<ReflectionMask>& spots,
                                                 const CaptureReflectionOptions& options,
                                                 CaptureReflectionSummary* summary = nullptr);

// The centroids that the masks leave, camera by camera (masks[c] for centroids[c]).
std::vector<CameraCentroids> ApplyReflectionMasks(const std::vector<CameraCentroids>& centroids,
                                                  const std::vector<ReflectionMask>& masks,
                                                  CaptureReflectionSummary* summary = nullptr);

// The same without a copy where there is nothing to mask: `centroids` itself when no mask holds a
// spot, else ApplyReflectionMasks' result, kept in *storage. The summary's counts as
// ApplyReflectionMasks gives them.
const std::vector<CameraCentroids>& MaskedCentroids(const std::vector<CameraCentroids>& centroids,
                                                    const std::vector<ReflectionMask>& masks,
                                                    std::vector<CameraCentroids>* storage,
                                                    CaptureReflectionSummary* summary = nullptr);

}  // namespace hamilton
