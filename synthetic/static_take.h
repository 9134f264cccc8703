#pragma once
// The synthetic static trial: the subject standing in its rest pose (the T-pose), as a lab records
// one before the capture to calibrate the subject, with the small sway of a person standing still:
// the whole body moves horizontally and turns about the vertical by sinusoids of whole periods
// over the take, so that its mean pose is the rest pose exactly (in translation; to a few
// micrometres of marker position for the turn).

#include <string>
#include <vector>

#include "core/skeleton.h"

namespace hamilton {

struct StaticTakeOptions {
  double duration_s = 1.0;      // 0: no static take
  double sway_m = 0.004;        // amplitude of the horizontal sway of the root, metres
  double sway_deg = 0.4;        // amplitude of the turn about the vertical, degrees
  std::string take = "static";  // the take's folder in the session (session.toml [subject])

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

// One pose per frame (round(duration_s * rate_hz) frames) about SkeletonPose::Rest(skeleton).
std::vector<SkeletonPose> StaticPoses(const Skeleton& skeleton, const StaticTakeOptions& options,
                                      double rate_hz);

}  // namespace hamilton
