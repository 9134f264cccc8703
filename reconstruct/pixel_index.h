#pragma once
// One camera's centroids in one frame bucketed by rows of pixels (y): the nearest centroid within
// a radius of a query pixel, and how many lie within it, from the one or two rows the radius
// reaches instead of a scan of them all. Rebuilt every frame into the same buffers (no allocation
// once they are large enough).

#include <vector>

#include <Eigen/Core>

namespace hamilton {

class PixelIndex {
 public:
  // Indexes `pixels` (kept by reference until the next Build); non-finite pixels match nothing,
  // as in a scan.
  void Build(const std::vector<Eigen::Vector2d>& pixels);
  // The index of the nearest pixel within `radius` of `query` (ties: the highest index, as a scan
  // in index order keeping the last best would choose), or -1. *count (when given): how many
  // pixels lie within `radius`.
  int Nearest(const Eigen::Vector2d& query, double radius, int* count = nullptr) const;

  // What lies around a query: Nearest's answer within `radius`, and how far from the query every
  // pixel lies (clearance2: the squared distance) and every pixel but that nearest one
  // (clearance_other2), found within `search_radius` (>= radius): no pixel is closer than these
  // (to rounding), which are at most search_radius^2. Zero (nothing known) for a non-finite query
  // or bad radii. Squared: the callers compare them with squares, no root is taken per query.
  struct Neighbourhood {
    int nearest = -1;               // as Nearest(query, radius)
    int count = 0;                  // pixels within radius
    double clearance2 = 0.0;        // pixels^2
    double clearance_other2 = 0.0;  // pixels^2
  };
  Neighbourhood Around(const Eigen::Vector2d& query, double radius, double search_radius) const;

 private:
  const std::vector<Eigen::Vector2d>* pixels_ = nullptr;
  double y0_ = 0.0;          // y of the first row's top
  double row_height_ = 8.0;  // pixels (more when the pixels spread over more than 4096 rows)
  double inverse_row_height_ = 1.0 / 8.0;  // rows a pixel: a product, not a division, per query
  int rows_ = 0;
  std::vector<int> starts_;  // row r holds order_[starts_[r], starts_[r + 1])
  std::vector<int> order_;   // centroid indices by row
  std::vector<int> cursor_;  // Build's scratch
};

}  // namespace hamilton
