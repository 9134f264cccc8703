#include "reconstruct/blobs/image_centroids.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include <opencv2/imgcodecs.hpp>

#include "core/error.h"
#include "core/io/text_io.h"
#include "core/session.h"

namespace hamilton {

namespace {

std::filesystem::path FramePath(const std::filesystem::path& folder, int frame) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.png", frame);
  return folder / name;
}

void Add(BlobSummary* total, const BlobSummary& s) {
  total->components += s.components;
  total->accepted += s.accepted;
  total->rejected_size += s.rejected_size;
  total->rejected_border += s.rejected_border;
  total->rejected_shape += s.rejected_shape;
  total->split += s.split;
}

}  // namespace

std::string ImageCentroidOptions::Check() const {
  if (num_threads < 0) return "num_threads must not be negative";
  return blobs.Check();
}

CameraCentroids DetectCameraCentroids(const std::filesystem::path& folder, int num_frames,
                                      const BlobOptions& options, int num_threads,
                                      BlobSummary* summary, const ImageCentroidProgress& progress) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "BlobOptions: " + problem);
  CheckArgument(num_frames >= 0, "DetectCameraCentroids: negative frame count");
  CameraCentroids result;
  result.frames.resize(num_frames);
  int threads =
      num_threads > 0 ? num_threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, std::max(1, num_frames));
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;
  std::exception_ptr error;
  BlobSummary total;
  int done = 0;
  auto worker = [&] {
    BlobSummary mine;
    for (int f = next++; f < num_frames && !failed; f = next++) {
      try {
        const std::filesystem::path path = FramePath(folder, f);
        const cv::Mat image = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
        CheckInput(!image.empty(), path.string(), "", "missing or unreadable capture image");
        BlobSummary s;
        result.frames[f] = DetectBlobs(image, options, &s);
        Add(&mine, s);
        if (progress) {
          std::lock_guard<std::mutex> lock(mutex);
          progress(static_cast<double>(++done) / num_frames);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
    std::lock_guard<std::mutex> lock(mutex);
    Add(&total, mine);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (summary) *summary = total;
  return result;
}

ImageCentroidSummary DetectSessionCentroids(const std::filesystem::path& session_dir,
                                            const ImageCentroidOptions& options,
                                            const ImageCentroidProgress& progress) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "ImageCentroidOptions: " + problem);
  const auto start = std::chrono::steady_clock::now();
  const SessionPaths paths(session_dir);
  const SessionConfig config = ReadSessionToml(paths.session_toml());
  std::vector<std::string> todo;
  for (const std::string& camera : config.cameras) {
    const std::filesystem::path folder = paths.root / "capture" / camera;
    if (!std::filesystem::is_directory(folder)) continue;
    if (!options.overwrite && std::filesystem::exists(paths.capture_csv(camera))) continue;
    todo.push_back(camera);
  }
  ImageCentroidSummary summary;
  summary.frames = config.frames;
  for (size_t i = 0; i < todo.size(); ++i) {
    const auto camera_progress = [&](double fraction) {
      if (progress) progress((static_cast<double>(i) + fraction) / todo.size());
    };
    BlobSummary blobs;
    const CameraCentroids centroids =
        DetectCameraCentroids(paths.root / "capture" / todo[i], config.frames, options.blobs,
                              options.num_threads, &blobs, camera_progress);
    WriteCentroidCsv(paths.capture_csv(todo[i]), centroids);
    Add(&summary.blobs, blobs);
    for (const auto& frame : centroids.frames) summary.centroids += static_cast<long>(frame.size());
    summary.cameras.push_back(todo[i]);
  }
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace hamilton
