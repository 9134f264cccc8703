// Rigid-body gap filling: exact on a rigid body, and the bar of issue 10 on real walking.
#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "core/io/c3d.h"
#include "core/io/trc.h"
#include "reconstruct/gap_fill.h"
#include "tests/reconstruct/gap_fill_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

using testing::CutGap;
using testing::MakeTrajectories;

// The body's motion: world from body at time t (seconds), turning and travelling.
Eigen::Vector3d Carried(const Eigen::Vector3d& local, double t) {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(1.5 * t, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.7 * std::sin(2 * t), Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return r * local + Eigen::Vector3d(0.9 * t, 0.1 * std::sin(5 * t), 1.0);
}

// S1..S4 on a body that turns and travels; X moves on its own.
Eigen::Vector3d Path(int m, double t) {
  const Eigen::Vector3d local[4] = {
      {0.1, 0.0, 0.0}, {0.0, 0.08, 0.0}, {0.0, 0.0, 0.12}, {-0.05, -0.04, 0.03}};
  if (m == 4) return Eigen::Vector3d(std::sin(3 * t), std::cos(2 * t), 0.5 * t);
  return Carried(local[m], t);
}

MarkerTrajectories Body() {
  return MakeTrajectories({"S1", "S2", "S3", "S4", "X"}, 300, 100.0, Path);
}

TEST(GapFillRigid, ExactOnARigidBodyWithGivenOrFoundGroups) {
  const MarkerTrajectories truth = Body();
  for (bool given : {true, false}) {
    MarkerTrajectories x = truth;
    CutGap(&x, 0, 100, 199);
    GapFillOptions options;
    options.steps = {{FillMethod::kRigid, 100}};
    if (given) options.segments = {{"S1", "S2", "S3", "S4"}};
    ASSERT_EQ(FillGaps(&x, options).samples_filled, 100) << given;
    for (int f = 100; f <= 199; ++f)
      EXPECT_LT((x.At(f, 0) - truth.At(f, 0)).norm(), 1e-9) << f << " given " << given;
  }
}

TEST(GapFillRigid, NeedsThreeVisibleMarkersOfTheSegment) {
  MarkerTrajectories x = Body();
  CutGap(&x, 0, 100, 149);
  CutGap(&x, 1, 120, 125);  // S2 gone for part of S1's gap: two left
  GapFillOptions options;
  options.steps = {{FillMethod::kRigid, 100}};
  options.segments = {{"S1", "S2", "S3", "S4"}};
  FillGaps(&x, options);
  EXPECT_FALSE(x.Valid(130, 0));
  EXPECT_FALSE(x.Valid(122, 1));  // S2's own gap: S1 is missing then, S3 and S4 are two
}

// The body of Path (S2, S3, S4 on it), turning and travelling, and X whose position in the
// body's frame is `local(t)`: skin sliding over the segment.
MarkerTrajectories SlidingMarker(const std::function<Eigen::Vector3d(double)>& local) {
  return MakeTrajectories({"X", "S2", "S3", "S4"}, 300, 100.0, [&](int m, double t) {
    return m > 0 ? Path(m, t) : Carried(local(t), t);
  });
}

// RMS error (metres) of X's rigid fill over frames 100 .. 149 (0.5 s) with the given rate window.
double SlidingGapRms(const MarkerTrajectories& truth, double rate_window_s) {
  MarkerTrajectories x = truth;
  CutGap(&x, 0, 100, 149);
  GapFillOptions options;
  options.steps = {{FillMethod::kRigid, 50}};
  options.segments = {{"X", "S2", "S3", "S4"}};
  options.rigid_rate_window_s = rate_window_s;
  EXPECT_EQ(FillGaps(&x, options).samples_filled, 50);
  double sum = 0.0;
  for (int f = 100; f <= 149; ++f) sum += (x.At(f, 0) - truth.At(f, 0)).squaredNorm();
  return std::sqrt(sum / 50);
}

// Nexus' rigid fill: the gapped marker's position in the body's frame goes from its value before
// the gap to its value after it. A marker sliding over its segment at a steady rate (20 mm/s) is
// therefore filled exactly, whether the local position is interpolated linearly or along its
// rates (a line's rates are the line's).
TEST(GapFillRigid, AMarkerSlidingAtASteadyRateIsFilledExactly) {
  const MarkerTrajectories truth =
      SlidingMarker([](double t) { return Eigen::Vector3d(0.1 + 0.02 * t, 0.01 * t, -0.015 * t); });
  for (double window : {0.0, 0.2}) EXPECT_LT(SlidingGapRms(truth, window), 1e-9) << window;
}

// A marker whose slide turns back during the gap (local position quadratic in time, 12 mm out and
// back over the 0.5 s): the linear interpolation misses the whole excursion, the cubic Hermite
// curve through the local rates follows most of it. Each end's rate is a least-squares line
// through 0.2 s of local samples, i.e. the rate at the middle of that window (0.095 s from the
// end); for a parabola that leaves about w / T = 0.19 / 0.51 of the linear interpolation's error
// (both errors have the shape s (1 - s)), a little less as the curvature's residuals shrink the
// rates toward the chord.
TEST(GapFillRigid, ASlideThatTurnsBackIsFollowedAlongItsRates) {
  const double mid = 1.245;  // frames 100 .. 149: t = 1.00 .. 1.49
  const MarkerTrajectories truth = SlidingMarker(
      [mid](double t) { return Eigen::Vector3d(0.1, 0.05 * (t - mid) * (t - mid), 0.0); });
  const double linear = SlidingGapRms(truth, 0.0), hermite = SlidingGapRms(truth, 0.2);
  EXPECT_GT(linear, 0.002);  // the excursion is there
  EXPECT_LT(hermite, 0.4 * linear);
  EXPECT_GT(hermite, 0.25 * linear);  // the rates of the window's middle, not of the end
}

// Issue 10's bar: 0.5 s gaps cut at random into the markers of the real walk's marker clusters
// (OpenSim's Rajagopal walk, 100 Hz; four markers on a shell over the right shank and the left
// thigh) and of its pelvis (five markers), the others staying visible. The pelvis markers are not
// a cluster: skin moves their ASIS-PSIS distances by up to 18 mm in this take, and the rigid fill
// of the body's frame alone is off by 5.6 mm RMS at 0.5 s; with the peer regression (the
// defaults) the slide is followed (bench/gap_fill_bench.cpp, docs/gap_filling.md).
bool Visible(const MarkerTrajectories& x, const std::vector<std::string>& segment, int first,
             int last) {
  for (const std::string& label : segment) {
    const int m =
        static_cast<int>(std::find(x.labels.begin(), x.labels.end(), label) - x.labels.begin());
    for (int f = first; f <= last; ++f)
      if (m >= x.num_markers() || !x.Valid(f, m)) return false;
  }
  return true;
}

double ClusterRmsMm(const MarkerTrajectories& truth, const std::vector<std::string>& segment) {
  const int gap = 50;
  std::mt19937 rng(10);
  double sum = 0.0;
  long samples = 0;
  for (const std::string& label : segment) {
    const int m = static_cast<int>(std::find(truth.labels.begin(), truth.labels.end(), label) -
                                   truth.labels.begin());
    EXPECT_LT(m, truth.num_markers()) << label;
    if (m >= truth.num_markers()) return 1e9;
    for (int trial = 0; trial < 10; ++trial) {
      const int first = std::uniform_int_distribution<int>(1, truth.num_frames - gap - 1)(rng);
      if (!Visible(truth, segment, first - 1, first + gap)) {
        --trial;  // the truth has a gap there itself: draw again
        continue;
      }
      MarkerTrajectories x = truth;
      CutGap(&x, m, first, first + gap - 1);
      GapFillOptions options;
      options.steps = {{FillMethod::kRigid, gap}};
      options.segments = {segment};
      EXPECT_EQ(FillGaps(&x, options).samples_filled, gap) << label << " " << first;
      for (int f = first; f < first + gap; ++f, ++samples)
        sum += (x.At(f, m) - truth.At(f, m)).squaredNorm();
    }
  }
  return 1000.0 * std::sqrt(sum / samples);
}

TEST(GapFillRigid, RealWalkClustersWithinFiveMillimetresAtHalfASecond) {
  HAMILTON_REQUIRE_SHARED(path, "trc/rajagopal_motion_capture_walk.trc");
  const MarkerTrajectories truth = ReadTrc(path);
  for (const std::vector<std::string>& cluster :
       {std::vector<std::string>{"R.SH1", "R.SH2", "R.SH3", "R.SH4"},
        std::vector<std::string>{"L.TH1", "L.TH2", "L.TH3", "L.TH4"},
        std::vector<std::string>{"R.ASIS", "L.ASIS", "R.PSIS", "S2", "L.PSIS"}}) {
    const double rms_mm = ClusterRmsMm(truth, cluster);
    EXPECT_LT(rms_mm, 5.0) << cluster[0];
    RecordProperty(cluster[0] + "_rms_mm", std::to_string(rms_mm));
  }
}

// The same bar on a Vicon Nexus C3D: the four markers of the Plug-in Gait head band.
TEST(GapFillRigid, ViconHeadWithinFiveMillimetresAtHalfASecond) {
  HAMILTON_REQUIRE_SHARED(path, "c3d/btk-pig/PiG_Motion-FlatFoot-Full.c3d");
  const double rms_mm = ClusterRmsMm(ReadC3dTrajectories(path), {"LFHD", "RFHD", "LBHD", "RBHD"});
  EXPECT_LT(rms_mm, 5.0);
  RecordProperty("head_rms_mm", std::to_string(rms_mm));
}

}  // namespace
}  // namespace hamilton

