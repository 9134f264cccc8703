// rig.toml's `matrix` and `distortions` keys (core/io/intrinsics_toml.h).

#include "core/io/intrinsics_toml.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.h"

namespace hamilton {

namespace {

// The number of coefficients to write: the lens's own, widened so that no non-zero one is lost,
// and at least 4.
int DistortionCountToWrite(const LensParameters& lens) {
  int last_nonzero = 0;  // one past the last non-zero coefficient
  for (int i = 0; i < 8; ++i)
    if (lens.intrinsics[kK1 + i] != 0.0) last_nonzero = i + 1;
  const int needed = std::max(lens.num_distortion, last_nonzero);
  return needed <= 4 ? 4 : needed <= 5 ? 5 : 8;
}

}  // namespace

LensParameters ReadLensParameters(const toml_util::Table& table) {
  const std::vector<std::vector<double>> rows = table.DoubleRows("matrix");
  if (rows.size() != 3 || rows[0].size() != 3 || rows[1].size() != 3 || rows[2].size() != 3)
    table.Fail("matrix", "expected a 3x3 matrix [[fx, 0, cx], [0, fy, cy], [0, 0, 1]]");
  if (!(rows[0][0] > 0.0 && rows[1][1] > 0.0))
    table.Fail("matrix", "the focal lengths fx and fy must be positive");
  if (rows[0][1] != 0.0 || rows[1][0] != 0.0)
    table.Fail("matrix", "skew is not supported: matrix[0][1] and matrix[1][0] must be 0");
  if (rows[2][0] != 0.0 || rows[2][1] != 0.0 || rows[2][2] != 1.0)
    table.Fail("matrix", "the last row must be [0, 0, 1]");
  const std::vector<double> distortion = table.Doubles("distortions");
  if (distortion.size() != 4 && distortion.size() != 5 && distortion.size() != 8)
    table.Fail("distortions",
               "expected 4, 5 or 8 OpenCV coefficients (k1, k2, p1, p2[, k3[, k4, k5, k6]]), got " +
                   std::to_string(distortion.size()));
  LensParameters lens;
  lens.intrinsics[kFx] = rows[0][0];
  lens.intrinsics[kFy] = rows[1][1];
  lens.intrinsics[kCx] = rows[0][2];
  lens.intrinsics[kCy] = rows[1][2];
  for (size_t i = 0; i < distortion.size(); ++i) lens.intrinsics[kK1 + i] = distortion[i];
  lens.num_distortion = static_cast<int>(distortion.size());
  return lens;
}

std::string LensParameterLines(const LensParameters& lens) {
  using toml_util::Float;
  const double* k = lens.intrinsics.data();
  bool finite = true;
  for (double value : lens.intrinsics) finite = finite && std::isfinite(value);
  CheckArgument(finite && k[kFx] > 0.0 && k[kFy] > 0.0,
                "LensParameterLines: the intrinsics must be finite, the focal lengths positive");
  std::string out = "matrix = [[" + Float(k[kFx]) + ", 0.0, " + Float(k[kCx]) + "], [0.0, " +
                    Float(k[kFy]) + ", " + Float(k[kCy]) + "], [0.0, 0.0, 1.0]]\n";
  out += "distortions = " + toml_util::FloatArray(k + kK1, DistortionCountToWrite(lens)) + "\n";
  return out;
}

LensParameters LensOf(const Camera& camera) { return {camera.intrinsics, camera.num_distortion}; }

Camera WithLens(Camera camera, const LensParameters& lens) {
  camera.intrinsics = lens.intrinsics;
  camera.num_distortion = lens.num_distortion;
  return camera;
}

}  // namespace hamilton
