#include "calib/wand/wand_identification.h"

#include <cmath>

#include "core/error.h"

namespace hamilton {

namespace {

// The one blob at `fraction` of the segment first -> last (within the tolerances), its index or
// -1 (none) or -2 (more than one).
int BlobAtFraction(const std::vector<Centroid>& blobs, size_t first, size_t last, double fraction,
                   const WandIdentificationOptions& options) {
  const Eigen::Vector2d a = blobs[first].pixel;
  const Eigen::Vector2d axis = blobs[last].pixel - a;
  const double length = axis.norm();
  const Eigen::Vector2d unit = axis / length;
  const double max_off_line = options.line_px + options.line_ratio * length;
  int found = -1;
  for (size_t i = 0; i < blobs.size(); ++i) {
    if (i == first || i == last) continue;
    const Eigen::Vector2d d = blobs[i].pixel - a;
    const double along = d.dot(unit) / length;
    const double off = std::abs(d.x() * unit.y() - d.y() * unit.x());
    if (off > max_off_line || std::abs(along - fraction) > options.fraction_tolerance) continue;
    if (found >= 0) return -2;
    found = static_cast<int>(i);
  }
  return found;
}

}  // namespace

std::string WandIdentificationOptions::Check() const {
  if (!(line_px > 0.0 && line_ratio >= 0.0))
    return "WandIdentificationOptions: line_px must be positive, line_ratio not negative";
  if (!(fraction_tolerance > 0.0 && fraction_tolerance < 0.5))
    return "WandIdentificationOptions: fraction_tolerance must be in (0, 0.5)";
  if (!(min_length_px > 0.0)) return "WandIdentificationOptions: min_length_px must be positive";
  if (max_blobs < 3) return "WandIdentificationOptions: max_blobs must be at least 3";
  return "";
}

std::vector<double> WandFractions(const std::vector<double>& markers_m) {
  CheckArgument(markers_m.size() >= 3, "WandFractions: the wand needs at least three markers");
  for (size_t i = 1; i < markers_m.size(); ++i)
    CheckArgument(markers_m[i] > markers_m[i - 1], "WandFractions: markers_m must increase");
  std::vector<double> fractions;
  const double length = markers_m.back() - markers_m.front();
  for (double m : markers_m) fractions.push_back((m - markers_m.front()) / length);
  return fractions;
}

std::optional<std::vector<Eigen::Vector2d>> IdentifyWand(const std::vector<Centroid>& blobs,
                                                         const std::vector<double>& fractions,
                                                         const WandIdentificationOptions& options) {
  const size_t num_markers = fractions.size();
  if (blobs.size() < num_markers || static_cast<int>(blobs.size()) > options.max_blobs)
    return std::nullopt;
  std::optional<std::vector<Eigen::Vector2d>> found;
  for (size_t first = 0; first < blobs.size(); ++first)
    for (size_t last = 0; last < blobs.size(); ++last) {
      if (first == last) continue;
      if ((blobs[last].pixel - blobs[first].pixel).norm() < options.min_length_px) continue;
      std::vector<Eigen::Vector2d> markers{blobs[first].pixel};
      for (size_t m = 1; m + 1 < num_markers; ++m) {
        const int i = BlobAtFraction(blobs, first, last, fractions[m], options);
        if (i == -2) return std::nullopt;  // two blobs fit one marker: ambiguous
        if (i < 0) break;
        markers.push_back(blobs[i].pixel);
      }
      if (markers.size() + 1 != num_markers) continue;
      markers.push_back(blobs[last].pixel);
      if (found) return std::nullopt;  // a second wand fits: ambiguous
      found = std::move(markers);
    }
  return found;
}

}  // namespace hamilton
