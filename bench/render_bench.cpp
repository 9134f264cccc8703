// Rendering speed: one capture frame and one calibration frame of the `small` preset's first
// camera (1280 x 1024).
#include <benchmark/benchmark.h>

#include "synthetic/render/board_render.h"
#include "synthetic/render/capture_render.h"

namespace hamilton {
namespace {

const SyntheticSession& Session() {
  static const SyntheticSession session = GenerateSyntheticSession(SyntheticPreset("small"));
  return session;
}

void BM_RenderCaptureFrame(benchmark::State& state) {
  const SyntheticSession& session = Session();
  CaptureRenderOptions options;
  int frame = 0;
  for (auto _ : state) {
    cv::Mat image = RenderCaptureFrame(session, 0, frame, options);
    benchmark::DoNotOptimize(image.data);
    frame = (frame + 7) % session.config.frames;
  }
}
BENCHMARK(BM_RenderCaptureFrame)->Unit(benchmark::kMillisecond);

void BM_RenderBoardView(benchmark::State& state) {
  const SyntheticSession& session = Session();
  BoardRenderOptions options;
  const BoardTexture texture(session.options.board, options);
  const Camera& camera = session.rig.cameras[0];
  const cv::Mat map = UndistortionMap(camera);
  int frame = 0;
  for (auto _ : state) {
    cv::Mat image = RenderBoardView(
        camera, map, texture, session.calibration.world_from_board[frame], 0.8, 10.0, options, 1);
    benchmark::DoNotOptimize(image.data);
    frame = (frame + 1) % static_cast<int>(session.calibration.world_from_board.size());
  }
}
BENCHMARK(BM_RenderBoardView)->Unit(benchmark::kMillisecond);

void BM_UndistortionMap(benchmark::State& state) {
  const Camera& camera = Session().rig.cameras[0];
  for (auto _ : state) benchmark::DoNotOptimize(UndistortionMap(camera).data);
}
BENCHMARK(BM_UndistortionMap)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hamilton

BENCHMARK_MAIN();
