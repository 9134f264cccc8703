// Per-subject evaluation (synthetic/evaluation/subject_evaluation.cpp).
#include <gtest/gtest.h>

#include "synthetic/evaluation/evaluation.h"

namespace hamilton {
namespace {

MarkerTrajectories Take(const std::vector<std::string>& labels,
                        const std::vector<Eigen::Vector3d>& positions) {
  MarkerTrajectories t;
  t.rate_hz = 100.0;
  t.labels = labels;
  t.Resize(1);
  for (size_t m = 0; m < labels.size(); ++m) t.Set(0, static_cast<int>(m), positions[m], 0.001f);
  return t;
}

// A sample labelled S1:... that sits on S2's true marker counts for S1, not the other way round;
// a sample on its own subject's marker (even under the wrong name) does not count.
TEST(SubjectEvaluation, CountsLabelsTakenFromAnotherSubject) {
  const Eigen::Vector3d a(0, 0, 1), b(0.2, 0, 1), c(2, 0, 1);
  const MarkerTrajectories truth = Take({"S1:LASI", "S1:RASI", "S2:LASI"}, {a, b, c});
  const MarkerTrajectories output =
      Take({"S1:LASI", "S1:RASI", "S2:LASI"}, {b, c + Eigen::Vector3d(0.003, 0, 0), c});
  EXPECT_EQ(CountCrossSubjectSamples(output, truth, "S1"), 1);
  EXPECT_EQ(CountCrossSubjectSamples(output, truth, "S2"), 0);
  EvaluationOptions tight;
  tight.label_gate_m = 0.002;
  EXPECT_EQ(CountCrossSubjectSamples(output, truth, "S1", tight), 0);
  EXPECT_EQ(SubjectsToJson({}), "");
}

}  // namespace
}  // namespace hamilton
