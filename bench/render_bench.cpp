// Rendering speed: one capture frame and one calibration frame of the `small` preset's first
// camera (1280 x 1024).
#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>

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

// PNG size and encoding time of capture frames: args are the zlib level and the read noise in
// tenths of a grey level (the size is all noise: the background's read noise dominates).
void BM_CapturePng(benchmark::State& state) {
  const SyntheticSession& session = Session();
  CaptureRenderOptions options;
  options.read_noise = state.range(1) / 10.0;
  std::vector<cv::Mat> frames;
  for (int f = 100; f < 110; ++f) frames.push_back(RenderCaptureFrame(session, 0, f, options));
  std::vector<uint8_t> buffer;
  size_t bytes = 0, count = 0;
  for (auto _ : state) {
    cv::imencode(".png", frames[count % frames.size()], buffer,
                 {cv::IMWRITE_PNG_COMPRESSION, static_cast<int>(state.range(0))});
    bytes += buffer.size();
    ++count;
  }
  state.counters["KB_per_frame"] = bytes / 1e3 / static_cast<double>(count);
}
BENCHMARK(BM_CapturePng)
    ->Args({1, 10})
    ->Args({9, 10})
    ->Args({1, 5})
    ->Args({1, 0})
    ->Args({9, 0})
    ->Unit(benchmark::kMillisecond);

void BM_CapturePngDecode(benchmark::State& state) {
  const SyntheticSession& session = Session();
  std::vector<uint8_t> buffer;
  cv::imencode(".png", RenderCaptureFrame(session, 0, 100, CaptureRenderOptions()), buffer,
               {cv::IMWRITE_PNG_COMPRESSION, 1});
  for (auto _ : state) benchmark::DoNotOptimize(cv::imdecode(buffer, cv::IMREAD_GRAYSCALE).data);
}
BENCHMARK(BM_CapturePngDecode)->Unit(benchmark::kMillisecond);

void BM_UndistortionMap(benchmark::State& state) {
  const Camera& camera = Session().rig.cameras[0];
  for (auto _ : state) benchmark::DoNotOptimize(UndistortionMap(camera).data);
}
BENCHMARK(BM_UndistortionMap)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hamilton

BENCHMARK_MAIN();
