#pragma once
// Evaluation of a session's results against its truth/ folder (synthetic sessions, or real sessions
// with reference data such as ballet-8cam). This code reads truth/; no estimator links or calls it.
// The figures and their definitions are those of `hamilton evaluate` in ../shared/DESIGN.md; the
// choices DESIGN.md leaves open are written next to each field.

#include <array>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/io/rig_changes_toml.h"
#include "core/io/text_io.h"
#include "core/rig.h"
#include "core/skeleton.h"
#include "core/trajectories.h"
#include "synthetic/evaluation/returning_evaluation.h"

namespace hamilton {

struct EvaluationOptions {
  // An output sample carries the right label when it lies within this distance of the true marker
  // of that label in the same frame (metres). 10 mm is well above the reconstruction noise (< 1 mm)
  // and well below the closest spacing of two markers in the marker sets we use (> 40 mm).
  double label_gate_m = 0.010;

  std::string Check() const;
};

struct MeanMax {
  double mean = 0.0;
  double max = 0.0;
};

struct CalibrationEvaluation {
  double reprojection_rms_px = 0.0;  // [metadata].error of the estimated rig.toml
  MeanMax camera_position_error_mm;  // camera centres, no alignment: the floor sets the world frame
  MeanMax camera_rotation_error_deg;
  MeanMax focal_error_pct;  // |f_est - f_true| / f_true for fx and fy
  std::vector<std::string> cameras;
  std::vector<double> position_error_mm;  // per camera, in `cameras` order
  std::vector<double> rotation_error_deg;
};

struct ReconstructionEvaluation {
  double marker_rmse_mm = 0.0;  // measured (not filled) output samples with the right label
  // Share of truth samples seen by >= 2 cameras that the output has, with the right label. Without
  // truth/visibility.csv every valid truth sample counts.
  double coverage = 0.0;
  double label_accuracy = 0.0;  // share of valid output samples whose label is right
  // Identity changes counted over the take: an output trajectory whose nearest true marker (within
  // the gate) changes from one identified sample to the next counts one swap; two labels exchanged
  // count two.
  int swaps = 0;
  // Share of valid output samples that follow no true marker (none within the label gate in that
  // frame): ghosts and strays kept in the output.
  double ghost_share = 0.0;
  // Stretches that results/labels.csv flags swap_repaired (-1: no labels.csv). `swaps` above counts
  // what is left after the repairs.
  int swaps_repaired = -1;
  // How output trajectories were matched to true markers: by name when every output label is a
  // truth label, else (unlabelled tracks) each to the true marker it lies nearest to most often.
  bool matched_by_name = true;
  long output_samples = 0;
  long truth_samples = 0;  // truth samples that count for coverage
  // marker_rmse_mm frame by frame (the same samples), NaN for a frame with none; not in the JSON.
  std::vector<double> marker_rmse_per_frame_mm;
};

struct SolveEvaluation {
  // Geodesic angle 2 acos(|<q_est, q_true>|) over frames and the segments whose rotation the
  // markers determine (a segment with markers on it or below it); the others are listed as
  // unobserved. DESIGN.md compares each joint's change since the static pose: with
  // D(s) = R_world_from_s(t) R_world_from_s(static)^T, joint = D(parent)^T D(child). The static
  // pose of a calibrated skeleton is its rest pose (calibration makes the static pose the rest
  // pose), and so is the truth's (the synthetic static take sways about the rest pose with zero
  // mean, synthetic/static_take.h); at rest every segment frame is parallel to the world
  // (core/skeleton.h), so R_world_from_s(static) = I and the joint is the rotation relative to the
  // parent that joints.csv holds, which is what is compared, segment by segment by name.
  double joint_angle_rmse_deg = 0.0;
  double joint_angle_max_deg = 0.0;
  // Model markers (forward kinematics of the solved pose) against the reconstructed markers the
  // solver was given (every valid sample).
  double marker_residual_rmse_mm = 0.0;
  std::vector<std::string> segments;
  std::vector<double> per_segment_rmse_deg;
  std::vector<std::string> unobserved_segments;
  // joint_angle_rmse_deg frame by frame over the observed segments; not in the JSON.
  std::vector<double> joint_angle_rmse_per_frame_deg;
};

// results/rig_changes.toml against truth/bumps.toml (both in core/io/rig_changes_toml.h's
// layout). Each true change is paired with the found change of the same camera nearest in frame
// (each found change serves one true change); found changes left over are false changes. Errors
// are maxima over the pairs; none paired: 0.
struct RigChangeEvaluation {
  int true_changes = 0;
  int found_changes = 0;
  int matched = 0;
  int missed = 0;                  // true changes with no found change of that camera
  int false_changes = 0;           // found changes with no true change of that camera
  int frame_error_max = 0;         // |found from_frame - true from_frame|, frames
  double frame_error_max_s = 0.0;  // the same in seconds (session.toml's rate)
  // The pose after the change, found against true, with no alignment (as the calibration figures):
  // includes the error the camera's calibrated pose had before the change.
  double rotation_error_deg_max = 0.0;
  double position_error_mm_max = 0.0;  // camera centre
  // The change itself: the found turn (new pose relative to the pose before it, rig.toml's or
  // the previous found change's) against the true turn (relative to truth/rig.toml's or the
  // previous true change's): the repair's own error, free of the calibration's.
  double turn_error_deg_max = 0.0;
  // The focal length (mean of fx and fy) after the change, found against true, percent of the
  // true one: a change's `matrix` (hamilton reconstruct --bump-intrinsics; synth --bump's
  // FOCAL_PERCENT), else rig.toml's (truth/rig.toml's). Includes the calibration's own error.
  double focal_error_percent_max = 0.0;
  // The change of the focal length itself: found (against rig.toml's or the previous found
  // change's) against true (against truth/rig.toml's or the previous true change's), percent.
  double focal_change_error_percent_max = 0.0;
};

// The calibrated skeleton (DIR/skeleton.toml) against truth/skeleton.toml.
inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();
struct SkeletonEvaluation {
  // Segment lengths: for every non-root segment of both (by name, with the same parent), the
  // distance from its parent's joint to its own (|offset_in_parent|), calibrated - true, mm.
  double segment_length_rms_mm = 0.0;
  double segment_length_max_mm = 0.0;
  int segments = 0;
  // Marker offsets: for every marker of both on the same segment, |offset_in_segment calibrated -
  // true|, mm (the rest frames of both are parallel to the world, so the offsets compare as
  // vectors; the error includes the error of the segment's origin).
  double marker_offset_rms_mm = 0.0;
  double marker_offset_max_mm = 0.0;
  int markers = 0;
  std::vector<std::string> segment_names;  // compared, with their errors (mm)
  std::vector<double> segment_errors_mm;
  // Joint centres of the hips and knees (the origins of thigh_l, thigh_r, shank_l, shank_r; NaN
  // where either skeleton lacks one): the distance, mm, between the calibrated and the true
  // centre, each relative to the mean of the markers its parent segment carries in both (a
  // centre is found from its parent's markers; the rest frames of both are parallel to the world).
  std::array<double, 2> hip_centre_error_mm{kNoValue, kNoValue};   // left, right
  std::array<double, 2> knee_centre_error_mm{kNoValue, kNoValue};  // left, right
};

SkeletonEvaluation EvaluateSkeleton(const Skeleton& calibrated, const Skeleton& truth);

struct TimingEvaluation {
  std::optional<double> calibrate_s, reconstruct_s, solve_s;
  int frames = 0;
  double rate_hz = 0.0;
  std::optional<double> realtime_factor;  // take duration / (reconstruct_s + solve_s)
};

// One subject of several in the take (session.toml [[subject]], docs/two_subjects.md): the
// figures above over that subject's columns alone (output and truth labels "PREFIX:..."), its
// solve (results/<name>/joints.csv against truth/<name>/joints.csv) and skeleton (its skeleton
// file against truth/<name>/skeleton.toml).
struct SubjectEvaluation {
  std::string name;
  std::string prefix;
  std::optional<ReconstructionEvaluation> reconstruction;
  // Valid output samples with this subject's labels that lie within the label gate of another
  // subject's true marker in that frame: labels taken across subjects.
  long cross_subject_samples = 0;
  std::optional<SolveEvaluation> solve;
  std::optional<SkeletonEvaluation> skeleton;
};

// Valid samples of `output` whose label has prefix `prefix` and that lie within options'
// label_gate_m of a true marker (in `truth`, same frame numbers) of another subject (a label
// without that prefix).
long CountCrossSubjectSamples(const MarkerTrajectories& output, const MarkerTrajectories& truth,
                              const std::string& prefix, const EvaluationOptions& options = {});

struct SessionEvaluation {
  std::optional<CalibrationEvaluation> calibration;
  std::optional<ReconstructionEvaluation> reconstruction;
  std::optional<SolveEvaluation> solve;
  // When results/rig_changes.toml and truth/bumps.toml both exist (JSON:
  // reconstruction.rig_changes).
  std::optional<RigChangeEvaluation> rig_changes;
  // When truth/segment_occlusions.csv exists: the hidden markers over the second after each
  // blackout (JSON: reconstruction.returning).
  std::optional<ReturningEvaluation> returning;
  // DIR/skeleton.toml against truth/skeleton.toml, when both exist (zero errors for a copy).
  std::optional<SkeletonEvaluation> skeleton;
  // With session.toml [[subject]] tables: each subject's figures (JSON: "subjects", only then).
  std::vector<SubjectEvaluation> subjects;
  TimingEvaluation timing;
};

CalibrationEvaluation EvaluateCalibration(const Rig& estimated, const Rig& truth);

// `truth_views[frame * truth.num_markers() + marker]` is the number of cameras that saw the sample
// (empty: unknown, every valid truth sample counts).
ReconstructionEvaluation EvaluateReconstruction(const MarkerTrajectories& output,
                                                const MarkerTrajectories& truth,
                                                const std::vector<int>& truth_views,
                                                const EvaluationOptions& options = {});

// `estimated` is the rig the reconstruction used (rig.toml), `truth` truth/rig.toml; a camera of
// a change missing from either is an InputError.
RigChangeEvaluation EvaluateRigChanges(const std::vector<RigChange>& found,
                                       const std::vector<RigChange>& truth, const Rig& estimated,
                                       const Rig& true_rig, double rate_hz);

// `skeleton` is the one the solve used (its markers give the residuals and which segments are
// observed); joints are matched by segment name.
SolveEvaluation EvaluateSolve(const Skeleton& skeleton, const JointsTake& solved,
                              const JointsTake& truth, const MarkerTrajectories& observed);

// Reads DIR's results and DIR/truth and evaluates what both exist for (a stage whose results are
// missing stays nullopt; so does the calibration when rig.toml says adjusted = false). Throws
// InputError when DIR/truth is missing or a file is malformed.
SessionEvaluation EvaluateSessionDir(const std::filesystem::path& dir,
                                     const EvaluationOptions& options = {});

// The subjects of a session with [[subject]] tables (none without): `observed` and `truth` are
// the whole take's output and truth/markers.trc, `truth_views` as for EvaluateReconstruction.
std::vector<SubjectEvaluation> EvaluateSessionSubjects(const std::filesystem::path& dir,
                                                       const MarkerTrajectories* observed,
                                                       const MarkerTrajectories* truth,
                                                       const std::vector<int>& truth_views,
                                                       const EvaluationOptions& options = {});
// ",\n  \"subjects\": {...}" for EvaluationToJson (empty without subjects), and the table's rows.
std::string SubjectsToJson(const std::vector<SubjectEvaluation>& subjects);
std::string SubjectsToTable(const std::vector<SubjectEvaluation>& subjects);

// One JSON object with the keys DESIGN.md lists (null where a stage did not run).
std::string EvaluationToJson(const SessionEvaluation& evaluation);
// A human-readable table.
std::string EvaluationToTable(const SessionEvaluation& evaluation);

// results/timing.toml, written by `hamilton run` (and read back here).
void WriteTiming(const std::filesystem::path& path, const TimingEvaluation& timing);
TimingEvaluation ReadTiming(const std::filesystem::path& path);

}  // namespace hamilton
