// The wand calibration of 8 cameras x 2400 frames (the `small` rig with its wand take: 20 s at
// 120 Hz) next to the board calibration of `small` (240 board frames). In memory: the takes go
// straight into CalibrateWand and CalibrateRig. Run:
//   cmake --build build --target wand_calibration_bench && ./build/bench/wand_calibration_bench
#include <benchmark/benchmark.h>

#include "calib/calibrate_rig.h"
#include "calib/wand/calibrate_wand.h"
#include "synthetic/synthetic_session.h"

namespace hamilton {
namespace {

const SyntheticSession& Session() {
  static const SyntheticSession session = [] {
    SyntheticSessionOptions options = SyntheticPreset("small");
    options.seed = 11;
    options.wand_take = true;  // and the board take, for the comparison
    return GenerateSyntheticSession(options);
  }();
  return session;
}

void BM_WandCalibration(benchmark::State& state) {
  const SyntheticSession& session = Session();
  std::vector<WandCalibrationInput> inputs;
  for (size_t c = 0; c < session.rig.cameras.size(); ++c) {
    WandCalibrationInput& input = inputs.emplace_back();
    const Camera& truth = session.rig.cameras[c];
    input.name = truth.name;
    Eigen::Matrix3d K;
    K << *session.config.focal_px, 0, 0.5 * (truth.width - 1), 0, *session.config.focal_px,
        0.5 * (truth.height - 1), 0, 0, 1;
    input.first = MakeCamera(truth.name, truth.width, truth.height, K, {}, Rigid3d());
    input.wand = session.wand.centroids[c];
    input.lframe = session.lframe[c];
    input.lframe_file = "calibration/lframe/" + truth.name + ".csv";
  }
  WandCalibrationSummary summary;
  for (auto _ : state)
    benchmark::DoNotOptimize(CalibrateWand(session.config.wand_markers_m,
                                           session.config.lframe_markers_m, inputs,
                                           WandCalibrationOptions(), &summary));
  state.counters["centroids"] = summary.points_used;
  state.counters["wand_frames"] = summary.frames_used;
  state.counters["rms_px"] = summary.rms_px;
}

void BM_BoardCalibration(benchmark::State& state) {
  const SyntheticSession& session = Session();
  std::vector<RigCalibrationInput> cameras;
  for (size_t c = 0; c < session.rig.cameras.size(); ++c) {
    RigCalibrationInput& camera = cameras.emplace_back();
    camera.name = session.rig.cameras[c].name;
    camera.width = session.rig.cameras[c].width;
    camera.height = session.rig.cameras[c].height;
    camera.calibration = session.calibration.corners[c];
    camera.floor = session.floor.corners[c];
  }
  RigCalibrationSummary summary;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        CalibrateRig(*session.config.board, cameras, RigCalibrationOptions(), &summary));
  state.counters["corners"] = summary.num_observations;
  state.counters["rms_px"] = summary.rms_px;
}

BENCHMARK(BM_WandCalibration)->Unit(benchmark::kSecond)->Iterations(2);
BENCHMARK(BM_BoardCalibration)->Unit(benchmark::kSecond)->Iterations(2);

}  // namespace
}  // namespace hamilton

BENCHMARK_MAIN();
