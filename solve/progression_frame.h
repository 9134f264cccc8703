#pragma once
// The progression frame of a walking trial, in which Plug-in Gait reports the pelvis and foot
// progression angles: x along the lab axis (X or Y, either sign) the subject walks along, z up,
// y = z x x. As pyCGM2 documents Plug-in Gait's: the lab axis along which LASI moved most between
// its first and last valid samples when that is more than 0.8 m; otherwise the axis closest to the
// pelvis's forward direction (from the PSIS to the ASIS) at the first frame with all four markers.

#include <optional>

#include <Eigen/Core>

#include "core/trajectories.h"
#include "solve/marker_frame.h"

namespace hamilton {

struct ProgressionFrame {
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns: x forward, y left, z up (world)
  int axis = 0;                                        // 0 = lab X, 1 = lab Y
  bool forward = true;                                 // along +axis
  bool from_displacement = true;  // false when found from the pelvis's orientation
};

// Identity (lab X forward) when the trial has neither LASI nor the four pelvis markers.
ProgressionFrame FindProgressionFrame(const MarkerTrajectories& trajectories,
                                      const MarkerIndex& index);

// The same over a take read a chunk of frames at a time (docs/streaming.md): what it keeps is
// LASI's first and last valid samples and the pelvis's first frame with all four markers.
class ProgressionFinder {
 public:
  // `index`: the take's columns (every chunk has them).
  explicit ProgressionFinder(const MarkerIndex& index);
  void Add(const MarkerTrajectories& chunk);
  ProgressionFrame Result() const;

 private:
  int lasi_, rasi_, lpsi_, rpsi_;
  std::optional<Eigen::Vector3d> lasi_first_, lasi_last_;
  std::optional<ProgressionFrame> from_pelvis_;
};

}  // namespace hamilton
