#include "synthetic/static_take.h"

#include <cmath>

#include <Eigen/Geometry>

#include "core/error.h"

namespace hamilton {

std::string StaticTakeOptions::Check() const {
  if (!(duration_s >= 0.0 && duration_s <= 60.0)) return "duration_s must be in [0, 60]";
  if (!(sway_m >= 0.0 && sway_m <= 0.05)) return "sway_m must be in [0, 0.05]";
  if (!(sway_deg >= 0.0 && sway_deg <= 5.0)) return "sway_deg must be in [0, 5]";
  if (take.empty() || take.find('/') != std::string::npos)
    return "take must be a folder name without '/'";
  return "";
}

std::vector<SkeletonPose> StaticPoses(const Skeleton& skeleton, const StaticTakeOptions& options,
                                      double rate_hz) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "StaticTakeOptions: " + problem);
  const int frames = static_cast<int>(std::lround(options.duration_s * rate_hz));
  const SkeletonPose rest = SkeletonPose::Rest(skeleton);
  std::vector<SkeletonPose> poses(frames, rest);
  for (int f = 0; f < frames; ++f) {
    // Whole periods over the take: every sinusoid sums to zero over its frames.
    const double phase = 2.0 * M_PI * f / frames;
    poses[f].root_translation +=
        options.sway_m * Eigen::Vector3d(std::sin(phase), std::sin(2.0 * phase + 1.0), 0.0);
    const double turn = options.sway_deg * M_PI / 180.0 * std::sin(3.0 * phase + 2.0);
    poses[f].rotations[0] = Eigen::Quaterniond(Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()));
  }
  return poses;
}

}  // namespace hamilton
