#pragma once
// Finding a straight wand's markers among the blobs of one camera's frame. Collinearity and the
// known spacing decide: for an ordered pair of blobs taken as the first and last marker, every
// inner marker must have exactly one blob near the line between them at its fraction of the
// wand's length. Three markers have no projective invariant (the cross-ratio needs four points), so
// the fractions are the wand's own (an affine ratio) with a tolerance that covers the perspective
// of a wand in the volume; the spacing is not symmetric for a usable wand, so the order follows.
// A frame with no such set, or with more than one, gives nothing (ambiguous frames are dropped).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/centroids.h"

namespace hamilton {

struct WandIdentificationOptions {
  // A blob is on the line when it lies within this many pixels of it, plus line_ratio times the
  // wand's image length.
  double line_px = 1.5;
  double line_ratio = 0.02;
  // ...and within this of its expected fraction of the wand's image length.
  double fraction_tolerance = 0.07;
  double min_length_px = 12.0;  // shorter wands (seen end-on) are skipped
  int max_blobs = 16;           // frames with more blobs are skipped (quadratic search)
  std::string Check() const;    // empty when valid
};

// The fractions of the wand's length at which its markers sit (0 for the first, 1 for the last).
// Throws std::invalid_argument unless markers_m has at least three strictly increasing entries.
std::vector<double> WandFractions(const std::vector<double>& markers_m);

// The markers' pixels in the order of markers_m, or nullopt when the wand is not found or is
// ambiguous in `blobs`.
std::optional<std::vector<Eigen::Vector2d>> IdentifyWand(const std::vector<Centroid>& blobs,
                                                         const std::vector<double>& fractions,
                                                         const WandIdentificationOptions& options);

}  // namespace hamilton
