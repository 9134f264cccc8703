#pragma once
// Rendered calibration take: the ChArUco board of session.toml's [board], drawn by OpenCV's aruco
// module (CharucoBoard::draw at texels_per_square texels per square, with a white border), seen
// through the full camera model with distortion by per-pixel inverse mapping: each image pixel is
// undistorted to a ray (Camera::UndistortToNormalized, once per camera and pixel), the ray meets
// the board plane (a homography from normalised coordinates to board metres per frame), and the
// texture is sampled over the pixel's footprint (supersample x supersample bilinear samples spread
// over the footprint's parallelogram, from a mipmap level fine enough for them). Under per-frame
// light (gain and offset), Gaussian blur and noise. The back of the board is a plain grey.
// Board frame and corner ids as core/board.h (texel (i, j) covers board
// [(i - border) s, (i + 1 - border) s) / texels_per_square, likewise in y).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "core/board.h"
#include "core/camera.h"
#include "core/rigid3.h"
#include "synthetic/render/capture_render.h"
#include "synthetic/synthetic_session.h"

namespace hamilton {

struct BoardRenderOptions {
  int texels_per_square = 96;      // texture resolution of CharucoBoard::draw
  double border_squares = 0.5;     // white border around the squares, in squares
  int supersample = 3;             // samples per axis over each pixel's footprint
  double background_level = 35.0;  // grey level of the room behind the board
  double back_level = 90.0;        // grey level of the board's back
  // Per-frame light: white = gain x 240, black = offset + gain x 0; gain and offset uniform in
  // these ranges (the floor view uses their midpoints).
  double gain_min = 0.55, gain_max = 1.0;
  double offset_min = 5.0, offset_max = 25.0;
  double blur_sigma_px = 0.6;  // Gaussian PSF, pixels
  double read_noise = 1.5;     // grey levels
  double shot_noise_gain = 0.05;
  uint64_t seed = 1;
  int png_compression = 1;
  int num_threads = 0;

  std::string Check() const;
};

// The board texture and its mipmap, made once per board.
class BoardTexture {
 public:
  BoardTexture(const BoardConfig& board, const BoardRenderOptions& options);
  const BoardConfig& board() const { return board_; }
  // Level 0 is CharucoBoard::draw's image (CV_32F, 0..1), each next level half as fine.
  const std::vector<cv::Mat>& levels() const { return levels_; }
  double texels_per_metre() const { return texels_per_metre_; }
  double border_m() const { return border_m_; }

 private:
  BoardConfig board_;
  std::vector<cv::Mat> levels_;
  double texels_per_metre_ = 0.0;
  double border_m_ = 0.0;
};

// Normalised undistorted coordinates of every pixel of a camera (CV_32FC2), for RenderBoardView.
cv::Mat UndistortionMap(const Camera& camera);

// The board at world_from_board seen by `camera`, lit by gain and offset (see the options):
// CV_8UC1. `undistortion` is UndistortionMap(camera). `noise_seed` seeds the noise.
cv::Mat RenderBoardView(const Camera& camera, const cv::Mat& undistortion,
                        const BoardTexture& texture, const Rigid3d& world_from_board, double gain,
                        double offset, const BoardRenderOptions& options, uint64_t noise_seed);

// Writes dir/calibration/<camera>/NNNNNN.png for every camera and frame of session.calibration,
// and dir/calibration/floor/<camera>.png for the cameras whose floor view holds corners. Throws
// std::runtime_error on I/O failure, std::invalid_argument for a board that is not ChArUco.
ImageWriteSummary WriteCalibrationImages(const SyntheticSession& session,
                                         const std::filesystem::path& dir,
                                         const BoardRenderOptions& options = {},
                                         const RenderProgress& progress = {});

}  // namespace hamilton
