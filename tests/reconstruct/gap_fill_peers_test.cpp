// The peer regression of rigid and model fill (GapFillOptions::peer_*): skin that slides over a
// segment with the posture, the gapped marker's slide predicted from its peers' and only the rest
// interpolated across the gap. Against truth, noise-free and with noise.
#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "reconstruct/gap_fill.h"
#include "tests/reconstruct/gap_fill_testing.h"

namespace hamilton {
namespace {

using testing::CutGap;
using testing::MakeTrajectories;

constexpr int kFirst = 100, kLast = 149;  // a 0.5 s gap at 100 Hz: t = 1.00 .. 1.49

// The segment's motion: world from segment at time t (seconds), turning and travelling.
Eigen::Vector3d Carried(const Eigen::Vector3d& local, double t) {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(1.5 * t, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.7 * std::sin(2 * t), Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return r * local + Eigen::Vector3d(0.9 * t, 0.1 * std::sin(5 * t), 1.0);
}

// The posture: a swing of a whole cycle over the gap (as a hip's flexion over a stride), which no
// interpolation from the gap's ends can follow.
double Swing(double t) { return std::sin(2.0 * M_PI * 2.0 * t); }

// Where X (marker 0) and S1..S4 sit on the segment.
Eigen::Vector3d Base(int m) {
  const Eigen::Vector3d base[5] = {{0.05, 0.06, 0.02},
                                   {0.1, 0.0, 0.0},
                                   {0.0, 0.08, 0.0},
                                   {0.0, 0.0, 0.12},
                                   {-0.05, -0.04, 0.03}};
  return base[m];
}

// X and S1..S4 on skin over the segment: each at (I + 0.1 Swing(t) D) Base(m), D a shear and
// stretch of the skin, so that X slides by up to 10 mm against the segment and its peers by as
// much, all with the swing.
Eigen::Vector3d Skin(int m, double t) {
  Eigen::Matrix3d d;
  d << 0.3, 0.8, 0.0, -0.2, 0.1, 0.6, 0.5, 0.0, -0.4;
  return Carried((Eigen::Matrix3d::Identity() + 0.1 * Swing(t) * d) * Base(m), t);
}

MarkerTrajectories SkinTake(double sigma_m, unsigned seed) {
  MarkerTrajectories x = MakeTrajectories({"X", "S1", "S2", "S3", "S4"}, 300, 100.0, Skin);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_m);
  for (int f = 0; f < x.num_frames && sigma_m > 0.0; ++f)
    for (int m = 0; m < x.num_markers(); ++m)
      x.Set(f, m, x.At(f, m) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)), 0.0005f, 3);
  return x;
}

// RMS error (metres) over the gap of X filled by `method` with `options`, against `truth`.
double GapRms(const MarkerTrajectories& measured, const MarkerTrajectories& truth,
              GapFillOptions options, const MarkerTrajectories* model = nullptr) {
  MarkerTrajectories x = measured;
  CutGap(&x, 0, kFirst, kLast);
  EXPECT_EQ(FillGaps(&x, options, model).samples_filled, kLast - kFirst + 1);
  double sum = 0.0;
  for (int f = kFirst; f <= kLast; ++f) sum += (x.At(f, 0) - truth.At(f, 0)).squaredNorm();
  return std::sqrt(sum / (kLast - kFirst + 1));
}

GapFillOptions Rigid(double peer_window_s) {
  GapFillOptions options;
  options.steps = {{FillMethod::kRigid, 50}};
  options.segments = {{"X", "S1", "S2", "S3", "S4"}};
  options.peer_window_s = peer_window_s;
  return options;
}

// The body's own deformation tells where X went: with the peers of its segment, the fill keeps
// about the ridge's shrinkage of the interpolation's error (which misses the whole cycle of the
// slide): a deformation of rank one through 4 peers (12 coordinates) is shrunk by
// ridge / (p + ridge) = 1 / 13 of it with the default ridge of 1, plus the non-linearity of the
// body's fit to a deformed shape.
TEST(GapFillPeers, RigidFillFollowsTheSegmentsDeformation) {
  const MarkerTrajectories truth = SkinTake(0.0, 0);
  const double alone = GapRms(truth, truth, Rigid(0.0));
  const double peers = GapRms(truth, truth, Rigid(1.0));
  EXPECT_GT(alone, 0.001);  // the slide is there and the rates do not see it
  EXPECT_LT(peers, 0.15 * alone);
  GapFillOptions less_ridge = Rigid(1.0);
  less_ridge.peer_ridge = 0.01;  // shrinks by 1 / 1201: the non-linearity alone
  EXPECT_LT(GapRms(truth, truth, less_ridge), 0.05 * alone);
  RecordProperty("alone_mm", std::to_string(1000 * alone));
  RecordProperty("peers_mm", std::to_string(1000 * peers));
}

