#pragma once
// Labelled (or unlabelled) 3D marker trajectories: what reconstruct writes and C3D / TRC hold.
// Metres in memory, whatever the file's units.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hamilton {

struct MarkerTrajectories {
  double rate_hz = 0.0;
  int first_frame = 0;              // frame number of sample 0 (C3D's first frame, 1-based there)
  std::vector<std::string> labels;  // one per marker
  int num_frames = 0;
  // Sample (frame f, marker m) lives at index f * labels.size() + m.
  // Missing samples have NaN positions and residual -1.
  std::vector<Eigen::Vector3d> positions;
  // C3D residual per sample: -1 missing, 0 filled (interpolated), > 0 the reconstruction's RMS
  // residual in metres.
  std::vector<float> residuals;
  // C3D camera mask per sample: bit i set when camera i (0..6) contributed.
  std::vector<uint8_t> camera_masks;

  int num_markers() const { return static_cast<int>(labels.size()); }
  size_t Index(int frame, int marker) const {
    return static_cast<size_t>(frame) * labels.size() + static_cast<size_t>(marker);
  }
  bool Valid(int frame, int marker) const { return residuals[Index(frame, marker)] >= 0.0f; }
  const Eigen::Vector3d& At(int frame, int marker) const { return positions[Index(frame, marker)]; }
  // Allocates num_frames x labels.size() missing samples.
  void Resize(int frames) {
    num_frames = frames;
    const size_t n = static_cast<size_t>(frames) * labels.size();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    positions.assign(n, Eigen::Vector3d(nan, nan, nan));
    residuals.assign(n, -1.0f);
    camera_masks.assign(n, 0);
  }
  void Set(int frame, int marker, const Eigen::Vector3d& p, float residual, uint8_t mask = 0) {
    const size_t i = Index(frame, marker);
    positions[i] = p;
    residuals[i] = residual;
    camera_masks[i] = mask;
  }
};

}  // namespace hamilton

namespace hamilton {

// Gaps of one marker: missing samples and the runs they form.
struct MarkerGaps {
  int missing = 0;      // samples
  int runs = 0;         // maximal runs of missing samples
  int longest_run = 0;  // samples
};
MarkerGaps CountGaps(const MarkerTrajectories& trajectories, int marker);

// The markers `keep` (indices into trajectories.labels, in that order), every frame of them.
MarkerTrajectories SelectMarkers(const MarkerTrajectories& trajectories,
                                 const std::vector<int>& keep);

}  // namespace hamilton

namespace hamilton {

// Change of world axes at a file boundary. Y up -> Z up maps (x, y, z) to (x, -z, y): a +90° turn
// about X, right-handed, the same mapping BvhYUpToZUp uses. ZUpToYUp is its inverse.
void TrajectoriesYUpToZUp(MarkerTrajectories* trajectories);
void TrajectoriesZUpToYUp(MarkerTrajectories* trajectories);

}  // namespace hamilton
