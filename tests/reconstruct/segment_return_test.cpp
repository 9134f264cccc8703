// The group assignment of a returning segment (reconstruct/segment_return.h): a three-marker
// segment on a swinging parent, hidden, turning relative to the parent meanwhile, and back as
// unlabelled tracks (in shuffled order, with noise), while the pose the IK held is far off. The
// noise and the held error are known, so what the bound, the margin and the turn limit must do is
// known.
#include "reconstruct/segment_return.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace hamilton {
namespace {

constexpr int kFrames = 120, kHiddenFrom = 20, kBackAt = 80;
constexpr double kNoise = 0.0005;  // metres, per coordinate

// The parent's pose: its joint with the segment moves along y at 1 m/s, and it swings about x.
Rigid3d ParentPose(int f) {
  const double angle = 0.8 * std::sin(f / 20.0);
  return Rigid3d(Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX())),
                 Eigen::Vector3d(0.3, f / 120.0, 0.5));
}

// The segment turns relative to its parent by `turn_rad` about z while it is hidden.
Rigid3d TruePose(int f, double turn_rad) {
  const double share = std::clamp((f - kHiddenFrom) / double(kBackAt - kHiddenFrom), 0.0, 1.0);
  const Rigid3d parent = ParentPose(f);
  return Rigid3d(parent.rotation * Eigen::AngleAxisd(share * turn_rad, Eigen::Vector3d::UnitZ()),
                 parent.translation);
}

// Markers A, B (another segment's), and F1, F2, F3 on the segment: the foot-like offsets.
const std::vector<Eigen::Vector3d> kOffsets = {
    {0.0, -0.05, -0.07}, {0.0, 0.14, -0.06}, {0.05, 0.06, -0.07}};

struct Scene {
  SegmentModel segment;
  MarkerTrajectories markers, unlabelled;
  std::vector<LabelRecord> labels;
};

// The segment's markers labelled before kHiddenFrom, back as tracks U1..U3 (F3, F1, F2) from
// kBackAt on, the segment turned by `turn_rad` relative to its parent meanwhile; the pose the IK
// held while it was hidden 135 degrees off (the IK's drift with no marker of it in view); a ghost
// track U4 `ghost_offset` from the joint when given.
Scene MakeScene(double turn_rad, const Eigen::Vector3d* ghost_offset = nullptr) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, kNoise);
  auto noisy = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  };
  Scene s;
  s.markers.rate_hz = s.unlabelled.rate_hz = 120.0;
  s.markers.labels = {"A", "B", "F1", "F2", "F3"};
  s.markers.Resize(kFrames);
  s.unlabelled.labels = {"U1", "U2", "U3"};
  if (ghost_offset) s.unlabelled.labels.push_back("U4");
  s.unlabelled.Resize(kFrames);
  s.segment.name = "foot";
  s.segment.columns = {2, 3, 4};
  s.segment.offsets = kOffsets;
  const Eigen::Quaterniond drift(Eigen::AngleAxisd(135.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()));
  const int track_of_marker[] = {1, 2, 0};
  for (int f = 0; f < kFrames; ++f) {
    const Rigid3d pose = TruePose(f, turn_rad);
    s.segment.world_from_segment.push_back(
        f < kHiddenFrom ? pose : Rigid3d(drift * pose.rotation, pose.translation));
    s.segment.world_from_parent.push_back(ParentPose(f));
    s.markers.Set(f, 0, noisy(pose.translation + Eigen::Vector3d(0, 0, 0.4)), 0.0005f, 3);
    s.markers.Set(f, 1, noisy(pose.translation + Eigen::Vector3d(0.1, 0, 0.4)), 0.0005f, 3);
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d p = noisy(pose * kOffsets[i]);
      if (f < kHiddenFrom) s.markers.Set(f, 2 + i, p, 0.0005f, 3);
      if (f >= kBackAt) s.unlabelled.Set(f, track_of_marker[i], p, 0.0005f, 3);
    }
    if (ghost_offset && f >= kBackAt)
      s.unlabelled.Set(f, 3, noisy(pose.translation + *ghost_offset), 0.0005f, 3);
  }
  for (int m = 0; m < 5; ++m)
    s.labels.push_back({s.markers.labels[m], 0, m < 2 ? kFrames - 1 : kHiddenFrom - 1, 0.9, {}});
  return s;
}

