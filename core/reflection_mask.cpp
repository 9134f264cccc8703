#include "core/reflection_mask.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>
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

void StaticSpotGrid::Add(int first_frame, const CameraCentroids& frames) {
  for (size_t i = 0; i < frames.frames.size(); ++i) {
    const int f = first_frame + static_cast<int>(i);
    for (const Centroid& c : frames.frames[i]) {
      const int64_t x = FloorToInt(c.pixel.x() / options_.cell_px);
      const int64_t y = FloorToInt(c.pixel.y() / options_.cell_px);
      Cell& cell = cells_[Key(x, y)];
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
  std::unordered_set<int64_t> near_heavy;  // the cells within one of a heavy cell
  for (const auto& [key, cell] : cells_) {
    if (!(9.0 * cell.frames >= min_frames)) continue;
    const int64_t x = key >> 32, y = static_cast<int32_t>(key & 0xffffffff);  // Key's inverse
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy) near_heavy.insert(Key(x + dx, y + dy));
  }
  const auto block_cell = [&](const Cell& cell) {
    const Eigen::Vector2d center = cell.sum / cell.blobs;
    return std::pair(FloorToInt(center.x() / options_.cell_px),
                     FloorToInt(center.y() / options_.cell_px));
  };
  // The cells whose block may pass, in key order, so that the mask does not depend on the hash
  // map's order (the others change nothing below).
  std::vector<int64_t> keys;
  for (const auto& [key, cell] : cells_) {
    if (cell.blobs == 0) continue;
    const auto [x, y] = block_cell(cell);
    if (near_heavy.count(Key(x, y))) keys.push_back(key);
  }
  std::sort(keys.begin(), keys.end());
  for (const int64_t key : keys) {
    const auto [x, y] = block_cell(cells_.at(key));
    // The 3 x 3 block around the cell: a reflection's noise may spread it over a cell border.
    int frames = 0;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int blobs = 0;
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(Key(x + dx, y + dy));
        if (it == cells_.end()) continue;
        frames += it->second.frames;
        sum += it->second.sum;
        blobs += it->second.blobs;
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
