#pragma once
// The image front-end of reconstruction: marker centroids detected in capture images
// (capture/<camera>/NNNNNN.png, 6-digit frame index) and written as capture/<camera>.csv, the file
// ReconstructSession reads.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/centroids.h"
#include "reconstruct/blobs/blob_detector.h"

namespace hamilton {

struct ImageCentroidOptions {
  BlobOptions blobs;
  bool overwrite = false;  // also when capture/<camera>.csv exists
  int num_threads = 0;     // over frames; 0: all hardware threads
  std::string Check() const;
};

struct ImageCentroidSummary {
  std::vector<std::string> cameras;  // cameras whose CSV was written
  int frames = 0;                    // per camera
  long centroids = 0;
  BlobSummary blobs;  // summed over every frame and camera
  double seconds = 0.0;
};

// Called with the fraction done (0..1), from one thread at a time.
using ImageCentroidProgress = std::function<void(double fraction)>;

// The centroids of folder/NNNNNN.png for frames 0 .. num_frames - 1. A missing or unreadable image
// is an InputError naming the file. `summary` (summed over frames) may be null.
CameraCentroids DetectCameraCentroids(const std::filesystem::path& folder, int num_frames,
                                      const BlobOptions& options, int num_threads = 0,
                                      BlobSummary* summary = nullptr,
                                      const ImageCentroidProgress& progress = {});

// For every camera of session_dir/session.toml that has a capture/<camera>/ folder and no
// capture/<camera>.csv (or always, with `overwrite`): detects the centroids of its session.frames
// images and writes capture/<camera>.csv (WriteCentroidCsv). Throws InputError for bad input.
ImageCentroidSummary DetectSessionCentroids(const std::filesystem::path& session_dir,
                                            const ImageCentroidOptions& options = {},
                                            const ImageCentroidProgress& progress = {});

}  // namespace hamilton
