#pragma once
// Random labelled trajectories for the C3D tests: every tenth sample missing, every tenth filled
// (residual 0), the others measured with a residual in [0.1 mm, max_residual_m) and a camera mask.

#include <cstdint>
#include <random>
#include <string>

#include "core/trajectories.h"

namespace hamilton::testing {

inline MarkerTrajectories RandomTrajectories(int markers, int frames, uint32_t seed,
                                             float max_residual_m = 0.004f, int first_frame = 17) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  std::uniform_real_distribution<float> residual(0.0001f, max_residual_m);
  std::uniform_int_distribution<int> mask(0, 127);
  MarkerTrajectories t;
  t.rate_hz = 240.0;
  t.first_frame = first_frame;
  for (int m = 0; m < markers; ++m) t.labels.push_back("M" + std::to_string(m));
  t.Resize(frames);
  for (int f = 0; f < frames; ++f)
    for (int m = 0; m < markers; ++m) {
      const int kind = (f * 7 + m * 3) % 10;
      if (kind == 0) continue;  // missing
      const Eigen::Vector3d p(coordinate(rng), coordinate(rng), coordinate(rng) + 3.0);
      t.Set(f, m, p, kind == 1 ? 0.0f : residual(rng), static_cast<uint8_t>(mask(rng)));
    }
  return t;
}

}  // namespace hamilton::testing
