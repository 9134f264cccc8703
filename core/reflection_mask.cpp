#include "core/reflection_mask.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>

#include "core/error.h"

namespace hamilton {

namespace {

int64_t Key(int64_t x, int64_t y) { return (x << 32) ^ (y & 0xffffffff); }

// static_cast<int64_t>(std::floor(v)) for |v| < 2^53, without the call to libm's floor that the
// compiler emits for it here (it runs for every centroid of a take).
int64_t FloorToInt(double v) {
  const int64_t truncated = static_cast<int64_t>(v);  // toward zero
  return static_cast<double>(truncated) > v ? truncated - 1 : truncated;
}

}  // namespace

std::string ReflectionMaskOptions::Check() const {
  if (!(cell_px > 0.0)) return "ReflectionMaskOptions: cell_px must be positive";
  if (!(min_share > 0.0 && min_share <= 1.0))
    return "ReflectionMaskOptions: min_share must be in (0, 1]";
  if (!(mask_radius_px >= 0.0)) return "ReflectionMaskOptions: mask_radius_px must not be negative";
  return "";
}

bool ReflectionMask::Masks(const Eigen::Vector2d& pixel) const {
  for (const Eigen::Vector2d& c : centers)
    if ((c - pixel).squaredNorm() < radius_px * radius_px) return true;
  return false;
}

std::vector<Centroid> ReflectionMask::Apply(const std::vector<Centroid>& frame) const {
  std::vector<Centroid> kept;
  kept.reserve(frame.size());
  for (const Centroid& c : frame)
    if (!Masks(c.pixel)) kept.push_back(c);
  return kept;
}

ReflectionMask FindStaticReflections(const CameraCentroids& take,
                                     const ReflectionMaskOptions& options) {
  StaticSpotGrid grid(options);
  grid.Add(0, take);
  return grid.Mask(static_cast<int>(take.frames.size()));
}

StaticSpotGrid::StaticSpotGrid(const ReflectionMaskOptions& options) : options_(options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
}

int StaticSpotGrid::Find(int64_t x, int64_t y) const {
  const int64_t col = x - x0_, row = y - y0_;
  if (col >= 0 && row >= 0 && col < cols_ && row < rows_) return index_[row * cols_ + col];
  const auto it = overflow_.find(Key(x, y));
  return it == overflow_.end() ? -1 : it->second;
}

StaticSpotGrid::Cell& StaticSpotGrid::At(int64_t x, int64_t y) {
  const int64_t col = x - x0_, row = y - y0_;
  int32_t* slot = nullptr;
  if (col >= 0 && row >= 0 && col < cols_ && row < rows_) {
    slot = &index_[row * cols_ + col];
  } else {
    slot = &overflow_.try_emplace(Key(x, y), -1).first->second;
  }
  if (*slot < 0) {
    *slot = static_cast<int32_t>(cells_.size());
    Cell cell;
    cell.x = x;
    cell.y = y;
    cells_.push_back(cell);
  }
  return cells_[*slot];
}

void StaticSpotGrid::Cover(int64_t x_min, int64_t x_max, int64_t y_min, int64_t y_max) {
  // An index of a few million cells at most (4 bytes each): an image of 8,000 x 8,000 pixels at
  // the default 4 px cells. Wider extents come from stray pixels; the box then stays as it was.
  constexpr int64_t kMaxDenseCells = int64_t{1} << 22;
  if (cols_ > 0) {
    x_min = std::min(x_min, x0_);
    y_min = std::min(y_min, y0_);
    x_max = std::max(x_max, x0_ + cols_ - 1);
    y_max = std::max(y_max, y0_ + rows_ - 1);
  }
  const int64_t cols = x_max - x_min + 1, rows = y_max - y_min + 1;
  if (cols == cols_ && rows == rows_) return;  // covered already
  if (!(cols > 0 && rows > 0 && cols <= kMaxDenseCells / rows)) return;
  x0_ = x_min;
  y0_ = y_min;
  cols_ = cols;
  rows_ = rows;
  index_.assign(static_cast<size_t>(cols * rows), -1);
  overflow_.clear();
  for (size_t i = 0; i < cells_.size(); ++i) {
    const int64_t col = cells_[i].x - x0_, row = cells_[i].y - y0_;
    if (col >= 0 && row >= 0 && col < cols_ && row < rows_) {
      index_[row * cols_ + col] = static_cast<int32_t>(i);
    } else {
      overflow_[Key(cells_[i].x, cells_[i].y)] = static_cast<int32_t>(i);
    }
  }
}

void StaticSpotGrid::Add(int first_frame, const CameraCentroids& frames) {
  // The dense index covers the blobs of these frames first (pixels within +-2^20 of the image:
  // beyond, stray values that the overflow map takes). Their cells' extent is that of their
  // pixels' extent (the cell of a pixel is monotonic in it).
  constexpr double kFar = 1048576.0;
  double x_min = kFar, x_max = -kFar, y_min = kFar, y_max = -kFar;
  for (const std::vector<Centroid>& frame : frames.frames)
    for (const Centroid& c : frame) {
      if (!(std::abs(c.pixel.x()) < kFar && std::abs(c.pixel.y()) < kFar)) continue;
      x_min = std::min(x_min, c.pixel.x());
      x_max = std::max(x_max, c.pixel.x());
      y_min = std::min(y_min, c.pixel.y());
      y_max = std::max(y_max, c.pixel.y());
    }
  if (x_min <= x_max)
    Cover(FloorToInt(x_min / options_.cell_px), FloorToInt(x_max / options_.cell_px),
          FloorToInt(y_min / options_.cell_px), FloorToInt(y_max / options_.cell_px));
  for (size_t i = 0; i < frames.frames.size(); ++i) {
    const int f = first_frame + static_cast<int>(i);
    for (const Centroid& c : frames.frames[i]) {
      Cell& cell = At(FloorToInt(c.pixel.x() / options_.cell_px),
                      FloorToInt(c.pixel.y() / options_.cell_px));
      if (cell.last_frame != f) ++cell.frames;
      cell.last_frame = f;
      cell.sum += c.pixel;
      ++cell.blobs;
    }
  }
}

ReflectionMask StaticSpotGrid::Mask(int num_frames) const {
  ReflectionMask mask;
  mask.radius_px = options_.mask_radius_px;
  const double min_frames = options_.min_share * static_cast<double>(num_frames);
  // A 3 x 3 block holds min_frames only if one of its cells holds a ninth of them ("heavy"): the
  // blocks that hold no heavy cell are not summed, they could not pass.
  std::vector<std::pair<int64_t, int64_t>> heavy;  // their cell coordinates
  for (const Cell& cell : cells_)
    if (9.0 * cell.frames >= min_frames) heavy.emplace_back(cell.x, cell.y);
  if (heavy.empty()) return mask;  // no block can pass
  const auto block_cell = [&](const Cell& cell) {
    const Eigen::Vector2d center = cell.sum / cell.blobs;
    return std::pair(FloorToInt(center.x() / options_.cell_px),
                     FloorToInt(center.y() / options_.cell_px));
  };
  // Whether the block around cell (x, y) holds a heavy cell: a scan of the few heavy cells, or of
  // the block's nine when there are many (a static trial's markers).
  constexpr size_t kFewHeavy = 32;
  const auto near_heavy = [&](int64_t x, int64_t y) {
    if (heavy.size() > kFewHeavy) {
      for (int64_t dx = -1; dx <= 1; ++dx)
        for (int64_t dy = -1; dy <= 1; ++dy) {
          const int i = Find(x + dx, y + dy);
          if (i >= 0 && 9.0 * cells_[i].frames >= min_frames) return true;
        }
      return false;
    }
    for (const auto& [hx, hy] : heavy)
      if (hx - x <= 1 && x - hx <= 1 && hy - y <= 1 && y - hy <= 1) return true;
    return false;
  };
  // The cells whose block may pass, in key order, so that the mask does not depend on the order
  // the cells came in (the others change nothing below).
  std::vector<std::pair<int64_t, int>> keys;  // (Key, index into cells_)
  for (size_t i = 0; i < cells_.size(); ++i) {
    const auto [x, y] = block_cell(cells_[i]);
    if (near_heavy(x, y)) keys.emplace_back(Key(cells_[i].x, cells_[i].y), static_cast<int>(i));
  }
  std::sort(keys.begin(), keys.end());
  for (const auto& [key, i] : keys) {
    const auto [x, y] = block_cell(cells_[i]);
    // The 3 x 3 block around the cell: a reflection's noise may spread it over a cell border.
    int frames = 0;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int blobs = 0;
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy) {
        const int j = Find(x + dx, y + dy);
        if (j < 0) continue;
        frames += cells_[j].frames;
        sum += cells_[j].sum;
        blobs += cells_[j].blobs;
      }
    if (frames < min_frames) continue;
    const Eigen::Vector2d mean = sum / blobs;
    bool known = false;
    for (const Eigen::Vector2d& c : mask.centers)
      known = known || (c - mean).norm() < options_.cell_px;
    if (!known) mask.centers.push_back(mean);
  }
  return mask;
}

}  // namespace hamilton
