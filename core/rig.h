#pragma once
// A calibrated camera rig, as rig.toml (anipose / Pose2Sim layout) stores it.

#include <optional>
#include <string>
#include <vector>

#include "core/camera.h"

namespace hamilton {

struct Rig {
  std::vector<Camera> cameras;  // in the order of the file (or of session.toml's camera list)
  bool adjusted = false;        // [metadata].adjusted: bundle adjustment ran
  double error_px = 0.0;        // [metadata].error: RMS reprojection error, pixels

  // Index of the camera called `name`, or nullopt.
  std::optional<int> Find(const std::string& name) const {
    for (size_t i = 0; i < cameras.size(); ++i)
      if (cameras[i].name == name) return static_cast<int>(i);
    return std::nullopt;
  }
};

}  // namespace hamilton
