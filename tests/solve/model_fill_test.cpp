// The model gap fill (solve/model_fill.h with FillGaps' model step, reconstruct/gap_fill.h) on a
// synthetic walk with its true skeleton: 0.5 s gaps in markers of every part of the body, filled
// within a bound that follows from the injected noise; a gap longer than the step's maximum left
// alone.
#include "solve/model_fill.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/io/marker_file.h"
#include "reconstruct/gap_fill.h"
#include "solve/calibrate_subject.h"
#include "solve/cgm1_skeleton_toml.h"
#include "tests/solve/model_fill_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

using testing::LabelIndex;
using testing::MakeSyntheticWalk;

constexpr double kRateHz = 120.0;
constexpr double kSigmaM = 0.0005;  // per axis, as a good reconstruction's marker noise
constexpr int kGap = 60;            // 0.5 s

void Cut(MarkerTrajectories* x, int m, int first, int last) {
  for (int f = first; f <= last; ++f) x->Set(f, m, Eigen::Vector3d::Constant(NAN), -1.0f, 0);
}

// RMS error of the model fill of 0.5 s gaps in `gapped` markers of a walk with noise sigma_m
// against the noise-free truth, per marker and pooled (the last entry).
std::vector<double> HalfSecondGapErrors(const std::vector<std::string>& gapped, double sigma_m) {
  const testing::SyntheticWalk walk = MakeSyntheticWalk(300, kRateHz, sigma_m, 10);
  MarkerTrajectories x = walk.measured;
  std::vector<int> first;
  for (size_t i = 0; i < gapped.size(); ++i) {
    first.push_back(30 + 35 * static_cast<int>(i));
    Cut(&x, LabelIndex(x, gapped[i]), first.back(), first.back() + kGap - 1);
  }
  const ModelPositions model = SolveModelPositions(walk.humanoid.skeleton, x);
  EXPECT_EQ(model.solve.solved_frames, 300);
  EXPECT_EQ(model.model_markers, x.num_markers());
  GapFillOptions options;
  options.steps = {{FillMethod::kModel, kGap}};
  const GapFillSummary s = FillGaps(&x, options, &model.positions);
  EXPECT_EQ(s.gaps_filled, static_cast<int>(gapped.size()));
  std::vector<double> errors;
  double sum = 0.0;
  for (size_t i = 0; i < gapped.size(); ++i) {
    const int m = LabelIndex(x, gapped[i]);
    double marker_sum = 0.0;
    for (int f = first[i]; f < first[i] + kGap; ++f)
      marker_sum += (x.At(f, m) - walk.truth.At(f, m)).squaredNorm();
    sum += marker_sum;
    errors.push_back(std::sqrt(marker_sum / kGap));
  }
  errors.push_back(std::sqrt(sum / (kGap * gapped.size())));
  return errors;
}

// One gap per marker, on the shank, foot, thigh, upper arm, head and pelvis, at staggered times.
const std::vector<std::string> kGapped = {"LANK", "RTOE", "LKNE", "RELB", "LFHD", "RASI"};

TEST(ModelFill, HalfSecondGapsOfAWalkWithinTheNoise) {
  const std::vector<double> errors = HalfSecondGapErrors(kGapped, kSigmaM);
  // Each gap's offset blend carries the noise of its two measured ends, RMS sigma sqrt(2) in 3D
  // across the gap (the mean of (1 - s)^2 + s^2 is 2/3 of 3 sigma^2). The pose adds its own
  // error, independent of it: the segment that lost the marker is fitted to its remaining markers
  // and, through its joints, to its neighbours'; for the elbow, whose upper arm carries one other
  // marker, that is up to about twice the blend's. So 3 sqrt(2) sigma bounds each gap and
  // 2 sqrt(2) sigma the pooled RMS.
  for (size_t i = 0; i < kGapped.size(); ++i) {
    EXPECT_LT(errors[i], 3.0 * std::sqrt(2.0) * kSigmaM) << kGapped[i];
    std::printf("  %s %.3f mm", kGapped[i].c_str(), 1e3 * errors[i]);
  }
  EXPECT_LT(errors.back(), 2.0 * std::sqrt(2.0) * kSigmaM);
  std::printf("\nmodel fill of 0.5 s gaps: %.3f mm RMS (sigma %.2f mm per axis)\n",
              1e3 * errors.back(), 1e3 * kSigmaM);
}

// Without noise the fill is the truth but for the IK priors' bias (the elbow's the largest, as
// its upper arm has one other marker, LUPA): the error above is the noise's.
TEST(ModelFill, HalfSecondGapsOfAnExactWalkAreNearlyExact) {
  const std::vector<double> errors = HalfSecondGapErrors(kGapped, 0.0);
  for (size_t i = 0; i < kGapped.size(); ++i) EXPECT_LT(errors[i], 2e-4) << kGapped[i];
  EXPECT_LT(errors.back(), 1e-4);
}

