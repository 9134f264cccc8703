#include "solve/model_alternatives.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "solve/cgm1_direct.h"
#include "solve/cgm1_ik.h"
#include "solve/model_reader.h"
#include "tests/solve/pig_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

// A copy of `t` in which LPSI and RPSI are replaced by one marker SACR at their midpoint (valid
// where both are), as a lab with a single sacral marker records it.
MarkerTrajectories WithSacrum(const MarkerTrajectories& t) {
  const MarkerIndex index(t);
  const int lpsi = index.Find("LPSI"), rpsi = index.Find("RPSI");
  EXPECT_GE(lpsi, 0);
  EXPECT_GE(rpsi, 0);
  MarkerTrajectories out;
  out.rate_hz = t.rate_hz;
  out.first_frame = t.first_frame;
  std::vector<int> kept;
  for (int m = 0; m < t.num_markers(); ++m)
    if (m != lpsi && m != rpsi) {
      kept.push_back(m);
      out.labels.push_back(t.labels[m]);
    }
  out.labels.push_back("SACR");
  out.Resize(t.num_frames);
  for (int f = 0; f < t.num_frames; ++f) {
    for (size_t k = 0; k < kept.size(); ++k)
      if (t.Valid(f, kept[k])) out.Set(f, static_cast<int>(k), t.At(f, kept[k]), 0.0f);
    if (t.Valid(f, lpsi) && t.Valid(f, rpsi))
      out.Set(f, static_cast<int>(kept.size()), (t.At(f, lpsi) + t.At(f, rpsi)) / 2.0, 0.0f);
  }
  return out;
}

std::vector<std::string> PelvisMarkers(const Model& model) {
  return model.segments[model.FindSegment("Pelvis")].markers;
}

MarkerTrajectories Labelled(const std::vector<std::string>& labels) {
  MarkerTrajectories t;
  t.labels = labels;
  t.Resize(1);
  return t;
}

TEST(ModelForTrial, SacrumReplacesBothPosteriorMarkersOnlyWhenTheyAreAbsent) {
  const Model model = LoadModel("cgm1-lower");
  ASSERT_EQ(model.alternatives.size(), 1u);
  EXPECT_EQ(model.alternatives[0].marker, "SACR");
  EXPECT_EQ(model.alternatives[0].segment, "Pelvis");

  const Model sacr = ModelForTrial(model, MarkerIndex(Labelled({"LASI", "RASI", "SACR"})));
  EXPECT_EQ(PelvisMarkers(sacr), (std::vector<std::string>{"LASI", "RASI", "SACR"}));
  EXPECT_TRUE(sacr.HasMarker("SACR"));
  EXPECT_FALSE(sacr.HasMarker("LPSI"));

  const Model both =
      ModelForTrial(model, MarkerIndex(Labelled({"LASI", "RASI", "LPSI", "RPSI", "SACR"})));
  EXPECT_EQ(PelvisMarkers(both),
            (std::vector<std::string>{"LASI", "RASI", "LPSI", "RPSI", "SACR"}));

  const Model plain = ModelForTrial(model, MarkerIndex(Labelled({"LASI", "RASI", "LPSI"})));
  EXPECT_EQ(PelvisMarkers(plain), PelvisMarkers(model));
  EXPECT_FALSE(plain.HasMarker("SACR"));
}

