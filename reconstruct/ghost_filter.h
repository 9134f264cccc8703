#pragma once
// Ghosts after correspondence: a point is a ghost when its rays are better explained by other
// markers. Correspondence already gives every centroid to one point at most; what remains are
// points built from leftovers, typically a merged blob or a spurious blob in one camera paired with
// a stray centroid in another. A ray of point P (its centroid in camera c) is explained by a better
// point Q (more rays, or as many and a lower RMS error) when Q projects onto that centroid: Q lies
// within explained_radius_px of P's ray in camera c, measured in pixels at Q's depth. P is dropped
// when fewer than two of its rays are left unexplained; better points are judged first, and a
// dropped point explains nothing.

#include <string>
#include <vector>

#include "core/rig.h"
#include "reconstruct/correspondence.h"
#include "reconstruct/rig_geometry.h"

namespace hamilton {

struct GhostFilterOptions {
  bool enabled = true;
  // Radius of "projects onto that centroid", pixels: the correspondence's support radius.
  double explained_radius_px = 2.5;
  // Points with more rays than this are never judged (a marker seen by many cameras is real even
  // when one of its views overlaps another marker's).
  int max_judged_rays = 3;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

// Removes the ghosts from one frame's points (the order of the others is kept); returns how many
// were removed.
int DropGhostPoints(const Rig& rig, const GhostFilterOptions& options,
                    std::vector<FramePoint>* points);
// The same with the camera centres of the rig's geometry computed once for many frames
// (ComputeRigGeometry(rig)).
int DropGhostPoints(const Rig& rig, const RigGeometry& geometry, const GhostFilterOptions& options,
                    std::vector<FramePoint>* points);

}  // namespace hamilton
