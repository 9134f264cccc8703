#pragma once
// Helpers of the reconstruction tests: a ring rig built with core types, projection of points into
// it with noise, and a comparison of trajectories with truth.

#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/camera.h"
#include "core/centroids.h"
#include "core/rig.h"
#include "core/trajectories.h"

namespace hamilton::testing {

// A camera at `center` looking at `target`, image y down, world Z up.
inline Camera LookAtCamera(const std::string& name, const Eigen::Vector3d& center,
                           const Eigen::Vector3d& target, double focal_px,
                           const std::vector<double>& distortion) {
  const Eigen::Vector3d z = (target - center).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d cam_from_world_r;
  cam_from_world_r.row(0) = x.transpose();
  cam_from_world_r.row(1) = y.transpose();
  cam_from_world_r.row(2) = z.transpose();
  const Eigen::Quaterniond q(cam_from_world_r);
  Eigen::Matrix3d k = Eigen::Matrix3d::Identity();
  k(0, 0) = k(1, 1) = focal_px;
  k(0, 2) = 640.0;
  k(1, 2) = 512.0;
  return MakeCamera(name, 1280, 1024, k, distortion, Rigid3d(q, -(q * center)));
}

// `n` cameras on a ring of radius 5 m at 2.5 m height, looking at (0, 0, 1), 1280 x 1024,
// f = 1150 px with mild distortion.
inline Rig RingRig(int n = 8) {
  Rig rig;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n + 0.1;
    const Eigen::Vector3d center(5.0 * std::cos(a), 5.0 * std::sin(a), 2.5 + 0.3 * (i % 2));
    rig.cameras.push_back(LookAtCamera("cam_" + std::to_string(i + 1), center,
                                       Eigen::Vector3d(0, 0, 1.0), 1150.0 + 10.0 * i,
                                       {-0.08, 0.02, 0.0005, -0.0003, 0.0}));
  }
  return rig;
}

// `n` random points in the capture volume (a 2 m box around (0, 0, 1)) that `camera` sees in its
// image, and their pixels with Gaussian noise: 2D-3D pairs for a camera's re-solve.
inline void ObserveInVolume(const Camera& camera, int n, double noise_px, uint32_t seed,
                            std::vector<Eigen::Vector3d>* points,
                            std::vector<Eigen::Vector2d>* pixels) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, noise_px);
  while (static_cast<int>(points->size()) < n) {
    const Eigen::Vector3d p(uniform(rng), uniform(rng), 1.0 + uniform(rng));
    const std::optional<Eigen::Vector2d> pixel = camera.Project(p);
    if (!pixel || !camera.InImage(*pixel)) continue;
    points->push_back(p);
    pixels->push_back(*pixel + Eigen::Vector2d(noise(rng), noise(rng)));
  }
}

// The centroids of `points` in every camera of `rig`, with Gaussian pixel noise; each view is
// dropped with probability `dropout`. truth[c][k] is the point index of centroid k of camera c.
inline std::vector<std::vector<Centroid>> ProjectPoints(const Rig& rig,
                                                        const std::vector<Eigen::Vector3d>& points,
                                                        double noise_px, double dropout,
                                                        std::mt19937* rng,
                                                        std::vector<std::vector<int>>* truth) {
  std::normal_distribution<double> noise(0.0, noise_px);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<std::vector<Centroid>> out(rig.cameras.size());
  if (truth) truth->assign(rig.cameras.size(), {});
  for (size_t c = 0; c < rig.cameras.size(); ++c)
    for (size_t i = 0; i < points.size(); ++i) {
      const std::optional<Eigen::Vector2d> pixel = rig.cameras[c].Project(points[i]);
      if (!pixel || !rig.cameras[c].InImage(*pixel)) continue;
      if (uniform(*rng) < dropout) continue;
      Centroid centroid;
      centroid.pixel = *pixel + Eigen::Vector2d(noise(*rng), noise(*rng));
      centroid.radius = 4.0;
      out[c].push_back(centroid);
      if (truth) (*truth)[c].push_back(static_cast<int>(i));
    }
  return out;
}

// Comparison of reconstructed trajectories with truth, matching every reconstructed sample to the
// nearest truth marker of its frame (no labels needed).
struct NearestMatch {
  double rmse_m = 0.0;         // over matched samples
  double coverage = 0.0;       // share of valid truth samples that some output sample matched
  double matched_share = 0.0;  // share of measured output samples within the gate of a truth one
  long matched = 0;
};

inline NearestMatch MatchByNearest(const MarkerTrajectories& output,
                                   const MarkerTrajectories& truth, double gate_m,
                                   int frame_offset = 0) {
  NearestMatch result;
  long output_samples = 0, truth_samples = 0, truth_hit = 0;
  double sum = 0.0;
  for (int f = 0; f < output.num_frames; ++f) {
    const int g = f + frame_offset;
    if (g < 0 || g >= truth.num_frames) continue;
    std::vector<char> hit(truth.num_markers(), 0);
    for (int m = 0; m < output.num_markers(); ++m) {
      if (!(output.residuals[output.Index(f, m)] > 0.0f)) continue;  // measured only
      ++output_samples;
      double best = gate_m;
      int best_marker = -1;
      for (int t = 0; t < truth.num_markers(); ++t) {
        if (!truth.Valid(g, t)) continue;
        const double d = (output.At(f, m) - truth.At(g, t)).norm();
        if (d < best) {
          best = d;
          best_marker = t;
        }
      }
      if (best_marker < 0) continue;
      hit[best_marker] = 1;
      sum += best * best;
      ++result.matched;
    }
    for (int t = 0; t < truth.num_markers(); ++t)
      if (truth.Valid(g, t)) {
        ++truth_samples;
        truth_hit += hit[t];
      }
  }
  result.rmse_m = result.matched > 0 ? std::sqrt(sum / result.matched) : 0.0;
  result.coverage = truth_samples > 0 ? static_cast<double>(truth_hit) / truth_samples : 0.0;
  result.matched_share =
      output_samples > 0 ? static_cast<double>(result.matched) / output_samples : 0.0;
  return result;
}

}  // namespace hamilton::testing
