#include "reconstruct/pixel_index.h"

#include <algorithm>

namespace hamilton {

namespace {

constexpr double kRowHeightPx = 8.0;
constexpr int kMaxRows = 4096;

// The rows [*first, *last] of an index (rows of height 1 / inverse_row_height from y0) that hold
// every pixel within `radius` of `query`, by the monotone map of Build; false when there are none.
bool RowsWithin(const Eigen::Vector2d& query, double radius, double y0, double inverse_row_height,
                int rows, int* first, int* last) {
  const double top = (query.y() - radius - y0) * inverse_row_height;
  const double bottom = (query.y() + radius - y0) * inverse_row_height;
  if (!(bottom >= 0.0) || !(top < rows)) return false;
  // Truncations, not std::floor (a quarter of a query's time without SSE4.1): they are the floor
  // here, as a top below 0 is row 0 either way and bottom is at least 0 (clamped before the cast).
  *first = top > 0.0 ? static_cast<int>(top) : 0;
  *last = static_cast<int>(std::min(bottom, rows - 1.0));
  return true;
}

}  // namespace

void PixelIndex::Build(const std::vector<Eigen::Vector2d>& pixels) {
  pixels_ = &pixels;
  double y_min = 0.0, y_max = 0.0;
  bool any = false;
  for (const Eigen::Vector2d& p : pixels) {
    if (!p.allFinite()) continue;
    y_min = any ? std::min(y_min, p.y()) : p.y();
    y_max = any ? std::max(y_max, p.y()) : p.y();
    any = true;
  }
  rows_ = 0;
  order_.clear();
  if (!any) return;
  y0_ = y_min;
  row_height_ = std::max(kRowHeightPx, (y_max - y_min) / (kMaxRows - 1));
  inverse_row_height_ = 1.0 / row_height_;
  rows_ = static_cast<int>((y_max - y_min) * inverse_row_height_) + 1;
  starts_.assign(rows_ + 1, 0);
  const auto row = [&](const Eigen::Vector2d& p) {
    return std::min(rows_ - 1, static_cast<int>((p.y() - y0_) * inverse_row_height_));
  };
  for (const Eigen::Vector2d& p : pixels)
    if (p.allFinite()) ++starts_[row(p) + 1];
  for (int r = 0; r < rows_; ++r) starts_[r + 1] += starts_[r];
  order_.resize(starts_[rows_]);
  // Counting sort: each row filled from its start, in index order.
  std::vector<int>& next = cursor_;
  next.assign(starts_.begin(), starts_.end() - 1);
  for (size_t k = 0; k < pixels.size(); ++k)
    if (pixels[k].allFinite()) order_[next[row(pixels[k])]++] = static_cast<int>(k);
}

int PixelIndex::Nearest(const Eigen::Vector2d& query, double radius, int* count) const {
  if (count) *count = 0;
  if (rows_ == 0 || !query.allFinite() || !(radius >= 0.0)) return -1;
  int first = 0, last = 0;
  if (!RowsWithin(query, radius, y0_, inverse_row_height_, rows_, &first, &last)) return -1;
  const double radius2 = radius * radius;
  double best = radius2;
  int best_index = -1, within = 0;
  for (int i = starts_[first]; i < starts_[last + 1]; ++i) {
    const int k = order_[i];
    const double d2 = ((*pixels_)[k] - query).squaredNorm();
    if (!(d2 <= radius2)) continue;
    ++within;
    if (d2 < best || (d2 == best && k > best_index)) {
      best = d2;
      best_index = k;
    }
  }
  if (count) *count = within;
  return best_index;
}

PixelIndex::Neighbourhood PixelIndex::Around(const Eigen::Vector2d& query, double radius,
                                             double search_radius) const {
  Neighbourhood out;
  if (!query.allFinite() || !(radius >= 0.0) || !(search_radius >= radius)) return out;
  out.clearance2 = out.clearance_other2 = search_radius * search_radius;
  if (rows_ == 0) return out;
  // The rows search_radius reaches hold those radius reaches: the nearest and the count are
  // Nearest's.
  int first = 0, last = 0;
  if (!RowsWithin(query, search_radius, y0_, inverse_row_height_, rows_, &first, &last)) return out;
  const double radius2 = radius * radius;
  double best = radius2;
  // The two smallest squared distances of the rows' pixels (equal when two pixels tie).
  double first2 = search_radius * search_radius, second2 = first2;
  int best_index = -1, within = 0;
  for (int i = starts_[first]; i < starts_[last + 1]; ++i) {
    const int k = order_[i];
    const double d2 = ((*pixels_)[k] - query).squaredNorm();
    if (d2 < second2) {
      second2 = d2 < first2 ? first2 : d2;
      first2 = std::min(first2, d2);
    }
    if (!(d2 <= radius2)) continue;
    ++within;
    if (d2 < best || (d2 == best && k > best_index)) {
      best = d2;
      best_index = k;
    }
  }
  out.nearest = best_index;
  out.count = within;
  out.clearance2 = first2;
  // The nearest within the radius is the nearest of all: the others lie at the second distance.
  out.clearance_other2 = best_index >= 0 ? second2 : first2;
  return out;
}

}  // namespace hamilton
