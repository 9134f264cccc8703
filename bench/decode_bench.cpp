// Decoding capture frames, per core: what limits an image session (docs/images.md). 24 rendered
// capture frames of `small`'s first camera (1280 x 1024, 45 markers, noise and reflections as
// `hamilton synth --images` renders them) as PNGs written as synth writes them (zlib level 1) and
// as one grey FFV1 video (what `synth --capture-video` writes). Each row decodes every frame in
// turn to an 8-bit grey image; frames/s are per CPU-second of the whole process (FFmpeg's own
// threads included), so they are per core whatever the machine. Rows:
//   png/cv_imread          cv::imread(IMREAD_GRAYSCALE): libpng + zlib (the peer)
//   png/libspng            libspng 0.7 to G8, buffers reused, CRC checks on (when found at build)
//   png/hamilton           GreyPngDecoder (core/io/grey_png.h): libdeflate + the five row filters
//   ffv1/cv_videocapture   cv::VideoCapture::read + ToGrey8 (the peer: BGR and back)
//   ffv1/hamilton          GreyVideoReader (core/io/grey_video.h), one decoder thread
//   detect                 DetectBlobs on the decoded frame, for scale
// Run: cmake --build build --target decode_bench && taskset -c 1 build/bench/decode_bench
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#ifdef HAMILTON_HAVE_SPNG
#include <spng.h>
#endif

#include "core/io/frame_source.h"
#include "core/io/grey_png.h"
#include "core/io/grey_video.h"
#include "reconstruct/blobs/blob_detector.h"
#include "synthetic/render/capture_render.h"
#include "synthetic/synthetic_session.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;
constexpr int kFrames = 24;

struct Frames {
  fs::path dir;
  std::vector<fs::path> pngs;
  fs::path video;
  cv::Mat first;
};

const Frames& TheFrames() {
  static const Frames frames = [] {
    Frames f;
    f.dir = fs::temp_directory_path() / "hamilton_decode_bench";
    fs::remove_all(f.dir);
    fs::create_directories(f.dir);
    SyntheticSessionOptions options = SyntheticPreset("small");
    options.seed = 3;
    const SyntheticSession session = GenerateSyntheticSession(options);
    CaptureRenderOptions render;
    render.self_occlusion = false;
    f.video = f.dir / "cam_01.mkv";
    const Camera& camera = session.rig.cameras[0];
    cv::VideoWriter writer(f.video.string(), cv::CAP_FFMPEG,
                           cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 240,
                           cv::Size(camera.width, camera.height), /*isColor=*/false);
    for (int i = 0; i < kFrames; ++i) {
      const cv::Mat image = RenderCaptureFrame(session, 0, 10 * i, render);
      if (i == 0) f.first = image;
      char name[32];
      std::snprintf(name, sizeof(name), "%06d.png", i);
      f.pngs.push_back(f.dir / name);
      cv::imwrite(f.pngs.back().string(), image, {cv::IMWRITE_PNG_COMPRESSION, 1});
      writer.write(image);
    }
    return f;
  }();
  return frames;
}

void Finish(benchmark::State& state, long frames) {
  state.SetItemsProcessed(frames);
  state.counters["frames/s/core"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}

void BM_PngImread(benchmark::State& state) {
  const Frames& f = TheFrames();
  long n = 0;
  for (auto _ : state) {
    cv::Mat image = cv::imread(f.pngs[n++ % kFrames].string(), cv::IMREAD_GRAYSCALE);
    benchmark::DoNotOptimize(image.data);
  }
  Finish(state, n);
}
BENCHMARK(BM_PngImread)->Name("png/cv_imread")->MeasureProcessCPUTime();

#ifdef HAMILTON_HAVE_SPNG
void BM_PngSpng(benchmark::State& state) {
  const Frames& f = TheFrames();
  std::vector<std::uint8_t> bytes;
  long n = 0;
  for (auto _ : state) {
    const fs::path& path = f.pngs[n++ % kFrames];
    bytes.resize(fs::file_size(path));
    std::ifstream(path, std::ios::binary)
        .read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    spng_ctx* ctx = spng_ctx_new(0);
    spng_set_png_buffer(ctx, bytes.data(), bytes.size());
    spng_ihdr header;
    spng_get_ihdr(ctx, &header);
    cv::Mat image(static_cast<int>(header.height), static_cast<int>(header.width), CV_8U);
    if (spng_decode_image(ctx, image.data, image.total(), SPNG_FMT_G8, 0) != 0)
      state.SkipWithError("libspng failed");
    spng_ctx_free(ctx);
    benchmark::DoNotOptimize(image.data);
  }
  Finish(state, n);
}
BENCHMARK(BM_PngSpng)->Name("png/libspng")->MeasureProcessCPUTime();
#endif

void BM_PngHamilton(benchmark::State& state) {
  const Frames& f = TheFrames();
  GreyPngDecoder decoder;
  long n = 0;
  for (auto _ : state) {
    cv::Mat image;
    if (!decoder.Decode(f.pngs[n++ % kFrames], &image)) state.SkipWithError("not decoded");
    benchmark::DoNotOptimize(image.data);
  }
  Finish(state, n);
}
BENCHMARK(BM_PngHamilton)->Name("png/hamilton")->MeasureProcessCPUTime();

void BM_VideoCapture(benchmark::State& state) {
  const Frames& f = TheFrames();
  long n = 0;
  for (auto _ : state) {
    cv::VideoCapture capture(f.video.string(), cv::CAP_FFMPEG);
    cv::Mat frame;
    while (capture.read(frame)) {
      cv::Mat grey = ToGrey8(frame);
      benchmark::DoNotOptimize(grey.data);
      ++n;
    }
  }
  Finish(state, n);
}
BENCHMARK(BM_VideoCapture)->Name("ffv1/cv_videocapture")->MeasureProcessCPUTime()->Iterations(3);

void BM_VideoHamilton(benchmark::State& state) {
  const Frames& f = TheFrames();
  long n = 0;
  for (auto _ : state) {
    std::unique_ptr<GreyVideoReader> reader = GreyVideoReader::Open(f.video, 1);
    if (!reader) {
      state.SkipWithError("not a grey video");
      break;
    }
    cv::Mat grey;
    while (reader->Read(&grey)) {
      benchmark::DoNotOptimize(grey.data);
      ++n;
    }
  }
  Finish(state, n);
}
BENCHMARK(BM_VideoHamilton)->Name("ffv1/hamilton")->MeasureProcessCPUTime()->Iterations(3);

void BM_Detect(benchmark::State& state) {
  const Frames& f = TheFrames();
  long n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(DetectBlobs(f.first, BlobOptions()));
    ++n;
  }
  Finish(state, n);
}
BENCHMARK(BM_Detect)->Name("detect")->MeasureProcessCPUTime();

}  // namespace
}  // namespace hamilton

BENCHMARK_MAIN();
