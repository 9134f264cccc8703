#pragma once
// The image front-end of reconstruction: marker centroids detected in the capture take's pixels
// and written as capture/<camera>.csv, the file ReconstructSession reads. A camera's take is
// either numbered images, capture/<camera>/NNNNNN.png (any digit count and image format), or one
// video, capture/<camera>.mkv (any container and codec FFmpeg reads): core/io/frame_source.h.
// Frames are synchronised across cameras by index. See docs/images.md.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/centroids.h"
#include "core/io/frame_source.h"
#include "reconstruct/blobs/blob_detector.h"

namespace hamilton {

struct ImageCentroidOptions {
  BlobOptions blobs;
  bool overwrite = false;  // also when capture/<camera>.csv exists
  // Images are decoded in parallel over frames, one camera after another; videos are decoded in
  // order by one thread each, several cameras' videos at once. 0: all hardware threads.
  int num_threads = 0;
  std::string Check() const;
};

struct ImageCentroidSummary {
  std::vector<std::string> cameras;  // cameras whose CSV was written
  std::vector<std::string> sources;  // their image folders or videos
  // Frames each of those cameras holds as far as they were read: images up to the highest frame
  // index; videos as decoded (stopped at `frames` when session.toml sets it).
  std::vector<int> camera_frames;
  // Frames per camera written: session.toml's `frames` when > 0, else the shortest camera's.
  int frames = 0;
  long centroids = 0;
  BlobSummary blobs;  // summed over every frame read, of every camera
  double seconds = 0.0;
};

// Called with the fraction done (0..1), from one thread at a time.
using ImageCentroidProgress = std::function<void(double fraction)>;

// The centroids of frames 0 .. num_frames - 1 of `source`; num_frames = 0: every frame it holds
// (images: 0 .. the highest index; videos: to the end). Throws InputError naming the file for an
// unreadable image or video, naming the missing frame's file when an image is missing below the
// highest index, and naming the folder or video with the frames found against `num_frames` when
// the source holds fewer. `summary` (summed over frames) may be null. Images are decoded on
// `num_threads` threads (0: all hardware threads), a video by this thread.
CameraCentroids DetectCameraCentroids(const FrameSource& source, int num_frames,
                                      const BlobOptions& options, int num_threads = 0,
                                      BlobSummary* summary = nullptr,
                                      const ImageCentroidProgress& progress = {});

// For every camera in `cameras` that has a take in `folder` (FindFrameSource: folder/<camera>/
// images or a video) and no folder/<camera>.csv (or always, with `overwrite`): detects the
// centroids of its frames and writes folder/<camera>.csv (WriteCentroidCsv). `frames` > 0: every
// such camera must hold that many frames (an InputError otherwise) and no more are read; 0: the
// shortest camera's count (the longer ones are cut to it). No CSV is written when any camera's
// input is bad. The capture take, the wand take (calibration/wand/) and the L-frame
// (calibration/lframe/) are all detected this way.
ImageCentroidSummary DetectTakeCentroids(const std::filesystem::path& folder,
                                         const std::vector<std::string>& cameras, int frames,
                                         const ImageCentroidOptions& options = {},
                                         const ImageCentroidProgress& progress = {});

// DetectTakeCentroids of the capture take (capture/) for the cameras of session_dir/session.toml,
// with its `frames`.
ImageCentroidSummary DetectSessionCentroids(const std::filesystem::path& session_dir,
                                            const ImageCentroidOptions& options = {},
                                            const ImageCentroidProgress& progress = {});

}  // namespace hamilton