// The noise's RMS distance, as the IK's marker residual would be.
constexpr double kResidual = 0.001;

void ExpectReturnedRight(const Scene& before, const Scene& after) {
  const int track_of_marker[] = {1, 2, 0};
  for (int i = 0; i < 3; ++i)
    for (int f = kBackAt; f < kFrames; ++f) {
      ASSERT_TRUE(after.markers.Valid(f, 2 + i)) << "F" << i + 1 << " frame " << f;
      EXPECT_EQ(after.markers.At(f, 2 + i), before.unlabelled.At(f, track_of_marker[i]));
    }
}

TEST(SegmentReturn, OptionsAreChecked) {
  EXPECT_EQ(SegmentReturnOptions{}.Check(), "");
  SegmentReturnOptions o;
  o.min_markers = 1;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.max_bound_m = 0.5 * o.min_bound_m;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.max_turn_deg = 0.0;
  EXPECT_NE(o.Check(), "");
  Scene s = MakeScene(0.0);
  o.max_turn_deg = 0.0;
  EXPECT_THROW(
      AssignReturningSegments({s.segment}, kResidual, o, &s.markers, &s.unlabelled, &s.labels),
      std::invalid_argument);
}

TEST(SegmentReturn, TracksTakeTheirLabelsAsAGroupDespiteTheHeldPose) {
  // Turned 30 degrees relative to the parent, held 135 degrees off: the predictions from the held
  // pose are centimetres from the returning points (the 5 cm gate of model_labelling), but the
  // joint and the offsets decide.
  const Scene before = MakeScene(30.0 * M_PI / 180.0);
  Scene after = before;
  const SegmentReturnSummary summary = AssignReturningSegments(
      {after.segment}, kResidual, {}, &after.markers, &after.unlabelled, &after.labels);
  EXPECT_EQ(summary.stretches, 1);
  EXPECT_EQ(summary.assigned, 1);
  EXPECT_EQ(summary.tracks_labelled, 3);
  EXPECT_EQ(summary.samples, 3L * (kFrames - kBackAt));
  ExpectReturnedRight(before, after);
  EXPECT_EQ(after.unlabelled.num_markers(), 0);
  int model_labelled = 0;
  for (const LabelRecord& r : after.labels)
    if (r.HasFlag(kModelLabelledFlag)) {
      ++model_labelled;
      EXPECT_EQ(r.first_frame, kBackAt) << r.marker;
      EXPECT_EQ(r.last_frame, kFrames - 1) << r.marker;
      EXPECT_GE(r.confidence, 0.5) << r.marker;
    }
  EXPECT_EQ(model_labelled, 3);
  ASSERT_EQ(after.labels.size(), 8u);
  EXPECT_EQ(after.labels[2].marker, "F1");  // sorted by column, then frame
  EXPECT_EQ(after.labels[3].marker, "F1");
  EXPECT_EQ(after.labels[3].first_frame, kBackAt);
}

TEST(SegmentReturn, AGhostNearTheJointTakesNothing) {
  // A fourth track 8 cm below the joint: the three markers still go to their tracks (the ghost
  // fits no marker), and the ghost stays unlabelled.
  const Eigen::Vector3d ghost(0.0, 0.0, -0.08);
  const Scene before = MakeScene(0.3, &ghost);
  Scene after = before;
  const SegmentReturnSummary summary = AssignReturningSegments(
      {after.segment}, kResidual, {}, &after.markers, &after.unlabelled, &after.labels);
  EXPECT_EQ(summary.tracks_labelled, 3);
  ExpectReturnedRight(before, after);
  ASSERT_EQ(after.unlabelled.num_markers(), 1);
  EXPECT_EQ(after.unlabelled.labels[0], "U4");
}

