#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "synthetic/evaluation/evaluation.h"

namespace hamilton {

namespace {

void Accumulate(double value, MeanMax* stat, int* count) {
  stat->mean += value;
  stat->max = std::max(stat->max, value);
  ++*count;
}

}  // namespace

std::string EvaluationOptions::Check() const {
  if (!(label_gate_m > 0.0)) return "label_gate_m must be positive";
  return "";
}

CalibrationEvaluation EvaluateCalibration(const Rig& estimated, const Rig& truth) {
  CalibrationEvaluation result;
  result.reprojection_rms_px = estimated.error_px;
  int n = 0, n_focal = 0;
  for (const Camera& true_camera : truth.cameras) {
    const std::optional<int> index = estimated.Find(true_camera.name);
    CheckInput(index.has_value(), "rig.toml", "[" + true_camera.name + "]",
               "the calibrated rig has no camera '" + true_camera.name + "' that the truth has");
    const Camera& camera = estimated.cameras[*index];
    const double position_mm =
        1000.0 * (camera.CenterInWorld() - true_camera.CenterInWorld()).norm();
    const double rotation_deg =
        camera.cam_from_world.rotation.angularDistance(true_camera.cam_from_world.rotation) *
        180.0 / M_PI;
    result.cameras.push_back(camera.name);
    result.position_error_mm.push_back(position_mm);
    result.rotation_error_deg.push_back(rotation_deg);
    Accumulate(position_mm, &result.camera_position_error_mm, &n);
    --n;
    Accumulate(rotation_deg, &result.camera_rotation_error_deg, &n);
    for (int axis = 0; axis < 2; ++axis) {
      const double f_true = true_camera.intrinsics[kFx + axis];
      const double pct = 100.0 * std::abs(camera.intrinsics[kFx + axis] - f_true) / f_true;
      Accumulate(pct, &result.focal_error_pct, &n_focal);
    }
  }
  if (n > 0) {
    result.camera_position_error_mm.mean /= n;
    result.camera_rotation_error_deg.mean /= n;
  }
  if (n_focal > 0) result.focal_error_pct.mean /= n_focal;
  return result;
}

}  // namespace hamilton
