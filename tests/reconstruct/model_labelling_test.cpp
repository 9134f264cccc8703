// Labelling from the solved skeleton's predictions (reconstruct/model_labelling.h): stretches left
// unlabelled or unsure take the label whose predicted path they follow, within a gate and by a
// margin over the next label. The predictions here are the truth plus a known error (the IK's of
// a hidden segment), so what the gate and margin must do is known exactly.
#include "reconstruct/model_labelling.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace hamilton {
namespace {

constexpr int kFrames = 120;

// Four markers on straight lines 0.1 m apart (x), moving along y at 1 m/s at 120 Hz.
Eigen::Vector3d TruePosition(int marker, int frame, double x0 = 0.0) {
  return {x0 + 0.1 * marker, frame / 120.0, 1.0};
}

MarkerTrajectories Labelled(const std::vector<std::string>& labels, double x0 = 0.0) {
  MarkerTrajectories t;
  t.rate_hz = 120.0;
  t.labels = labels;
  t.Resize(kFrames);
  for (int f = 0; f < kFrames; ++f)
    for (int m = 0; m < t.num_markers(); ++m) t.Set(f, m, TruePosition(m, f, x0), 0.0005f, 3);
  return t;
}

// The predictions: the truth shifted by `error` (what the IK of an unseen segment gets wrong).
MarkerTrajectories Predictions(const MarkerTrajectories& truth, const Eigen::Vector3d& error) {
  MarkerTrajectories p = truth;
  for (int f = 0; f < kFrames; ++f)
    for (int m = 0; m < p.num_markers(); ++m) p.Set(f, m, truth.At(f, m) + error, 0.0f);
  return p;
}

void Hide(MarkerTrajectories* t, int m, int first, int last) {
  for (int f = first; f <= last; ++f) t->Set(f, m, Eigen::Vector3d::Constant(NAN), -1.0f);
}

// Unlabelled tracks: each a column holding `positions(f)` over [first, last].
MarkerTrajectories Tracks(int count) {
  MarkerTrajectories u;
  u.rate_hz = 120.0;
  for (int i = 0; i < count; ++i) u.labels.push_back("U00" + std::to_string(i + 1));
  u.Resize(kFrames);
  return u;
}

template <typename F>
void SetTrack(MarkerTrajectories* u, int column, int first, int last, F position) {
  for (int f = first; f <= last; ++f) u->Set(f, column, position(f), 0.0005f, 5);
}

TEST(ModelLabelling, OptionsAreChecked) {
  EXPECT_EQ(ModelLabellingOptions{}.Check(), "");
  ModelLabellingOptions o;
  o.gate_m = 0.0;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.min_confidence = 1.0;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.min_predicted_share = 0.0;
  EXPECT_NE(o.Check(), "");
}

// Markers 1 and 2 (one segment) hidden over frames 20..79 and back as two unlabelled tracks in
// the other order; the predictions are 3 cm off (beyond any rigid prediction's error, within the
// gate): each track takes its marker's label, the record says model_labelled, and the confidence
// is 1 - d_best / d_next from the known distances.
TEST(ModelLabelling, ReturningSegmentTakesItsLabels) {
  const MarkerTrajectories truth = Labelled({"A", "B", "C", "D"});
  const Eigen::Vector3d error(0.0, 0.0, 0.03);
  MarkerTrajectories markers = truth;
  Hide(&markers, 1, 20, kFrames - 1);
  Hide(&markers, 2, 20, kFrames - 1);
  MarkerTrajectories unlabelled = Tracks(2);
  SetTrack(&unlabelled, 0, 80, kFrames - 1, [&](int f) { return truth.At(f, 2); });
  SetTrack(&unlabelled, 1, 80, kFrames - 1, [&](int f) { return truth.At(f, 1); });
  std::vector<LabelRecord> labels = {{"A", 0, kFrames - 1, 0.9, {}}};
  const ModelLabellingSummary s =
      LabelFromModel(Predictions(truth, error), {}, &markers, &unlabelled, &labels);
  EXPECT_EQ(s.candidates, 2);
  EXPECT_EQ(s.labelled, 2);
  EXPECT_EQ(s.samples, 2 * 40);
  EXPECT_EQ(unlabelled.num_markers(), 0);
  for (int m : {1, 2}) {
    for (int f = 80; f < kFrames; ++f) {
      ASSERT_TRUE(markers.Valid(f, m)) << f;
      EXPECT_EQ(markers.At(f, m), truth.At(f, m));
    }
    EXPECT_FALSE(markers.Valid(50, m));
  }
  ASSERT_EQ(labels.size(), 3u);
  EXPECT_EQ(labels[1].marker, "B");
  EXPECT_EQ(labels[2].marker, "C");
  // d_best = 0.03; the next label is a neighbour 0.1 m away across and 0.03 m up.
  const double next = std::hypot(0.1, 0.03);
  for (int r : {1, 2}) {
    EXPECT_EQ(labels[r].first_frame, 80);
    EXPECT_EQ(labels[r].last_frame, kFrames - 1);
    EXPECT_TRUE(labels[r].HasFlag(kModelLabelledFlag));
    EXPECT_NEAR(labels[r].confidence, 1.0 - 0.03 / next, 1e-9);
  }
}

// A spurious track 6 cm from a missing marker's prediction (gate 5 cm) takes nothing; inside the
// gate but beside the true track (both within a factor 2 of each other) neither takes the label;
// a ghost well behind the true track leaves the label to it.
TEST(ModelLabelling, GhostNearAPredictionIsNotTaken) {
  const MarkerTrajectories truth = Labelled({"A", "B", "C", "D"});
  const MarkerTrajectories predictions = Predictions(truth, Eigen::Vector3d::Zero());
  MarkerTrajectories hidden = truth;
  Hide(&hidden, 1, 20, kFrames - 1);
  auto offset = [&](double dz) {
    return
        [&truth, dz](int f) { return Eigen::Vector3d(truth.At(f, 1) + Eigen::Vector3d(0, 0, dz)); };
  };
  {  // alone, beyond the gate
    MarkerTrajectories markers = hidden, u = Tracks(1);
    SetTrack(&u, 0, 30, 90, offset(0.06));
    std::vector<LabelRecord> labels;
    const ModelLabellingSummary s = LabelFromModel(predictions, {}, &markers, &u, &labels);
    EXPECT_EQ(s.labelled, 0);
    EXPECT_EQ(s.outside_gate, 1);
    EXPECT_EQ(u.num_markers(), 1);
    EXPECT_TRUE(labels.empty());
  }
  {  // beside the true track: contested
    MarkerTrajectories markers = hidden, u = Tracks(2);
    SetTrack(&u, 0, 30, 90, offset(0.004));
    SetTrack(&u, 1, 30, 90, offset(0.006));
    std::vector<LabelRecord> labels;
    const ModelLabellingSummary s = LabelFromModel(predictions, {}, &markers, &u, &labels);
    EXPECT_EQ(s.labelled, 0);
    EXPECT_EQ(s.ambiguous, 2);
  }
  {  // well behind it: the true track takes the label, the ghost stays unlabelled
    MarkerTrajectories markers = hidden, u = Tracks(2);
    SetTrack(&u, 0, 30, 90, offset(0.04));
    SetTrack(&u, 1, 30, 90, offset(0.002));
    std::vector<LabelRecord> labels;
    const ModelLabellingSummary s = LabelFromModel(predictions, {}, &markers, &u, &labels);
    EXPECT_EQ(s.labelled, 1);
    ASSERT_EQ(u.num_markers(), 1);
    EXPECT_EQ(u.labels[0], "U001");
    EXPECT_NEAR((markers.At(60, 1) - truth.At(60, 1)).norm(), 0.002, 1e-9);
  }
}

// A label measured over any frame of a track is not free for it: the point is another marker.
TEST(ModelLabelling, MeasuredLabelIsNotTaken) {
  const MarkerTrajectories truth = Labelled({"A", "B", "C", "D"});
  MarkerTrajectories markers = truth;
  Hide(&markers, 1, 20, 59);  // B back from frame 60
  MarkerTrajectories u = Tracks(1);
  SetTrack(&u, 0, 30, 70, [&](int f) { return truth.At(f, 1); });  // a duplicate of B
  std::vector<LabelRecord> labels;
  const ModelLabellingSummary s =
      LabelFromModel(Predictions(truth, Eigen::Vector3d::Zero()), {}, &markers, &u, &labels);
  EXPECT_EQ(s.labelled, 0);
  EXPECT_FALSE(markers.Valid(40, 1));
}

// An unverified stretch labelled C that follows B's prediction moves to B (its own label free
// again for another track); a confident one is not reconsidered.
TEST(ModelLabelling, UnverifiedStretchIsRelabelled) {
  const MarkerTrajectories truth = Labelled({"A", "B", "C", "D"});
  MarkerTrajectories markers = truth;
  Hide(&markers, 1, 0, kFrames - 1);
  for (int f = 50; f < kFrames; ++f) markers.Set(f, 2, truth.At(f, 1), 0.0005f, 3);  // B as C
  Hide(&markers, 2, 40, 49);
  MarkerTrajectories u = Tracks(0);
  std::vector<LabelRecord> labels = {{"C", 0, 39, 0.8, {}},
                                     {"C", 50, kFrames - 1, 0.0, {kUnverifiedFlag}}};
  const ModelLabellingSummary s =
      LabelFromModel(Predictions(truth, Eigen::Vector3d::Zero()), {}, &markers, &u, &labels);
  EXPECT_EQ(s.candidates, 1);
  EXPECT_EQ(s.relabelled, 1);
  EXPECT_EQ(markers.At(60, 1), truth.At(60, 1));
  EXPECT_FALSE(markers.Valid(60, 2));
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0].marker, "B");
  EXPECT_TRUE(labels[0].HasFlag(kModelLabelledFlag));
  EXPECT_FALSE(labels[0].HasFlag(kUnverifiedFlag));
  EXPECT_EQ(labels[1].marker, "C");
  EXPECT_EQ(labels[1].last_frame, 39);
}

