// Functional joint centres through a model's score points: each segment's motion from its markers
// in a labelled trial, SCoRE over all trials, the centre in the parent's anatomical frame at the
// static pose; and the errors that name the trial (markers missing, a real trial without motion).
#include "solve/functional_centres.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/markers_io.h"
#include "core/rotation/conversions.h"
#include "solve/model_evaluate.h"
#include "solve/model_reader.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A pelvis (cgm1-lower's four markers) standing still and a left thigh cluster of four markers
// swinging about `hip` (world, metres) in a star-arc of 30 degrees, noise free.
MarkerTrajectories StarArcTrial(const Eigen::Vector3d& hip, int frames_per_arc) {
  const std::vector<std::pair<std::string, Eigen::Vector3d>> pelvis = {
      {"LASI", {0.12, 0.10, 1.0}},
      {"RASI", {-0.12, 0.10, 1.0}},
      {"LPSI", {0.05, -0.08, 1.03}},
      {"RPSI", {-0.05, -0.08, 1.03}}};
  const std::vector<std::pair<std::string, Eigen::Vector3d>> cluster = {
      {"LC1", {0.04, 0.0, -0.2}},
      {"LC2", {0.06, 0.03, -0.3}},
      {"LC3", {0.05, -0.03, -0.35}},
      {"LC4", {0.02, 0.05, -0.25}}};
  MarkerTrajectories t;
  t.rate_hz = 100.0;
  for (const auto& [name, p] : pelvis) t.labels.push_back(name);
  for (const auto& [name, p] : cluster) t.labels.push_back(name);
  t.Resize(8 * frames_per_arc);
  for (int f = 0; f < t.num_frames; ++f) {
    const int d = f / frames_per_arc, s = f % frames_per_arc;
    const Eigen::Vector3d axis(std::cos(d * kPi / 4), std::sin(d * kPi / 4), 0.0);
    const double a = 30.0 * kPi / 180.0 * std::sin(kPi * s / (frames_per_arc - 1));
    const Eigen::Quaterniond q = QuaternionFromAxisAngle(axis, a);
    for (size_t m = 0; m < pelvis.size(); ++m) t.Set(f, static_cast<int>(m), pelvis[m].second, 0.f);
    for (size_t m = 0; m < cluster.size(); ++m)
      t.Set(f, static_cast<int>(pelvis.size() + m), hip + q * cluster[m].second, 0.f);
  }
  return t;
}

// cgm1-lower with its left hip's child markers set to the cluster above.
Model ModelWithCluster() {
  Model model = LoadModel("cgm1-lower");
  model.points[model.FindPoint("LHJC")].child_markers = {"LC1", "LC2", "LC3", "LC4"};
  return model;
}

// The static pose: the trial's first frame (copied: a PointSet of a trial refers to its index).
PointSet StaticMeans(const MarkerTrajectories& t) {
  const MarkerIndex index(t);
  const PointSet frame(t, index, 0);
  PointSet out;
  for (const std::string& label : t.labels)
    if (frame.Has(label)) out.Set(label, frame.At(label));
  return out;
}

TEST(FunctionalCentres, ScorePointGetsTheCentreInThePelvisFrame) {
  const Eigen::Vector3d hip(0.08, 0.03, 0.92);
  const MarkerTrajectories trial = StarArcTrial(hip, 20);
  Model model = ModelWithCluster();
  // The right hip's cluster is absent: give it the left's (it moves the same) so both pass.
  model.points[model.FindPoint("RHJC")].child_markers = {"LC1", "LC2", "LC3", "LC4"};
  std::map<std::string, Eigen::Vector3d> centres;
  const std::vector<FunctionalCentreSummary> s = FindFunctionalCentres(
      model, Cgm1Subject{}, StaticMeans(trial), {{"hipfunc.trc", trial}}, {}, &centres);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_TRUE(s[0].functional);
  EXPECT_EQ(s[0].point, "LHJC");
  EXPECT_EQ(s[0].fallback, "davis");
  EXPECT_EQ(s[0].score.frames, 160);
  EXPECT_LT(s[0].score.residual_rms_mm, 1e-6);
  // Evaluated with the functional centre, the model's LHJC is the true hip.
  Cgm1Subject subject;
  subject.functional_centres = centres;
  PointSet points = StaticMeans(trial);
  EvaluateModel(model, subject, &points);
  EXPECT_LT((points.At("LHJC") - hip).norm(), 1e-9);
  EXPECT_NE(FormatFunctionalCentres(s).find("LHJC   SCoRE"), std::string::npos)
      << FormatFunctionalCentres(s);
}

TEST(FunctionalCentres, WithoutTrialsTheFallbacksAreListed) {
  std::map<std::string, Eigen::Vector3d> centres;
  const std::vector<FunctionalCentreSummary> s =
      FindFunctionalCentres(LoadModel("cgm1"), Cgm1Subject{}, PointSet{}, {}, {}, &centres);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_FALSE(s[1].functional);
  EXPECT_TRUE(centres.empty());
  EXPECT_NE(FormatFunctionalCentres(s).find("RHJC   davis, the model's fallback"),
            std::string::npos)
      << FormatFunctionalCentres(s);
}

void ExpectInputError(const Model& model, const FunctionalTrial& trial, const PointSet& means,
                      const std::string& what) {
  std::map<std::string, Eigen::Vector3d> centres;
  try {
    FindFunctionalCentres(model, Cgm1Subject{}, means, {trial}, {}, &centres);
    ADD_FAILURE() << "no error for " << what;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(trial.file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(FunctionalCentres, MissingMarkersAndNoMotionNameTheTrial) {
  const MarkerTrajectories trial = StarArcTrial(Eigen::Vector3d(0.08, 0.03, 0.92), 20);
  // cgm1's thigh has two markers (LTHI, LKNE), which the trial does not even have.
  ExpectInputError(LoadModel("cgm1-lower"), {"hipfunc.trc", trial}, StaticMeans(trial),
                   "needs at least 3 markers moving with LeftThigh");
  MarkerTrajectories still = trial;
  for (int f = 0; f < still.num_frames; ++f)
    for (int m = 0; m < still.num_markers(); ++m) still.Set(f, m, trial.At(0, m), 0.f);
  Model model = ModelWithCluster();
  model.points[model.FindPoint("RHJC")].child_markers = {"LC1", "LC2", "LC3", "LC4"};
  ExpectInputError(model, {"still.trc", still}, StaticMeans(trial), "too little motion");
}

// BTKData's FunctionalStatic.c3d is, despite its name, a standing trial with thigh clusters
// (LF01-LF05): its hips turn less than a degree, and SCoRE refuses it naming the file.
TEST(FunctionalCentresBtk, ARealTrialWithoutHipMotionIsRefused) {
  HAMILTON_REQUIRE_SHARED(path, "c3d/btk-others/FunctionalStatic.c3d");
  const MarkerTrajectories trial = ReadMarkersOnly(path);
  Model model = LoadModel("cgm1-lower");
  for (const char* side : {"L", "R"}) {
    std::vector<std::string> cluster;
    for (int i = 1; i <= 5; ++i) cluster.push_back(std::string(side) + "F0" + std::to_string(i));
    model.points[model.FindPoint(std::string(side) + "HJC")].child_markers = cluster;
  }
  ExpectInputError(model, {path.string(), trial}, StaticMeans(trial), "too little motion");
}

}  // namespace
}  // namespace hamilton
