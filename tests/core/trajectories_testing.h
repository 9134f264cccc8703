#pragma once
// Random labelled trajectories for the C3D tests: every tenth sample missing, every tenth filled
// (residual 0), the others measured with a residual in [0.1 mm, max_residual_m) and a camera mask.

#include <cstdint>
#include <cstring>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "core/trajectories.h"
#include "core/trajectory_chunks.h"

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

// Frames [first, first + count) of t, first_frame moved with them: a chunk of a take.
inline MarkerTrajectories Frames(const MarkerTrajectories& t, int first, int count) {
  MarkerTrajectories part = t;
  part.first_frame = t.first_frame + first;
  part.Resize(count);
  for (int f = 0; f < count; ++f)
    for (int m = 0; m < t.num_markers(); ++m)
      if (t.Valid(first + f, m))
        part.Set(f, m, t.At(first + f, m), t.residuals[t.Index(first + f, m)],
                 t.camera_masks[t.Index(first + f, m)]);
  return part;
}

// The chunks of a stream reader (C3dStreamReader, TrcStreamReader, MarkerStreamReader: Read(n)
// until an empty chunk) joined into one take; each chunk's first_frame is checked to follow the
// last.
template <typename Reader>
MarkerTrajectories ReadInChunks(Reader& reader, int chunk_frames) {
  MarkerTrajectories all;
  for (MarkerTrajectories chunk = reader.Read(chunk_frames); chunk.num_frames > 0;
       chunk = reader.Read(chunk_frames)) {
    if (all.labels.empty()) {
      all.labels = chunk.labels;
      all.rate_hz = chunk.rate_hz;
      all.first_frame = chunk.first_frame;
    }
    EXPECT_EQ(chunk.first_frame, all.first_frame + all.num_frames);
    EXPECT_LE(chunk.num_frames, chunk_frames);
    AppendFrames(chunk, &all);
  }
  return all;
}

// Every field and every sample the same, bit for bit (NaN positions of missing samples included).
inline void ExpectSameTrajectories(const MarkerTrajectories& a, const MarkerTrajectories& b) {
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.rate_hz, b.rate_hz);
  EXPECT_EQ(a.first_frame, b.first_frame);
  ASSERT_EQ(a.num_frames, b.num_frames);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  EXPECT_EQ(0, std::memcmp(a.positions.data(), b.positions.data(),
                           a.positions.size() * sizeof(Eigen::Vector3d)));
  EXPECT_EQ(a.residuals, b.residuals);
  EXPECT_EQ(a.camera_masks, b.camera_masks);
}

}  // namespace hamilton::testing
