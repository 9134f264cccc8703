// What the bumped-camera check costs the reconstruction (docs/bumped_cameras.md): `small`, seed
// 11, reconstructed on its true rig with the check off, on with nothing moved, and on with
// cam_03 turned 0.1 deg at 1 s (found, re-solved, the frames after it reconstructed again). Run:
//   cmake --build build --target bump_check_bench && ./build/bench/bump_check_bench
#include <filesystem>

#include <benchmark/benchmark.h>

#include "reconstruct/reconstruct_session.h"
#include "synthetic/synthetic_session.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

// The session (bumped or not), written once into a temporary folder with truth/rig.toml as rig.
fs::path Session(bool bumped) {
  const fs::path dir =
      fs::temp_directory_path() / (bumped ? "hamilton_bump_bench_bumped" : "hamilton_bump_bench");
  if (fs::exists(dir / "rig.toml")) return dir;
  SyntheticSessionOptions options = SyntheticPreset("small");
  options.seed = 11;
  if (bumped) options.capture.bumps = {{2, 240, 0.1}};
  WriteSyntheticSession(GenerateSyntheticSession(options), dir);
  fs::copy_file(dir / "truth" / "rig.toml", dir / "rig.toml");
  return dir;
}

// Arg 0: check off; 1: on, nothing moved; 2: on, cam_03 bumped.
void BM_ReconstructBumpCheck(benchmark::State& state) {
  const fs::path dir = Session(state.range(0) == 2);
  ReconstructOptions options;
  options.bump_check.enabled = state.range(0) != 0;
  ReconstructSummary summary;
  for (auto _ : state) summary = ReconstructSession(dir, options);
  state.counters["check_ms"] = 1000.0 * summary.bump_check.seconds;
  state.counters["changes"] = static_cast<double>(summary.bump_check.changes.size());
}

BENCHMARK(BM_ReconstructBumpCheck)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);

}  // namespace
}  // namespace hamilton

BENCHMARK_MAIN();
