#include "core/trajectory_chunks.h"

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

}  // namespace hamilton
