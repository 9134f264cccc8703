// IdentifyWand: the wand's markers and their order among other blobs, and nothing when ambiguous.
#include <gtest/gtest.h>

#include "calib/wand/wand_identification.h"
#include "core/error.h"

namespace hamilton {
namespace {

const std::vector<double> kMarkers = {0.0, 0.12, 0.50};

std::vector<Centroid> Blobs(const std::vector<Eigen::Vector2d>& pixels) {
  std::vector<Centroid> blobs;
  for (const Eigen::Vector2d& p : pixels) blobs.push_back({p, 2.0});
  return blobs;
}

TEST(WandIdentification, FindsTheMarkersInOrderAmongOtherBlobs) {
  const std::vector<double> fractions = WandFractions(kMarkers);
  ASSERT_EQ(fractions.size(), 3u);
  EXPECT_DOUBLE_EQ(fractions[1], 0.24);
  // The wand from (100, 200) to (300, 300), its middle marker at 24 % (slightly off: noise and
  // perspective), listed backwards among a reflection and a spurious blob.
  const Eigen::Vector2d first(100, 200), last(300, 300);
  const Eigen::Vector2d middle = first + 0.26 * (last - first) + Eigen::Vector2d(0.3, -0.4);
  const std::vector<Centroid> blobs =
      Blobs({Eigen::Vector2d(700, 50), last, middle, Eigen::Vector2d(20, 900), first});
  const auto wand = IdentifyWand(blobs, fractions, {});
  ASSERT_TRUE(wand.has_value());
  ASSERT_EQ(wand->size(), 3u);
  EXPECT_EQ((*wand)[0], first);
  EXPECT_EQ((*wand)[1], middle);
  EXPECT_EQ((*wand)[2], last);
}

TEST(WandIdentification, LostOrMergedMarkersGiveNothing) {
  const std::vector<double> fractions = WandFractions(kMarkers);
  const Eigen::Vector2d first(100, 200), last(300, 300);
  EXPECT_FALSE(IdentifyWand(Blobs({first, last}), fractions, {}).has_value());
  // A blob off the line is not the middle marker.
  EXPECT_FALSE(
      IdentifyWand(Blobs({first, first + 0.24 * (last - first) + Eigen::Vector2d(0, 12), last}),
                   fractions, {})
          .has_value());
  // Nor is one at the wrong fraction (the middle of the wand).
  EXPECT_FALSE(IdentifyWand(Blobs({first, 0.5 * (first + last), last}), fractions, {}).has_value());
}

TEST(WandIdentification, TwoCandidatesAreAmbiguous) {
  const std::vector<double> fractions = WandFractions(kMarkers);
  const Eigen::Vector2d first(100, 200), last(300, 300);
  const Eigen::Vector2d middle = first + 0.24 * (last - first);
  // A stray blob next to the middle marker: two blobs fit it.
  EXPECT_FALSE(
      IdentifyWand(Blobs({first, middle, middle + Eigen::Vector2d(1.0, -2.0), last}), fractions, {})
          .has_value());
  // Two whole wands in view.
  const Eigen::Vector2d shift(500, 0);
  EXPECT_FALSE(
      IdentifyWand(Blobs({first, middle, last, first + shift, middle + shift, last + shift}),
                   fractions, {})
          .has_value());
}

TEST(WandIdentification, BadInputIsRefused) {
  EXPECT_THROW(WandFractions({0.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(WandFractions({0.0, 0.5, 0.4}), std::invalid_argument);
  WandIdentificationOptions options;
  options.fraction_tolerance = 0.6;
  EXPECT_FALSE(options.Check().empty());
}

}  // namespace
}  // namespace hamilton
