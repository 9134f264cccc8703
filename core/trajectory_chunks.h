#pragma once
// Takes read a chunk of frames at a time (docs/streaming.md): joining chunks.

#include "core/trajectories.h"

namespace hamilton {

// Appends the frames of `chunk` (the same labels) after those of *take. Throws
// std::invalid_argument when the labels differ.
void AppendFrames(const MarkerTrajectories& chunk, MarkerTrajectories* take);

// Removes the first `frames` frames of *take (its first_frame moves past them) and returns them.
// Throws std::invalid_argument when it has fewer.
MarkerTrajectories TakeFirstFrames(int frames, MarkerTrajectories* take);

}  // namespace hamilton
