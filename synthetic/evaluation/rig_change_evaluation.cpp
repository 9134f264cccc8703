// results/rig_changes.toml against truth/bumps.toml (synthetic/evaluation/evaluation.h).
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/error.h"
#include "core/rotation/conversions.h"
#include "synthetic/evaluation/evaluation.h"

namespace hamilton {

namespace {

// The pose before changes[i]: the previous change of that camera, else the rig's pose.
Rigid3d PoseBefore(const std::vector<RigChange>& changes, size_t i, const Rig& rig,
                   const std::string& file) {
  const RigChange& change = changes[i];
  const RigChange* previous = nullptr;
  for (const RigChange& other : changes)
    if (&other != &change && other.camera == change.camera &&
        other.from_frame < change.from_frame &&
        (!previous || other.from_frame > previous->from_frame))
      previous = &other;
  if (previous) return previous->cam_from_world;
  const std::optional<int> index = rig.Find(change.camera);
  CheckInput(index.has_value(), file, "[[change]] camera",
             "camera '" + change.camera + "' is not in the rig");
  return rig.cameras[*index].cam_from_world;
}

double Degrees(double radians) { return radians * 180.0 / M_PI; }

// The camera's focal length (mean of fx and fy, pixels) after changes[i], or before it (the
// previous change of that camera, else the rig's): its `matrix` when it has one, else rig.toml's
// (a change without intrinsics keeps the rig's).
double FocalAfter(const RigChange& change, const Rig& rig, const std::string& file) {
  if (change.lens) return 0.5 * (change.lens->intrinsics[kFx] + change.lens->intrinsics[kFy]);
  const std::optional<int> index = rig.Find(change.camera);
  CheckInput(index.has_value(), file, "[[change]] camera",
             "camera '" + change.camera + "' is not in the rig");
  return 0.5 * (rig.cameras[*index].fx() + rig.cameras[*index].fy());
}

double FocalBefore(const std::vector<RigChange>& changes, size_t i, const Rig& rig,
                   const std::string& file) {
  const RigChange* previous = nullptr;
  for (const RigChange& other : changes)
    if (&other != &changes[i] && other.camera == changes[i].camera &&
        other.from_frame < changes[i].from_frame &&
        (!previous || other.from_frame > previous->from_frame))
      previous = &other;
  if (previous) return FocalAfter(*previous, rig, file);
  RigChange unchanged = changes[i];
  unchanged.lens.reset();
  return FocalAfter(unchanged, rig, file);
}

}  // namespace

RigChangeEvaluation EvaluateRigChanges(const std::vector<RigChange>& found,
                                       const std::vector<RigChange>& truth, const Rig& estimated,
                                       const Rig& true_rig, double rate_hz) {
  RigChangeEvaluation e;
  e.true_changes = static_cast<int>(truth.size());
  e.found_changes = static_cast<int>(found.size());
  std::vector<char> used(found.size(), 0);
  for (size_t t = 0; t < truth.size(); ++t) {
    int best = -1;
    for (size_t f = 0; f < found.size(); ++f) {
      if (used[f] || found[f].camera != truth[t].camera) continue;
      if (best < 0 || std::abs(found[f].from_frame - truth[t].from_frame) <
                          std::abs(found[best].from_frame - truth[t].from_frame))
        best = static_cast<int>(f);
    }
    if (best < 0) {
      ++e.missed;
      continue;
    }
    used[best] = 1;
    ++e.matched;
    const RigChange& a = found[best];
    const RigChange& b = truth[t];
    e.frame_error_max = std::max(e.frame_error_max, std::abs(a.from_frame - b.from_frame));
    e.rotation_error_deg_max =
        std::max(e.rotation_error_deg_max,
                 Degrees(AngularDistance(a.cam_from_world.rotation, b.cam_from_world.rotation)));
    e.position_error_mm_max = std::max(
        e.position_error_mm_max,
        1000.0 *
            (a.cam_from_world.InverseTranslation() - b.cam_from_world.InverseTranslation()).norm());
    // Turns as rotations of the camera frame: new_from_old = R_new R_old^-1.
    const Eigen::Quaterniond found_turn =
        a.cam_from_world.rotation *
        PoseBefore(found, best, estimated, "results/rig_changes.toml").rotation.conjugate();
    const Eigen::Quaterniond true_turn =
        b.cam_from_world.rotation *
        PoseBefore(truth, t, true_rig, "truth/bumps.toml").rotation.conjugate();
    e.turn_error_deg_max =
        std::max(e.turn_error_deg_max, Degrees(AngularDistance(found_turn, true_turn)));
    const std::string found_file = "results/rig_changes.toml";
    const std::string true_file = "truth/bumps.toml";
    const double found_focal = FocalAfter(a, estimated, found_file);
    const double true_focal = FocalAfter(b, true_rig, true_file);
    e.focal_error_percent_max =
        std::max(e.focal_error_percent_max, 100.0 * std::abs(found_focal / true_focal - 1.0));
    const double found_change = found_focal / FocalBefore(found, best, estimated, found_file);
    const double true_change = true_focal / FocalBefore(truth, t, true_rig, true_file);
    e.focal_change_error_percent_max = std::max(e.focal_change_error_percent_max,
                                                100.0 * std::abs(found_change / true_change - 1.0));
  }
  for (char u : used) e.false_changes += u ? 0 : 1;
  e.frame_error_max_s = rate_hz > 0.0 ? e.frame_error_max / rate_hz : 0.0;
  return e;
}

}  // namespace hamilton
