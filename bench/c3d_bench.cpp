// C3D read and write speed on a 40-marker x 100,000-frame float file (64 MB), next to reading the
// same bytes with fread. Throughput is in bytes of C3D file per second. Medians of 5 on 2 shared
// cores: fread 4377 MB/s, ReadC3d 709, ParseC3d 1065, ReadC3dTrajectories 382, WriteC3d 523,
// SerializeC3d 819 (docs/c3d.md).
//   build/bench/c3d_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <vector>

#include <unistd.h>

#include "core/io/c3d.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

constexpr int kMarkers = 40;
constexpr int kFrames = 100000;

struct BenchFile {
  fs::path path;
  C3dFile file;
  size_t size = 0;
};

// Set when the file is made; removed at exit (the static below outlives File()'s own static).
fs::path* made_path = nullptr;

const BenchFile& File() {
  static const BenchFile bench = [] {
    MarkerTrajectories t;
    t.rate_hz = 240.0;
    for (int m = 0; m < kMarkers; ++m) t.labels.push_back("M" + std::to_string(m));
    t.Resize(kFrames);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int f = 0; f < kFrames; ++f)
      for (int m = 0; m < kMarkers; ++m)
        if ((f + m) % 50 != 0)
          t.Set(f, m, Eigen::Vector3d(u(rng), u(rng), 1.0 + u(rng)), 0.0005f, 0x0F);
    BenchFile b;
    b.path =
        fs::temp_directory_path() / ("hamilton_c3d_bench_" + std::to_string(::getpid()) + ".c3d");
    b.file = C3dFromTrajectories(t);
    WriteC3d(b.path, b.file);
    b.size = fs::file_size(b.path);
    made_path = new fs::path(b.path);  // never freed: must outlive every other static
    return b;
  }();
  return bench;
}

void BM_FreadBaseline(benchmark::State& state) {
  const BenchFile& b = File();
  std::vector<uint8_t> buffer(b.size);
  for (auto _ : state) {
    FILE* f = std::fopen(b.path.c_str(), "rb");
    const size_t n = std::fread(buffer.data(), 1, buffer.size(), f);
    std::fclose(f);
    benchmark::DoNotOptimize(n);
    benchmark::DoNotOptimize(buffer.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * b.size));
}
BENCHMARK(BM_FreadBaseline)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReadC3d(benchmark::State& state) {
  const BenchFile& b = File();
  for (auto _ : state) {
    C3dFile file = ReadC3d(b.path);
    benchmark::DoNotOptimize(file.points.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * b.size));
}
BENCHMARK(BM_ReadC3d)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ParseC3dFromMemory(benchmark::State& state) {
  const BenchFile& b = File();
  const std::vector<uint8_t> bytes = SerializeC3d(b.file);
  for (auto _ : state) {
    C3dFile file = ParseC3d(bytes, "bench.c3d");
    benchmark::DoNotOptimize(file.points.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * b.size));
}
BENCHMARK(BM_ParseC3dFromMemory)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReadC3dTrajectories(benchmark::State& state) {
  const BenchFile& b = File();
  for (auto _ : state) {
    MarkerTrajectories t = ReadC3dTrajectories(b.path);
    benchmark::DoNotOptimize(t.positions.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * b.size));
}
BENCHMARK(BM_ReadC3dTrajectories)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WriteC3d(benchmark::State& state) {
  const BenchFile& b = File();
  const fs::path out = b.path.string() + ".out.c3d";
  for (auto _ : state) WriteC3d(out, b.file);
  fs::remove(out);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * b.size));
}
BENCHMARK(BM_WriteC3d)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SerializeC3d(benchmark::State& state) {
  const BenchFile& b = File();
  for (auto _ : state) {
    std::vector<uint8_t> bytes = SerializeC3d(b.file);
    benchmark::DoNotOptimize(bytes.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * b.size));
}
BENCHMARK(BM_SerializeC3d)->Unit(benchmark::kMillisecond)->UseRealTime();

// Removes the temporary file when the program ends.
struct Cleanup {
  ~Cleanup() {
    std::error_code ignored;
    if (made_path) fs::remove(*made_path, ignored);
  }
} cleanup;

}  // namespace
}  // namespace hamilton

BENCHMARK_MAIN();
