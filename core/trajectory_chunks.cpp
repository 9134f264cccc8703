#include "core/trajectory_chunks.h"

#include <cstddef>

#include "core/error.h"

namespace hamilton {

void AppendFrames(const MarkerTrajectories& chunk, MarkerTrajectories* take) {
  CheckArgument(chunk.labels == take->labels, "AppendFrames: the chunk's labels differ");
  take->num_frames += chunk.num_frames;
  take->positions.insert(take->positions.end(), chunk.positions.begin(), chunk.positions.end());
  take->residuals.insert(take->residuals.end(), chunk.residuals.begin(), chunk.residuals.end());
  take->camera_masks.insert(take->camera_masks.end(), chunk.camera_masks.begin(),
                            chunk.camera_masks.end());
}

MarkerTrajectories TakeFirstFrames(int frames, MarkerTrajectories* take) {
  CheckArgument(frames >= 0 && frames <= take->num_frames,
                "TakeFirstFrames: the take has fewer frames");
  MarkerTrajectories out;
  out.rate_hz = take->rate_hz;
  out.first_frame = take->first_frame;
  out.labels = take->labels;
  out.num_frames = frames;
  const auto move = [n = static_cast<size_t>(frames) * take->labels.size()](auto& from, auto& to) {
    to.assign(from.begin(), from.begin() + static_cast<std::ptrdiff_t>(n));
    from.erase(from.begin(), from.begin() + static_cast<std::ptrdiff_t>(n));
  };
  move(take->positions, out.positions);
  move(take->residuals, out.residuals);
  move(take->camera_masks, out.camera_masks);
  take->num_frames -= frames;
  take->first_frame += frames;
  return out;
}

}  // namespace hamilton
