#pragma once
// rig.toml's intrinsic keys, shared by its reader and writer (core/io/rig_toml.cpp) and by
// rig_changes.toml's (core/io/rig_changes_toml.cpp), which may carry a camera's re-solved
// intrinsics in the same keys and convention: `matrix` = [[fx, 0, cx], [0, fy, cy], [0, 0, 1]]
// (pixels, pixel (0, 0) the centre of the top-left pixel) and `distortions` = OpenCV's k1, k2,
// p1, p2[, k3[, k4, k5, k6]] (4, 5 or 8 of them). Internal to core/io.

#include <array>
#include <string>

#include "core/camera.h"
#include "core/io/toml_util.h"

namespace hamilton {

// A camera's intrinsic parameters (IntrinsicIndex layout) and how many distortion coefficients
// its model uses (Camera::num_distortion).
struct LensParameters {
  std::array<double, kNumIntrinsics> intrinsics{};
  int num_distortion = 5;
};

// Reads `matrix` and `distortions` of `table`; InputError naming the key when either is missing
// or malformed (not 3x3, non-positive focal lengths, skew, a last row other than [0, 0, 1], a
// coefficient count other than 4, 5 or 8).
LensParameters ReadLensParameters(const toml_util::Table& table);

// "matrix = ...\ndistortions = ...\n" for `lens`: the coefficients its model uses, widened so
// that no non-zero one is lost, and at least 4 (what anipose and Pose2Sim expect). Throws
// std::invalid_argument for non-finite or non-positive focal lengths or non-finite values.
std::string LensParameterLines(const LensParameters& lens);

// The camera's lens and the camera with `lens` in place of its own.
LensParameters LensOf(const Camera& camera);
Camera WithLens(Camera camera, const LensParameters& lens);

}  // namespace hamilton