// With 0.5 mm of noise per axis (sigma sqrt(3) per 3-D sample): the prediction meets the noisy
// samples at both ends, whose noise the blend carries into the gap, and carries the peers' own
// noise into every gap frame, so the error stays within twice the noise of one 3-D sample, while
// the fill without peers keeps the slide's error.
TEST(GapFillPeers, RigidFillWithNoiseStaysWithinTheNoise) {
  const double sigma = 0.0005;
  const MarkerTrajectories truth = SkinTake(0.0, 0);
  for (unsigned seed : {1u, 2u, 3u}) {
    const MarkerTrajectories measured = SkinTake(sigma, seed);
    const double peers = GapRms(measured, truth, Rigid(1.0));
    EXPECT_LT(peers, 2.0 * std::sqrt(3.0) * sigma) << seed;
    EXPECT_LT(peers, 0.7 * GapRms(measured, truth, Rigid(0.0))) << seed;
  }
}

// A peer off the segment: X slides with a limb marker Y (skin pulled by the joint), the segment
// S1..S3 rigid. Only peer_all_markers sees Y.
Eigen::Vector3d Pulled(int m, double t) {
  const Eigen::Vector3d base[4] = {
      {0.05, 0.06, 0.02}, {0.1, 0.0, 0.0}, {0.0, 0.08, 0.0}, {0.0, 0.0, 0.12}};
  if (m < 4)
    return Carried(base[m] + (m == 0 ? 0.01 * Swing(t) : 0.0) * Eigen::Vector3d(1, 1, 0), t);
  const double angle = 0.5 * Swing(t);  // Y on a limb swinging about a joint of the segment
  return Carried(Eigen::Vector3d(0.0, 0.0, -0.1) +
                     0.4 * Eigen::Vector3d(std::sin(angle), 0.0, -std::cos(angle)),
                 t);
}

TEST(GapFillPeers, EveryMarkerAsAPeerFollowsASlideDrivenByAnotherSegment) {
  const MarkerTrajectories truth =
      MakeTrajectories({"X", "S1", "S2", "S3", "Y"}, 300, 100.0, Pulled);
  GapFillOptions options = Rigid(1.0);
  options.segments = {{"X", "S1", "S2", "S3"}};
  options.peer_all_markers = false;
  const double segment = GapRms(truth, truth, options);  // a rigid segment: no information
  options.peer_all_markers = true;
  const double all = GapRms(truth, truth, options);
  EXPECT_GT(segment, 0.002);
  // Y's position is not linear in the swing (a sine and a cosine of it): the regression's line
  // through its path leaves a few per cent.
  EXPECT_LT(all, 0.1 * segment);
}

// Model fill: the model is the bone; every marker is the bone plus a slide with the posture
// (each along its own direction), so the gapped marker's offset to the model is predicted from
// its peers' offsets.
TEST(GapFillPeers, ModelFillFollowsThePeersOffsets) {
  const MarkerTrajectories truth = SkinTake(0.0, 0);
  MarkerTrajectories model = truth;
  for (int f = 0; f < truth.num_frames; ++f)
    for (int m = 0; m < truth.num_markers(); ++m)
      model.Set(f, m, Carried(Base(m), f / 100.0), 0.0f);
  GapFillOptions options;
  options.steps = {{FillMethod::kModel, 50}};
  options.segments = {{"X", "S1", "S2", "S3", "S4"}};
  options.peer_window_s = 0.0;
  const double alone = GapRms(truth, truth, options, &model);
  options.peer_window_s = 1.0;
  const double peers = GapRms(truth, truth, options, &model);
  EXPECT_GT(alone, 0.001);
  // The offsets are world vectors that turn with the segment, so their variation spreads over
  // three directions of the 12 coordinates and the ridge shrinks each by about
  // ridge / (12 / 3 + ridge) = 1 / 5 (1 / 13 above, where the body's frame removes the turn).
  EXPECT_LT(peers, 0.3 * alone);
  options.peer_ridge = 0.01;
  EXPECT_LT(GapRms(truth, truth, options, &model), 0.02 * alone);
}

TEST(GapFillPeers, OptionsAreChecked) {
  GapFillOptions options;
  options.peer_window_s = -1.0;
  EXPECT_NE(options.Check(), "");
  options.peer_window_s = 1.0;
  options.peer_ridge = 0.0;
  EXPECT_NE(options.Check(), "");
  options.peer_ridge = 0.1;
  EXPECT_EQ(options.Check(), "");
}

}  // namespace
}  // namespace hamilton
