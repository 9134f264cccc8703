#pragma once
// Rendered capture frames: what the cameras of a SyntheticSession see of the markers. 8-bit
// grayscale, a dark background, retro-reflective markers as bright discs (spheres of
// marker_diameter_m seen through the full camera model: the disc perpendicular to the view ray,
// mapped by the Jacobian of the projection, distortion included, to an ellipse centred exactly on
// Camera::Project of the marker centre), drawn with analytic area coverage, blurred by a Gaussian
// PSF, with a few static reflections that are not markers, Gaussian read noise and shot noise.
// Markers hidden by the body (capsules) or behind the camera are not drawn. See docs/images.md.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "synthetic/synthetic_session.h"

namespace hamilton {

struct CaptureRenderOptions {
  double marker_diameter_m = 0.014;  // sphere diameter, metres
  double marker_level = 200.0;       // grey levels above the background of a fully covered pixel
  double background_level = 6.0;     // grey level of the dark background
  double blur_sigma_px = 0.6;        // standard deviation of the Gaussian PSF, pixels (0: none)
  double read_noise = 1.0;           // standard deviation of the Gaussian read noise, grey levels
  // Shot noise: variance = shot_noise_gain x signal (grey levels above the background).
  double shot_noise_gain = 0.05;
  // Static bright reflections per camera that are not markers: elongated glints (axis ratio
  // 1:3 to 1:6, 6-16 px long) at fixed random places, the same in every frame.
  int reflections_per_camera = 3;
  double reflection_level = 180.0;  // grey levels above the background
  bool self_occlusion = true;       // the body's capsules hide markers behind them
  // Also hide the markers that the capture take's random occluders hide (CaptureTake::source), so
  // that images and capture/<camera>.csv agree on who is seen.
  bool capture_dropout = true;
  int supersample = 8;      // subsamples per axis on the outline pixels of a disc
  uint64_t seed = 1;        // noise and reflections; mixed with the session's seed
  int png_compression = 1;  // 0-9, cv::IMWRITE_PNG_COMPRESSION
  int num_threads = 0;      // WriteCaptureImages threads (over frames); 0: all hardware threads

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

// The truth of one rendered frame of one camera.
struct RenderedMarker {
  int marker = 0;          // index into the skeleton's markers
  Eigen::Vector2d pixel;   // Camera::Project of the marker centre (pixel-centre convention)
  double radius_px = 0.0;  // geometric mean of the ellipse's semi-axes
  bool clipped = false;    // the disc (grown by 3 sigma of blur) reaches past the image
};
struct RenderTruth {
  std::vector<RenderedMarker> markers;       // drawn markers
  std::vector<int> occluded;                 // markers in view but hidden by the body
  std::vector<int> dropped;                  // markers hidden by the capture take's occluders
  std::vector<Eigen::Vector2d> reflections;  // centres of the static reflections
};

// One capture frame of rig camera `camera` (index into session.rig.cameras), frame `frame` of the
// capture take: CV_8UC1, camera width x height. `truth` may be null. Throws std::invalid_argument
// for bad options or indices.
cv::Mat RenderCaptureFrame(const SyntheticSession& session, int camera, int frame,
                           const CaptureRenderOptions& options, RenderTruth* truth = nullptr);

struct ImageWriteSummary {
  size_t files = 0;
  uintmax_t bytes = 0;
  double seconds = 0.0;
};

// Called with the fraction done (0..1), from one thread at a time.
using RenderProgress = std::function<void(double fraction)>;

// Writes dir/capture/<camera>/NNNNNN.png (6-digit frame index) for every camera and frame of the
// capture take (folders created, files replaced). Throws std::runtime_error on I/O failure.
ImageWriteSummary WriteCaptureImages(const SyntheticSession& session,
                                     const std::filesystem::path& dir,
                                     const CaptureRenderOptions& options = {},
                                     const RenderProgress& progress = {});

// The capture take as one video per camera instead of numbered images.
struct CaptureVideoOptions {
  // Four-character codec code. FFV1 (the default) is lossless: frames decode bit-exactly, and the
  // blobs detected are those of the PNG images. Lossy codecs (MJPG, ...) move the centroids.
  std::string fourcc = "FFV1";
  std::string extension = ".mkv";  // the container, chosen by FFmpeg from the extension
  double rate_hz = 0.0;            // written frame rate; 0: the session's rate_hz (else 30)

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

// Writes dir/capture/<camera><extension> (8-bit grey, FFmpeg backend, frame i = capture frame i)
// for every camera of the capture take, through a temporary file and a rename. Cameras are
// rendered and encoded in parallel (one camera per thread, options.num_threads). Throws
// std::runtime_error when FFmpeg cannot write the codec or the file.
ImageWriteSummary WriteCaptureVideos(const SyntheticSession& session,
                                     const std::filesystem::path& dir,
                                     const CaptureRenderOptions& options = {},
                                     const CaptureVideoOptions& video = {},
                                     const RenderProgress& progress = {});

// "000042.png" for frame 42.
std::string FrameFileName(int frame);

}  // namespace hamilton
