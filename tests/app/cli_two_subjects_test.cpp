// `hamilton synth --subjects 2`, `hamilton run` and `hamilton evaluate` on a two-subject `tiny`
// session as a user runs them (docs/two_subjects.md): both subjects calibrated from their own
// static takes, labelled, solved into results/<name>/ and evaluated one by one.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "synthetic/evaluation/evaluation.h"
#include "tests/app/cli_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;
using testing::Hamilton;
using testing::Result;

TEST(CliTwoSubjects, RunLabelsSolvesAndEvaluatesEachSubject) {
  const fs::path dir = testing::TempDir() / "two";
  const Result synth = Hamilton("synth --preset tiny --subjects 2 --seed 3 --out " + dir.string());
  ASSERT_EQ(synth.status, 0) << synth.output;
  EXPECT_NE(synth.output.find("2 subjects, 90 markers"), std::string::npos) << synth.output;
  const Result run = Hamilton("run --no-report " + dir.string());
  ASSERT_EQ(run.status, 0) << run.output;
  for (const char* file : {"skeleton_S1.toml", "skeleton_S2.toml", "results/S1/joints.csv",
                           "results/S2/motion.bvh", "results/S2/static.trc"})
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  EXPECT_FALSE(fs::exists(dir / "skeleton.toml"));
  const Result json = Hamilton("evaluate --json " + dir.string());
  ASSERT_EQ(json.status, 0) << json.output;
  EXPECT_NE(json.output.find("\"subjects\": {\"S1\""), std::string::npos) << json.output;

  const SessionEvaluation e = EvaluateSessionDir(dir);
  ASSERT_EQ(e.subjects.size(), 2u);
  for (const SubjectEvaluation& s : e.subjects) {
    ASSERT_TRUE(s.reconstruction && s.solve && s.skeleton) << s.name;
    // The bars of the single-subject tiny pipeline (tests/e2e/pipeline_test.cpp), per subject.
    EXPECT_GE(s.reconstruction->label_accuracy, 0.995) << s.name;
    EXPECT_GE(s.reconstruction->coverage, 0.98) << s.name;
    EXPECT_EQ(s.cross_subject_samples, 0) << s.name;
    EXPECT_LT(s.solve->joint_angle_rmse_deg, 1.0) << s.name;
    EXPECT_LT(s.solve->marker_residual_rmse_mm, 2.0) << s.name;
    EXPECT_GT(s.solve->marker_residual_rmse_mm, 0.0) << s.name;  // its markers were matched
  }
  // A bad [[subject]] table is bad input (exit 2) naming the file and the table.
  testing::WriteText(dir / "session.toml",
                     "[session]\nrate_hz = 120.0\ncameras = [\"cam_01\", \"cam_02\"]\n"
                     "[[subject]]\nname = \"S1\"\nmodel = \"humanoid\"\n"
                     "[[subject]]\nname = \"S1\"\nmodel = \"humanoid\"\n");
  const Result bad = Hamilton("run --no-report " + dir.string());
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("[[subject]] 2.name"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace hamilton