namespace hamilton {
namespace {

// The rigidity weights (GapFillOptions::rigid_weight_floor_m): a body of four markers (S1..S4)
// of which S4 slides 5 mm back and forth over the segment, X rigid on it. Equal weights let S4's
// slide tilt the fitted frame by a quarter of its share; weighted by the spread of their distance
// to X, the three rigid markers hold the frame (S4's spread, about 1.2 mm RMS, weighs it
// 1 / (1.2^2 + 1) of theirs), and X follows the segment within a fraction of the equal weights'
// error. (A synthetic check of an earlier session reported the opposite, 0.93 against 0.19 mm;
// it is not in the repository, and this re-creation, steady or back-and-forth slides, bodies of
// three or four markers, with or without noise, came out better weighted every time.)
Eigen::Vector3d OneSliding(int m, double t) {
  const Eigen::Vector3d local[5] = {{0.05, 0.06, 0.02},
                                    {0.1, 0.0, 0.0},
                                    {0.0, 0.08, 0.0},
                                    {0.0, 0.0, 0.12},
                                    {-0.05, -0.04, 0.03}};
  const double slide = m == 4 ? 0.005 * std::sin(2 * M_PI * 0.8 * t) : 0.0;
  return Carried(local[m] + slide * Eigen::Vector3d::UnitX(), t);
}

double WeightedGapRms(double floor_m) {
  const MarkerTrajectories truth =
      MakeTrajectories({"X", "S1", "S2", "S3", "S4"}, 300, 100.0, OneSliding);
  MarkerTrajectories x = truth;
  CutGap(&x, 0, 100, 149);
  GapFillOptions options;
  options.steps = {{FillMethod::kRigid, 50}};
  options.segments = {{"X", "S1", "S2", "S3", "S4"}};
  options.rigid_weight_floor_m = floor_m;
  options.peer_window_s = 0.0;  // the frame alone
  EXPECT_EQ(FillGaps(&x, options).samples_filled, 50);
  double sum = 0.0;
  for (int f = 100; f < 150; ++f) sum += (x.At(f, 0) - truth.At(f, 0)).squaredNorm();
  return std::sqrt(sum / 50);
}

TEST(GapFillRigid, ASlidingBodyMarkerWeighsLess) {
  const double equal = WeightedGapRms(0.0), weighted = WeightedGapRms(0.001);
  EXPECT_GT(equal, 2e-5);  // S4's slide shows in X's fill
  EXPECT_LT(weighted, 0.3 * equal);
}

}  // namespace
}  // namespace hamilton
