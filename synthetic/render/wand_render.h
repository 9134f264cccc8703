#pragma once
// Rendered wand and L-frame takes: what a mocap camera records while the wand is waved through the
// volume and while the L-frame lies on the floor, as calibration/wand/<camera>/NNNNNN.png and
// calibration/lframe/<camera>/NNNNNN.png. Markers are drawn as capture_render.h draws them
// (spheres through the full camera model, analytic area coverage, PSF blur, read and shot noise),
// the wand take's static reflections (WandTake::reflections) as round glints in every frame.
// Nothing hides a marker but the field of view (the wand is waved in the open), and two wand
// markers that line up in a view overlap in the image as they would on a sensor: the blob
// detector then finds one blob, or two touching ones. The centroid files' random dropouts and
// spurious blobs are centroid-level effects and are not drawn. See docs/images.md.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/camera.h"
#include "core/centroids.h"
#include "synthetic/render/capture_render.h"
#include "synthetic/synthetic_session.h"

namespace hamilton {

struct WandRenderOptions {
  // Levels, blur, noise, supersampling, PNG compression and threads of the frames; the markers'
  // size is the wand take's (WandTakeOptions::blobs.marker_radius_m), so marker_diameter_m and
  // reflections_per_camera are not used here.
  CaptureRenderOptions frame;
  // Frames of the L-frame written: it lies still, so a few frames give the detector what it needs
  // (the L-frame's calibration averages its frames).
  int lframe_frames = 10;

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

// One frame of `camera`: the points in front of it (world frame, metres) drawn as spheres of
// radius `marker_radius_m`, and `glints` (pixel centre and radius) as round reflections.
// CV_8UC1. Deterministic in `seed`.
cv::Mat RenderPointsFrame(const Camera& camera, const std::vector<Eigen::Vector3d>& points_in_world,
                          double marker_radius_m, const std::vector<Centroid>& glints,
                          const CaptureRenderOptions& options, uint64_t seed);

// Writes the session's wand take (every frame) and L-frame take (options.lframe_frames frames) as
// PNG images for every camera (folders created, files replaced). Throws std::invalid_argument for
// a session without a wand take or bad options, std::runtime_error on I/O failure.
ImageWriteSummary WriteWandImages(const SyntheticSession& session, const std::filesystem::path& dir,
                                  const WandRenderOptions& options = {},
                                  const RenderProgress& progress = {});

}  // namespace hamilton