void ExpectModelError(const std::string& text, const std::string& what) {
  const std::filesystem::path path = testing::TempDir() / "model.toml";
  std::ofstream(path) << text;
  try {
    ReadModel(path);
    ADD_FAILURE() << "no error for " << what;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

constexpr const char* kTwoSegments = R"(
[model]
name = "t"
[[segment]]
name = "A"
markers = ["M1", "M2", "M3"]
frame = { method = "points", points = ["M1", "M2", "M3"], axes = "XYZ", origin = "M1" }
[[segment]]
name = "B"
parent = "A"
markers = ["M4"]
frame = { method = "like", like = "A", origin = "M4" }
)";

TEST(ModelForTrial, OrMarkerMustReplaceMarkersOfOneSegmentAndBeNew) {
  ExpectModelError(std::string(kTwoSegments) +
                       "[[point]]\nname = \"P\"\nmethod = \"midpoint\"\nof = [\"M1\", \"M4\"]\n"
                       "or_marker = \"S\"\n",
                   "markers of one segment");
  ExpectModelError(std::string(kTwoSegments) +
                       "[[point]]\nname = \"P\"\nmethod = \"midpoint\"\nof = [\"M1\", \"M2\"]\n"
                       "or_marker = \"M3\"\n",
                   "already a marker");
}

// Plug-in Gait accepts SACR instead of LPSI/RPSI; with SACR at their midpoint the pelvis is the
// same, so every angle must be too (to round-off: the same double arithmetic, 1e-6 degrees).
constexpr double kSameDeg = 1e-6;

struct DirectRun {
  Cgm1Calibration calibration;
  Cgm1Kinematics result;
};

DirectRun RunDirect(const Model& model, const MarkerTrajectories& static_trial,
                    const SubjectMeasurements& subject, const MarkerTrajectories& motion) {
  DirectRun run;
  const Model for_static = ModelForTrial(model, MarkerIndex(static_trial));
  run.calibration = CalibrateCgm1(for_static, static_trial, "static", subject);
  run.result =
      SolveCgm1Direct(ModelForTrial(model, MarkerIndex(motion)), run.calibration.subject, motion);
  return run;
}

TEST(ModelForTrialVicon, DirectAnglesWithSacrumEqualThoseWithBothPosteriorMarkers) {
  HAMILTON_REQUIRE_SHARED(static_path, testing::kPigStatic);
  HAMILTON_REQUIRE_SHARED(motion_path, testing::kPigMotion);
  const C3dFile static_c3d = testing::WithoutStaticOffsets(ReadC3d(static_path));
  const SubjectMeasurements subject = testing::PigSubject(static_c3d);
  const MarkerTrajectories static_trial = C3dToTrajectories(static_c3d);
  const MarkerTrajectories motion =
      C3dToTrajectories(testing::WithoutStaticOffsets(ReadC3d(motion_path)));
  for (const char* name : {"cgm1", "cgm1-lower"}) {
    const Model model = LoadModel(name);
    const DirectRun psis = RunDirect(model, static_trial, subject, motion);
    const DirectRun sacr = RunDirect(model, WithSacrum(static_trial), subject, WithSacrum(motion));
    ASSERT_EQ(sacr.result.angle_names, psis.result.angle_names);
    EXPECT_EQ(sacr.result.summary.frames_with_pelvis, psis.result.summary.frames_with_pelvis);
    EXPECT_TRUE(sacr.result.summary.missing_markers.empty()) << name;
    double worst = 0.0;
    int compared = 0;
    for (size_t i = 0; i < psis.result.angles.size(); ++i)
      for (int c = 0; c < 3; ++c) {
        const double a = psis.result.angles[i][c], b = sacr.result.angles[i][c];
        ASSERT_EQ(std::isfinite(a), std::isfinite(b)) << name << " angle sample " << i;
        if (!std::isfinite(a)) continue;
        worst = std::max(worst, std::abs(a - b));
        ++compared;
      }
    std::printf("%s: %d angle components compared, largest difference %.3g deg\n", name, compared,
                worst);
    EXPECT_GT(compared, 1000);
    EXPECT_LT(worst, kSameDeg) << name;
  }
}

// IK mode: the rigid pelvis carries LASI, RASI and SACR; the issue's IK bars against Vicon's
// angles still hold (tests/solve/cgm1_ik_test.cpp gives them with LPSI and RPSI).
constexpr double kResidualMm = 5.0;

TEST(ModelForTrialVicon, IkWithSacrumMeetsTheIkBars) {
  HAMILTON_REQUIRE_SHARED(static_path, testing::kPigStatic);
  HAMILTON_REQUIRE_SHARED(motion_path, testing::kPigMotion);
  const Model model = LoadModel("cgm1-lower");
  const C3dFile static_c3d = testing::WithoutStaticOffsets(ReadC3d(static_path));
  const MarkerTrajectories static_trial = WithSacrum(C3dToTrajectories(static_c3d));
  const Cgm1Calibration calibration =
      CalibrateCgm1(ModelForTrial(model, MarkerIndex(static_trial)), static_trial, "static",
                    testing::PigSubject(static_c3d));
  bool has_sacr = false;
  for (const MarkerAttachment& m : calibration.rigid.skeleton.markers)
    has_sacr = has_sacr || m.name == "SACR";
  EXPECT_TRUE(has_sacr);
  const C3dFile vicon = ReadC3d(motion_path);
  const MarkerTrajectories motion = WithSacrum(C3dToTrajectories(vicon));
  const Cgm1IkResult ik = SolveCgm1Ik(ModelForTrial(model, MarkerIndex(motion)),
                                      calibration.subject, calibration.rigid, motion);
  std::printf("SACR only: marker residual %.3f mm RMS\n", ik.ik.marker_rmse_mm);
  const std::vector<testing::ComponentError> errors =
      testing::CompareWithVicon(ik.kinematics, vicon, testing::kIkBarAngles);
  ASSERT_EQ(errors.size(), 24u);
  testing::ExpectWithinIkBars(errors);
  EXPECT_LT(ik.ik.marker_rmse_mm, kResidualMm);
}

}  // namespace
}  // namespace hamilton