TEST(SegmentReturn, AnUnverifiedStretchIsACandidateToo) {
  // F1's returning track labelled F2 by the labeller, unverified: the segment counts as hidden,
  // and the group puts F1 and F2 right. An unverified stretch of another label stays as it was.
  const Scene before = MakeScene(0.4);
  Scene s = before;
  for (int f = kBackAt; f < kFrames; ++f) {
    s.markers.Set(f, 3, before.unlabelled.At(f, 1), 0.0005f, 3);
    s.unlabelled.Set(f, 1, Eigen::Vector3d::Constant(NAN), -1.0f);
  }
  s.labels.push_back({"F2", kBackAt, kFrames - 1, 0.0, {kUnverifiedFlag}});
  s.labels[1].flags = {kUnverifiedFlag};  // B's
  const SegmentReturnSummary summary =
      AssignReturningSegments({s.segment}, kResidual, {}, &s.markers, &s.unlabelled, &s.labels);
  EXPECT_EQ(summary.tracks_labelled, 3);
  ExpectReturnedRight(before, s);
  EXPECT_EQ(s.unlabelled.num_markers(), 0);
  int unverified = 0;
  for (const LabelRecord& r : s.labels) unverified += r.HasFlag(kUnverifiedFlag) ? 1 : 0;
  EXPECT_EQ(unverified, 1);
  EXPECT_EQ(s.labels[1].marker, "B");
  EXPECT_TRUE(s.labels[1].HasFlag(kUnverifiedFlag));
  // Left alone (option off), the unverified stretch keeps its wrong label.
  s = before;
  for (int f = kBackAt; f < kFrames; ++f) {
    s.markers.Set(f, 3, before.unlabelled.At(f, 1), 0.0005f, 3);
    s.unlabelled.Set(f, 1, Eigen::Vector3d::Constant(NAN), -1.0f);
  }
  s.labels.push_back({"F2", kBackAt, kFrames - 1, 0.0, {kUnverifiedFlag}});
  SegmentReturnOptions options;
  options.unverified_as_unlabelled = false;
  EXPECT_EQ(
      AssignReturningSegments({s.segment}, kResidual, options, &s.markers, &s.unlabelled, &s.labels)
          .tracks_labelled,
      0);
}

TEST(SegmentReturn, BeyondTheBoundOrTurnedTooFarNothingIsLabelled) {
  // The offsets 2 cm wrong (a calibration far off): no assignment fits within the bound.
  Scene s = MakeScene(0.0);
  for (Eigen::Vector3d& o : s.segment.offsets) o *= 1.3;
  SegmentReturnSummary summary =
      AssignReturningSegments({s.segment}, kResidual, {}, &s.markers, &s.unlabelled, &s.labels);
  EXPECT_EQ(summary.tracks_labelled, 0);
  EXPECT_EQ(summary.outside_bound, 1);
  EXPECT_EQ(s.unlabelled.num_markers(), 3);
  // Turned 120 degrees relative to the parent while hidden: the right assignment turns too far
  // from where the parent carried the segment and is not taken.
  s = MakeScene(120.0 * M_PI / 180.0);
  summary =
      AssignReturningSegments({s.segment}, kResidual, {}, &s.markers, &s.unlabelled, &s.labels);
  EXPECT_EQ(summary.tracks_labelled, 0);
  EXPECT_EQ(s.unlabelled.num_markers(), 3);
}

TEST(SegmentReturn, AMeasuredLabelLeavesTheSegmentAlone) {
  // F2 measured throughout: the segment is never without a label, no stretch is considered.
  const Scene clean = MakeScene(0.5);
  Scene s = clean;
  for (int f = 0; f < kFrames; ++f) s.markers.Set(f, 3, TruePose(f, 0.5) * kOffsets[1], 0.0005f, 3);
  for (int f = kBackAt; f < kFrames; ++f)
    s.unlabelled.Set(f, 2, Eigen::Vector3d::Constant(NAN), -1);
  const SegmentReturnSummary summary =
      AssignReturningSegments({s.segment}, kResidual, {}, &s.markers, &s.unlabelled, &s.labels);
  EXPECT_EQ(summary.stretches, 0);
  EXPECT_EQ(summary.tracks_labelled, 0);
}

}  // namespace
}  // namespace hamilton
