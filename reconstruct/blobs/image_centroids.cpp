#include "reconstruct/blobs/image_centroids.h"

#include <algorithm>
#include <chrono>
#include <mutex>

#include "core/error.h"
#include "core/io/text_io.h"
#include "core/parallel.h"
#include "core/session.h"

namespace hamilton {

namespace fs = std::filesystem;

namespace {

void Add(BlobSummary* total, const BlobSummary& s) {
  total->components += s.components;
  total->accepted += s.accepted;
  total->rejected_size += s.rejected_size;
  total->rejected_border += s.rejected_border;
  total->rejected_shape += s.rejected_shape;
  total->split += s.split;
}

// One camera's detections, before they are cut to the session's frame count.
struct Take {
  CameraCentroids centroids;
  BlobSummary blobs;
  int frames_found = 0;  // images: the highest index + 1; videos: the frames decoded
};

// The file that frame `frame` would be in, named like the nearest numbered image after it (digit
// count, zero padding, extension), for the error that says it is missing.
fs::path MissingImagePath(const FrameSource& source, int frame) {
  auto after = std::lower_bound(source.images.begin(), source.images.end(),
                                std::make_pair(frame, fs::path()));
  const auto& [index, like] = after != source.images.end() ? *after : source.images.back();
  const std::string stem = like.stem().string();
  std::string digits = std::to_string(frame);
  if (stem.size() > std::to_string(index).size() && digits.size() < stem.size())
    digits.insert(0, stem.size() - digits.size(), '0');  // zero-padded names
  return source.path / (digits + like.extension().string());
}

// The image files of frames 0 .. n - 1, n = the highest index + 1, at most max_frames (> 0).
// Throws InputError when fewer than `required` frames are there or one below n is missing.
std::vector<fs::path> ImageFrames(const FrameSource& source, int max_frames, int required) {
  CheckInput(!source.images.empty(), source.path.string(), "", "no numbered images");
  const auto& [highest, last] = source.images.back();
  CheckInput(highest + 1 >= required, source.path.string(), "",
             "the images end at frame " + std::to_string(highest) + " (" +
                 last.filename().string() + "): " + std::to_string(highest + 1) +
                 " frames found, " + std::to_string(required) + " expected");
  const int n = max_frames > 0 ? std::min(max_frames, highest + 1) : highest + 1;
  std::vector<fs::path> files(n);
  for (const auto& [frame, path] : source.images)
    if (frame < n) files[frame] = path;
  for (int f = 0; f < n; ++f)
    CheckInput(!files[f].empty(), MissingImagePath(source, f).string(), "",
               "missing capture image for frame " + std::to_string(f) + " (the folder holds " +
                   "frames up to " + std::to_string(highest) + ")");
  return files;
}

// Images decode in parallel over frames: decoding (PNG: ~4 ms a megapixel frame, docs/images.md)
// is the cost.
Take DetectImages(const FrameSource& source, int max_frames, int required,
                  const BlobOptions& options, int num_threads,
                  const std::function<void()>& frame_done) {
  const std::vector<fs::path> files = ImageFrames(source, max_frames, required);
  const int n = static_cast<int>(files.size());
  Take take;
  take.frames_found = source.images.back().first + 1;
  take.centroids.frames.resize(n);
  std::vector<cv::Size> sizes(n);
  std::vector<BlobSummary> blobs(n);
  ParallelFor(n, num_threads, [&](long f, int) {
    const cv::Mat image = ReadGreyImage(files[f]);
    sizes[f] = image.size();
    take.centroids.frames[f] = DetectBlobs(image, options, &blobs[f]);
    if (frame_done) frame_done();
  });
  for (int f = 0; f < n; ++f) {
    CheckInput(sizes[f] == sizes[0], files[f].string(), "",
               "the image is " + std::to_string(sizes[f].width) + " x " +
                   std::to_string(sizes[f].height) + " px, frame 0 (" +
                   files[0].filename().string() + ") " + std::to_string(sizes[0].width) + " x " +
                   std::to_string(sizes[0].height));
    Add(&take.blobs, blobs[f]);
  }
  return take;
}

// A video decodes in order on this thread, each frame's blobs detected as it comes: decoding
// (FFV1: ~30 ms a megapixel frame) costs hundreds of times the detection (~0.09 ms), so a
// separate detection thread would gain nothing (docs/images.md, "Capture videos").
Take DetectVideo(const FrameSource& source, int max_frames, int required,
                 const BlobOptions& options, const std::function<void()>& frame_done) {
  Take take;
  take.frames_found = ForEachFrame(
      source,
      [&](int, const cv::Mat& grey) {
        BlobSummary s;
        take.centroids.frames.push_back(DetectBlobs(grey, options, &s));
        Add(&take.blobs, s);
        if (frame_done) frame_done();
        return true;
      },
      1, max_frames);
  CheckInput(take.frames_found >= required, source.path.string(), "",
             "the video ends after " + std::to_string(take.frames_found) + " frames, " +
                 std::to_string(required) + " expected");
  return take;
}

Take DetectTake(const FrameSource& source, int max_frames, int required, const BlobOptions& options,
                int num_threads, const std::function<void()>& frame_done) {
  return source.is_video()
             ? DetectVideo(source, max_frames, required, options, frame_done)
             : DetectImages(source, max_frames, required, options, num_threads, frame_done);
}

// Counts frames done over `total` and reports the fraction, from one thread at a time.
class FrameCounter {
 public:
  FrameCounter(long total, const ImageCentroidProgress& progress)
      : total_(std::max(1L, total)), progress_(progress) {}
  std::function<void()> Callback() {
    if (!progress_) return {};
    return [this] {
      std::lock_guard<std::mutex> lock(mutex_);
      progress_(std::min(1.0, static_cast<double>(++done_) / static_cast<double>(total_)));
    };
  }

