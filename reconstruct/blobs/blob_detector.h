#pragma once
// Marker blob detection in 8-bit grayscale images: threshold, connected components (8-connected)
// by single-pass run-length labelling, then per component a sub-pixel centroid: the intensity-
// weighted mean over the component's bounding box grown by window_grow_px, with the background
// (the mean of the window's outer ring below the threshold) subtracted and the pixels of other
// components left out. Size, border and circularity filters; two touching markers merged into one
// component are split in two along their waist (or rejected when they do not form one).
// See docs/images.md for the measured accuracy and speed.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/centroids.h"

namespace hamilton {

struct BlobOptions {
  int threshold = 40;   // grey level; pixels >= threshold form blobs (1..255)
  int min_area_px = 3;  // pixels >= threshold in a component
  int max_area_px = 5000;
  double min_radius_px = 0.7;  // blob radius (volume over peak, see Centroid::radius)
  double max_radius_px = 40.0;
  // Circularity: minor over major axis of the intensity-weighted second moments (1: a circle).
  // Markers far off axis are slightly elliptical through the lens; two touching discs give 0.45.
  double min_axis_ratio = 0.6;
  int window_grow_px = 3;    // centroid window beyond the thresholded bounding box, pixels
  bool split_merged = true;  // split two touching discs along their waist, else reject them
  // A blob whose window reaches past the image border is biased (its outer part is missing): it is
  // rejected unless keep_border_blobs, in which case its centroid is that of the visible part.
  bool keep_border_blobs = false;

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

struct BlobSummary {
  int components = 0;       // connected components above the threshold
  int accepted = 0;         // centroids returned (split halves count one each)
  int rejected_size = 0;    // too small or too large
  int rejected_border = 0;  // window past the image border
  int rejected_shape = 0;   // not circular and not splittable
  int split = 0;            // components split into two centroids
};

// Centroids (pixels, pixel-centre convention) and radii (pixels: sqrt(volume / (pi x peak)),
// the radius of a uniform disc of that volume and peak) of the blobs of `gray8` (CV_8UC1), in
// row-major order of their first pixel. Throws std::invalid_argument for another image type or
// invalid options. `summary` may be null. Thread-safe (the workspace is per thread).
std::vector<Centroid> DetectBlobs(const cv::Mat& gray8, const BlobOptions& options = {},
                                  BlobSummary* summary = nullptr);

// One horizontal run of pixels >= threshold: [x0, x1) on row y.
struct BlobRun {
  int y = 0, x0 = 0, x1 = 0;
};

// The runs of pixels >= threshold (1..255) of `gray8`, row by row, and for each run the label of
// its 8-connected component (0 .. number of components - 1, in order of first appearance).
// Returns the number of components. Exposed for tests and benchmarks.
int LabelRuns(const cv::Mat& gray8, int threshold, std::vector<BlobRun>* runs,
              std::vector<int>* labels);

}  // namespace hamilton