// Two subjects 1 m apart, each missing one marker of the same name: each subject's prediction
// labels only that subject's point.
TEST(ModelLabelling, EachSubjectsPredictionsLabelItsOwnPoints) {
  MarkerTrajectories truth = Labelled({"S1:A", "S1:B", "S2:A", "S2:B"});
  for (int f = 0; f < kFrames; ++f)
    for (int m : {2, 3}) truth.Set(f, m, TruePosition(m - 2, f, 1.0), 0.0005f, 3);
  MarkerTrajectories markers = truth;
  Hide(&markers, 1, 10, kFrames - 1);
  Hide(&markers, 3, 10, kFrames - 1);
  MarkerTrajectories u = Tracks(2);
  SetTrack(&u, 0, 60, 100, [&](int f) { return truth.At(f, 3); });
  SetTrack(&u, 1, 60, 100, [&](int f) { return truth.At(f, 1); });
  std::vector<LabelRecord> labels;
  const ModelLabellingSummary s =
      LabelFromModel(Predictions(truth, {0.0, 0.0, 0.02}), {}, &markers, &u, &labels);
  EXPECT_EQ(s.labelled, 2);
  EXPECT_EQ(markers.At(80, 1), truth.At(80, 1));
  EXPECT_EQ(markers.At(80, 3), truth.At(80, 3));
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0].marker, "S1:B");
  EXPECT_EQ(labels[1].marker, "S2:B");
}

// Filled samples are taken out before labelling (the caller fills again); a label whose
// prediction is missing over most of a track is not measured.
TEST(ModelLabelling, FillsRemovedAndUnpredictedLabelsSkipped) {
  const MarkerTrajectories truth = Labelled({"A", "B"});
  MarkerTrajectories markers = truth;
  for (int f = 20; f < kFrames; ++f) markers.Set(f, 1, truth.At(f, 1), 0.0f);  // filled
  MarkerTrajectories predictions = Predictions(truth, Eigen::Vector3d::Zero());
  Hide(&predictions, 1, 0, 100);  // B predicted in frames 101.. only
  MarkerTrajectories u = Tracks(1);
  SetTrack(&u, 0, 60, kFrames - 1, [&](int f) { return truth.At(f, 1); });
  std::vector<LabelRecord> labels;
  const ModelLabellingSummary s = LabelFromModel(predictions, {}, &markers, &u, &labels);
  EXPECT_FALSE(markers.Valid(30, 1));
  EXPECT_EQ(s.labelled, 0);
  EXPECT_THROW(LabelFromModel(Labelled({"A"}), {}, &markers, &u, &labels), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
