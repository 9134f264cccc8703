#pragma once
// The compact form in which a page carries point tracks at full frame rate (every marker or
// segment origin at every frame): a 10-minute 240 Hz take of 50 markers is 7.2 M samples, too much
// for a page as base64 Float32 (155 MB of HTML, whose parsing alone takes several seconds).
//
// Layout before compression, all numbers unsigned LEB128 varints:
//  1. a sample code per point per frame, point-major (all frames of point 0, then point 1, ...):
//     0 missing; with residuals 1 filled (residual 0) and 2 + floor(residual / residual_step_mm)
//     for a measured sample; without residuals 1 present;
//  2. then per point, per axis x, y, z: the position in units of step_m, over the frames where
//     the point is present, as zigzag-coded differences from the previous present frame (from 0
//     for the first).
// The whole is one zlib stream (RFC 1950), which browsers inflate natively
// (DecompressionStream("deflate")). Positions come back to within step_m / 2; residuals to the
// middle of their residual_step_mm bin (so a measured sample never reads back as filled).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace hamilton::report {

struct TrackCodecOptions {
  double step_m = 1e-4;            // position quantum: 0.1 mm
  double residual_step_mm = 0.01;  // residual quantum
  int zlib_level = 1;              // 1 (fastest) to 9 (smallest)

  std::string Check() const;
};

// `positions`: frames x points x 3 (metres, NaN for a missing point), frame-major;
// `residuals_mm`: frames x points, frame-major, -1 missing, 0 filled, > 0 measured; empty when the
// points have none (then a point is present where its position is finite). `checksum`, when given,
// gets the sum of all quantised coordinates (units of step_m), which the page checks after
// decoding.
std::vector<uint8_t> EncodeTracks(std::span<const float> positions,
                                  std::span<const float> residuals_mm, int frames, int points,
                                  const TrackCodecOptions& options = {},
                                  int64_t* checksum = nullptr);

// The inverse (for tests; the page has its own in report/web/src/tracks.js). `residuals_mm` is
// left empty when the tracks were encoded without residuals. Throws std::runtime_error on a
// malformed stream.
void DecodeTracks(std::span<const uint8_t> encoded, int frames, int points, bool with_residuals,
                  const TrackCodecOptions& options, std::vector<float>* positions,
                  std::vector<float>* residuals_mm);

}  // namespace hamilton::report