 private:
  long total_;
  long done_ = 0;
  const ImageCentroidProgress& progress_;
  std::mutex mutex_;
};

struct CameraJob {
  std::string camera;
  FrameSource source;
  Take take;
};

// The cameras with a take in `folder` (images or a video) and, unless `overwrite`, no
// folder/<camera>.csv yet.
std::vector<CameraJob> FindJobs(const fs::path& folder, const std::vector<std::string>& cameras,
                                bool overwrite) {
  std::vector<CameraJob> jobs;
  for (const std::string& camera : cameras) {
    std::optional<FrameSource> source = FindFrameSource(folder, camera);
    if (!source) continue;
    if (!overwrite && fs::exists(folder / (camera + ".csv"))) continue;
    jobs.push_back({camera, std::move(*source), {}});
  }
  return jobs;
}

// Detects every job's take: image folders one after another, each over `threads` threads; then
// the videos, up to `threads` of them at once, one decoder each. `required` > 0: every camera
// must hold that many frames, and no more are read; 0: every camera to its end, but no further
// than the shortest image folder.
void DetectJobs(std::vector<CameraJob>* jobs, int required, const BlobOptions& options, int threads,
                const ImageCentroidProgress& progress) {
  int max_frames = required;
  if (required == 0)
    for (const CameraJob& job : *jobs)
      if (!job.source.is_video())
        max_frames = max_frames == 0 ? job.source.images.back().first + 1
                                     : std::min(max_frames, job.source.images.back().first + 1);
  // Bad input fails here, before minutes of decoding: missing images, videos that do not open.
  for (const CameraJob& job : *jobs) {
    if (job.source.is_video())
      FrameSize(job.source);
    else
      ImageFrames(job.source, max_frames, required);
  }
  long total = 0;
  for (const CameraJob& job : *jobs) total += ApproximateFrameCount(job.source, 1, max_frames);
  FrameCounter counter(total, progress);
  const std::function<void()> frame_done = counter.Callback();
  std::vector<CameraJob*> videos;
  for (CameraJob& job : *jobs) {
    if (job.source.is_video()) {
      videos.push_back(&job);
      continue;
    }
    job.take = DetectTake(job.source, max_frames, required, options, threads, frame_done);
  }
  ParallelFor(static_cast<long>(videos.size()), threads, [&](long i, int) {
    videos[i]->take = DetectTake(videos[i]->source, max_frames, required, options, 1, frame_done);
  });
}

}  // namespace

std::string ImageCentroidOptions::Check() const {
  if (num_threads < 0) return "num_threads must not be negative";
  return blobs.Check();
}

CameraCentroids DetectCameraCentroids(const FrameSource& source, int num_frames,
                                      const BlobOptions& options, int num_threads,
                                      BlobSummary* summary, const ImageCentroidProgress& progress) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "BlobOptions: " + problem);
  CheckArgument(num_frames >= 0, "DetectCameraCentroids: negative frame count");
  CheckArgument(num_threads >= 0, "DetectCameraCentroids: negative thread count");
  FrameCounter counter(progress ? ApproximateFrameCount(source, 1, num_frames) : 1, progress);
  Take take = DetectTake(source, num_frames, num_frames, options, num_threads, counter.Callback());
  if (summary) *summary = take.blobs;
  return std::move(take.centroids);
}

ImageCentroidSummary DetectTakeCentroids(const fs::path& folder,
                                         const std::vector<std::string>& cameras, int frames,
                                         const ImageCentroidOptions& options,
                                         const ImageCentroidProgress& progress) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "ImageCentroidOptions: " + problem);
  CheckArgument(frames >= 0, "DetectTakeCentroids: negative frame count");
  const auto start = std::chrono::steady_clock::now();
  std::vector<CameraJob> jobs = FindJobs(folder, cameras, options.overwrite);
  DetectJobs(&jobs, frames, options.blobs, options.num_threads, progress);
  ImageCentroidSummary summary;
  summary.frames = frames;
  if (summary.frames == 0 && !jobs.empty()) {
    summary.frames = jobs.front().take.frames_found;
    for (const CameraJob& job : jobs)
      summary.frames = std::min(summary.frames, job.take.frames_found);
  }
  for (CameraJob& job : jobs) {
    job.take.centroids.frames.resize(summary.frames);  // cut the longer cameras
    Add(&summary.blobs, job.take.blobs);
    for (const auto& frame : job.take.centroids.frames)
      summary.centroids += static_cast<long>(frame.size());
    summary.cameras.push_back(job.camera);
    summary.sources.push_back(job.source.path.string());
    summary.camera_frames.push_back(job.take.frames_found);
  }
  // Written only once every camera was read, so bad input leaves no CSV behind.
  for (const CameraJob& job : jobs)
    WriteCentroidCsv(folder / (job.camera + ".csv"), job.take.centroids);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

ImageCentroidSummary DetectSessionCentroids(const fs::path& session_dir,
                                            const ImageCentroidOptions& options,
                                            const ImageCentroidProgress& progress) {
  const SessionPaths paths(session_dir);
  const SessionConfig config = ReadSessionToml(paths.session_toml());
  return DetectTakeCentroids(paths.root / "capture", config.cameras, config.frames, options,
                             progress);
}

}  // namespace hamilton
