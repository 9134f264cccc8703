// Whole-pipeline speed on the `small` synthetic session (8 cameras, 240 Hz, 2 s): calibration,
// reconstruction and solve, each reported in frames per second of the capture take and as a
// real-time factor (take duration / stage time); and reconstruction on the `hard` session (the same
// rig, 6 s of a fast gait with reflections, spurious blobs, merges and long occlusions) on its true
// rig, next to small's. Run:
//   cmake --build build --target pipeline_bench && ./build/bench/pipeline_bench
// The session is generated once into a temporary folder; each stage reads the previous one's
// output.
#include <filesystem>

#include <benchmark/benchmark.h>

#include "calib/calibrate_rig.h"
#include "core/io/text_io.h"
#include "reconstruct/reconstruct_session.h"
#include "solve/solve_session.h"
#include "synthetic/synthetic_session.h"

namespace hamilton {
namespace {

const std::filesystem::path& SessionDir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / "hamilton_pipeline_bench";
    std::filesystem::remove_all(d);
    SyntheticSessionOptions options = SyntheticPreset("small");
    options.seed = 11;
    WriteSyntheticSession(GenerateSyntheticSession(options), d);
    // The stages' speed with the true skeleton (subject calibration is not timed here).
    std::filesystem::copy_file(d / "truth" / "skeleton.toml", d / "skeleton.toml");
    return d;
  }();
  return dir;
}

// The hard session, with its true rig as rig.toml (its calibration is not what is measured).
const std::filesystem::path& HardSessionDir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d = std::filesystem::temp_directory_path() / "hamilton_hard_bench";
    std::filesystem::remove_all(d);
    SyntheticSessionOptions options = SyntheticPreset("hard");
    options.seed = 11;
    WriteSyntheticSession(GenerateSyntheticSession(options), d);
    std::filesystem::copy_file(d / "truth" / "rig.toml", SessionPaths(d).rig_toml());
    return d;
  }();
  return dir;
}

void SetRates(benchmark::State& state, int frames, double rate_hz) {
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(frames),
                                                  benchmark::Counter::kIsIterationInvariantRate);
  state.counters["realtime_x"] =
      benchmark::Counter(frames / rate_hz, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Calibrate(benchmark::State& state) {
  const SessionConfig session = ReadSessionToml(SessionPaths(SessionDir()).session_toml());
  for (auto _ : state) {
    RigCalibrationSummary summary;
    const Rig rig = CalibrateSession(SessionDir(), RigCalibrationOptions{}, &summary);
    WriteRigToml(SessionPaths(SessionDir()).rig_toml(), rig);
  }
  SetRates(state, session.frames, session.rate_hz);
}

void BM_Reconstruct(benchmark::State& state) {
  const SessionConfig session = ReadSessionToml(SessionPaths(SessionDir()).session_toml());
  ReconstructOptions options;
  options.num_threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(ReconstructSession(SessionDir(), options));
  SetRates(state, session.frames, session.rate_hz);
}

void BM_ReconstructHard(benchmark::State& state) {
  const SessionConfig session = ReadSessionToml(SessionPaths(HardSessionDir()).session_toml());
  ReconstructOptions options;
  options.num_threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(ReconstructSession(HardSessionDir(), options));
  SetRates(state, session.frames, session.rate_hz);
}

void BM_Solve(benchmark::State& state) {
  const SessionConfig session = ReadSessionToml(SessionPaths(SessionDir()).session_toml());
  for (auto _ : state) benchmark::DoNotOptimize(SolveSession(SessionDir()));
  SetRates(state, session.frames, session.rate_hz);
}

// Registered in pipeline order: each stage needs the files of the one before.
BENCHMARK(BM_Calibrate)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Reconstruct)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Solve)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_ReconstructHard)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
}  // namespace hamilton

BENCHMARK_MAIN();
