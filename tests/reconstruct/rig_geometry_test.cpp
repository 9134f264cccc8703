#include "reconstruct/rig_geometry.h"

#include <random>

#include <gtest/gtest.h>

#include "tests/reconstruct/reconstruct_testing.h"

namespace hamilton {
namespace {

// Every pair's essential matrix holds for the normalised images of random points (x_b^T E x_a = 0
// to rounding), and the centres and poses are the rig's.
TEST(RigGeometry, EssentialMatricesHoldForProjectedPoints) {
  const Rig rig = testing::RingRig(6);
  const RigGeometry geometry = ComputeRigGeometry(rig);
  ASSERT_EQ(geometry.num_cameras(), 6);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d point(u(rng), u(rng), 1.0 + u(rng));
    for (int a = 0; a < 6; ++a) {
      const Eigen::Vector3d pa = geometry.rotations[a] * point + geometry.translations[a];
      EXPECT_LT((pa - rig.cameras[a].cam_from_world * point).norm(), 1e-12);
      for (int b = a + 1; b < 6; ++b) {
        const Eigen::Vector3d pb = rig.cameras[b].cam_from_world * point;
        const double e = (pb / pb.z()).dot(geometry.Essential(a, b) * (pa / pa.z()));
        worst = std::max(worst, std::abs(e));
      }
    }
  }
  EXPECT_LT(worst, 1e-12);
  for (int c = 0; c < 6; ++c)
    EXPECT_LT((geometry.centers_in_world[c] - rig.cameras[c].CenterInWorld()).norm(), 1e-12);
}

}  // namespace
}  // namespace hamilton