TEST(ModelFill, AGapLongerThanTheStepsMaximumIsLeftAlone) {
  const testing::SyntheticWalk walk = MakeSyntheticWalk(200, kRateHz, kSigmaM, 11);
  MarkerTrajectories x = walk.measured;
  const int m = LabelIndex(x, "LANK");
  Cut(&x, m, 40, 40 + kGap);  // kGap + 1 samples
  const ModelPositions model = SolveModelPositions(walk.humanoid.skeleton, x);
  GapFillOptions options;
  options.steps = {{FillMethod::kModel, kGap}};
  const GapFillSummary s = FillGaps(&x, options, &model.positions);
  EXPECT_EQ(s.gaps_filled, 0);
  EXPECT_EQ(s.gaps_left, 1);
  for (int f = 40; f <= 40 + kGap; ++f) EXPECT_FALSE(x.Valid(f, m)) << f;
}

TEST(ModelFill, LabelsTheSkeletonDoesNotKnowHaveNoModel) {
  const testing::SyntheticWalk walk = MakeSyntheticWalk(20, kRateHz, kSigmaM, 12);
  MarkerTrajectories x = walk.measured;
  x.labels[0] = "NOT_ON_THE_SKELETON";
  const ModelPositions model = SolveModelPositions(walk.humanoid.skeleton, x);
  EXPECT_EQ(model.model_markers, x.num_markers() - 1);
  EXPECT_EQ(model.positions.labels, x.labels);
  for (int f = 0; f < x.num_frames; ++f) {
    EXPECT_FALSE(model.positions.Valid(f, 0));
    EXPECT_TRUE(model.positions.Valid(f, 1));
  }
}

// Issue 10's bar on a lab's trial: Plug-in Gait's subject calibrated from its static trial, 0.5 s
// gaps cut into its four pelvis markers (a segment with three other markers; skin over the
// pelvis, whose markers slide against each other), filled by the model with the peer regression
// (GapFillOptions defaults), within 5 mm RMS. Two takes, four staggered gaps each, so that every
// gap keeps the three other pelvis markers. The Plug-in Gait outputs of the file (joint centres,
// computed by Nexus from the very markers a gap is cut into) are left out: only the skeleton's
// markers are kept.
TEST(ModelFill, PlugInGaitPelvisWithinFiveMillimetresAtHalfASecond) {
  HAMILTON_REQUIRE_SHARED(static_trial, "c3d/btk-pig/PiG_Calibration-FlatFoot-Full.c3d");
  HAMILTON_REQUIRE_SHARED(motion, "c3d/btk-pig/PiG_Motion-FlatFoot-Full.c3d");
  const std::filesystem::path skeleton = testing::TempDir() / "skeleton.toml";
  CalibrateSubject(static_trial, std::nullopt, skeleton);
  const MarkerTrajectories all = ReadMarkerFile(motion).trajectories;
  MarkerTrajectories truth;
  truth.rate_hz = all.rate_hz;
  for (const MarkerAttachment& marker : ReadCgm1SkeletonToml(skeleton).rigid.skeleton.markers)
    if (LabelIndex(all, marker.name) >= 0) truth.labels.push_back(marker.name);
  truth.Resize(all.num_frames);
  for (int f = 0; f < all.num_frames; ++f)
    for (int m = 0; m < truth.num_markers(); ++m)
      if (const int c = LabelIndex(all, truth.labels[m]); all.Valid(f, c))
        truth.Set(f, m, all.At(f, c), 0.0005f, 3);
  const std::vector<std::string> pelvis = {"LASI", "RASI", "LPSI", "RPSI"};
  double sum = 0.0;
  int samples = 0;
  for (int shift : {0, 30}) {
    MarkerTrajectories x = truth;
    for (size_t i = 0; i < pelvis.size(); ++i)
      Cut(&x, LabelIndex(x, pelvis[i]), 10 + shift + 70 * static_cast<int>(i),
          10 + shift + 70 * static_cast<int>(i) + 49);
    const ModelPositions model = SolveModelPositions(skeleton, x);
    GapFillOptions options;
    options.steps = {{FillMethod::kModel, 50}};
    options.segments = {pelvis};
    EXPECT_EQ(FillGaps(&x, options, &model.positions).gaps_filled, 4) << shift;
    for (size_t i = 0; i < pelvis.size(); ++i) {
      const int m = LabelIndex(x, pelvis[i]);
      for (int f = 10 + shift + 70 * static_cast<int>(i), k = 0; k < 50; ++f, ++k, ++samples)
        sum += (x.At(f, m) - truth.At(f, m)).squaredNorm();
    }
  }
  const double rms_mm = 1000.0 * std::sqrt(sum / samples);
  EXPECT_LT(rms_mm, 5.0);
  RecordProperty("pelvis_rms_mm", std::to_string(rms_mm));
}

}  // namespace
}  // namespace hamilton
