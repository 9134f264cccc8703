#include "app/session_relabel.h"

#include <algorithm>

#include "app/session_fill.h"
#include "core/error.h"
#include "core/io/c3d.h"
#include "core/io/labels_csv.h"
#include "core/io/text_io.h"
#include "core/session.h"
#include "core/subjects.h"
#include "solve/marker_frame.h"
#include "solve/model_fill.h"

namespace hamilton {

namespace fs = std::filesystem;

namespace {

void AddSolve(const ModelPositions& model, int subject, SessionRelabelSummary* s) {
  s->subjects = std::max(s->subjects, subject + 1);
  if (subject > 0) return;
  s->solved_frames = model.solve.solved_frames;
  s->marker_rmse_mm = model.solve.marker_rmse_mm;
}

void AddRound(const ModelLabellingSummary& round, ModelLabellingSummary* total) {
  if (total->candidates == 0) total->candidates = round.candidates;
  total->labelled += round.labelled;
  total->relabelled += round.relabelled;
  total->kept += round.kept;
  total->samples += round.samples;
  total->outside_gate = round.outside_gate;
  total->ambiguous = round.ambiguous;
}

// The segments of the solved skeleton with markers in the take: `columns[i]` is the take's column
// of model column i (labels matched without their subject prefix).
void AddSegments(const ModelPositions& model, const std::vector<int>& columns,
                 std::vector<SegmentModel>* out) {
  const Skeleton& skeleton = model.skeleton;
  std::vector<SegmentModel> segments(skeleton.segments.size());
  for (size_t i = 0; i < columns.size(); ++i) {
    const std::optional<int> k =
        skeleton.FindMarker(std::string(BareMarkerLabel(model.positions.labels[i])));
    if (!k) continue;
    const MarkerAttachment& marker = skeleton.markers[*k];
    segments[marker.segment].columns.push_back(columns[i]);
    segments[marker.segment].offsets.push_back(marker.offset_in_segment);
  }
  for (size_t g = 0; g < segments.size(); ++g) {
    if (segments[g].columns.empty()) continue;
    segments[g].name = skeleton.segments[g].name;
    const int parent = skeleton.segments[g].parent;
    for (const std::vector<Rigid3d>& poses : model.segment_poses) {
      auto pose_of = [&poses](int i) {
        return poses.empty() ? std::nullopt : std::optional<Rigid3d>(poses[i]);
      };
      segments[g].world_from_segment.push_back(pose_of(static_cast<int>(g)));
      if (parent >= 0) segments[g].world_from_parent.push_back(pose_of(parent));
    }
    out->push_back(std::move(segments[g]));
  }
}

std::vector<int> Identity(int n) {
  std::vector<int> columns(n);
  for (int i = 0; i < n; ++i) columns[i] = i;
  return columns;
}

void AddGroups(const SegmentReturnSummary& round, SegmentReturnSummary* total) {
  if (total->stretches == 0) total->stretches = round.stretches;
  total->assigned += round.assigned;
  total->tracks_labelled += round.tracks_labelled;
  total->samples += round.samples;
  total->outside_bound = round.outside_bound;
  total->ambiguous = round.ambiguous;
}

// Every marker's predicted position (missing where no skeleton knows it): one skeleton.toml, or
// each [[subject]]'s skeleton file on its own columns (labels without their prefix); and, when
// `segments` is given, every skeleton's segments with markers in the take.
MarkerTrajectories Predictions(const SessionPaths& paths, const SessionConfig& session,
                               const MarkerTrajectories& measured, const SolveProgress& progress,
                               SessionRelabelSummary* s,
                               std::vector<SegmentModel>* segments = nullptr) {
  if (session.subjects.empty()) {
    CheckInput(fs::exists(paths.skeleton_toml()), paths.skeleton_toml().string(), "",
               "labelling from the model needs the subject's skeleton.toml");
    ModelPositions model = SolveModelPositions(paths.skeleton_toml(), measured, progress);
    AddSolve(model, 0, s);
    if (segments) AddSegments(model, Identity(measured.num_markers()), segments);
    return std::move(model.positions);
  }
  MarkerTrajectories predictions = measured;
  predictions.Resize(measured.num_frames);
  int solved = 0;
  for (const SessionSubject& subject : session.subjects) {
    if (!fs::exists(paths.subject_skeleton(subject))) continue;
    std::vector<int> columns;
    for (int m = 0; m < measured.num_markers(); ++m)
      if (HasSubjectPrefix(measured.labels[m], subject.prefix)) columns.push_back(m);
    const ModelPositions model =
        SolveModelPositions(paths.subject_skeleton(subject),
                            SelectSubjectUnprefixed(measured, subject.prefix), progress);
    AddSolve(model, solved++, s);
    if (segments) AddSegments(model, columns, segments);
    for (int f = 0; f < measured.num_frames; ++f)
      for (size_t i = 0; i < columns.size(); ++i)
        if (model.positions.Valid(f, static_cast<int>(i)))
          predictions.Set(f, columns[i], model.positions.At(f, static_cast<int>(i)), 0.0f);
  }
  CheckInput(solved > 0, paths.session_toml().string(), "[[subject]]",
             "labelling from the model needs a subject's skeleton file");
  return predictions;
}

// The exchanges the model finds (reconstruct/model_swap_check.h), each tested by one IK of the
// exchanged take; returns the predictions of the take as it is then.
MarkerTrajectories RepairSwapsFromModel(const SessionPaths& paths, const SessionConfig& session,
                                        const ModelSwapOptions& options,
                                        MarkerTrajectories predictions,
                                        const SolveProgress& progress, MarkerTrajectories* markers,
                                        std::vector<LabelRecord>* labels,
                                        SessionRelabelSummary* s) {
  std::vector<SwapRepair> kept;
  for (const SwapHypothesis& h : FindSwapHypotheses(*markers, predictions, options)) {
    MarkerTrajectories trial = *markers;
    const SwapRepair& e = h.exchange;
    ExchangeColumns(e.label_a, e.label_b, e.first_frame, e.last_frame, &trial);
    SessionRelabelSummary scratch;
    MarkerTrajectories trial_predictions = Predictions(paths, session, trial, progress, &scratch);
    ++s->swap_hypotheses;
    if (!(PairRms(trial, trial_predictions, e) < options.improvement * h.rms_m)) continue;
    *markers = std::move(trial);
    predictions = std::move(trial_predictions);
    kept.push_back(e);
  }
  s->swaps_repaired += static_cast<int>(kept.size());
  ApplyExchangesToRecords(kept, markers->labels, labels);
  return predictions;
}

// results/unlabelled.c3d, or no columns when there is none.
MarkerTrajectories ReadUnlabelled(const SessionPaths& paths, const MarkerTrajectories& markers) {
  MarkerTrajectories unlabelled;
  unlabelled.rate_hz = markers.rate_hz;
  unlabelled.num_frames = markers.num_frames;
  if (!fs::exists(paths.unlabelled_c3d())) return unlabelled;
  unlabelled = ReadC3dTrajectories(paths.unlabelled_c3d());
  CheckInput(unlabelled.num_frames == markers.num_frames, paths.unlabelled_c3d().string(), "",
             "has " + std::to_string(unlabelled.num_frames) + " frames, the markers " +
                 std::to_string(markers.num_frames) + " (reconstruct again)");
  unlabelled.first_frame = markers.first_frame;
  return unlabelled;
}

void WriteResults(const SessionPaths& paths, const MarkerTrajectories& markers,
                  const MarkerTrajectories& unlabelled, const std::vector<LabelRecord>& labels,
                  const GapFillSummary& fill) {
  WriteRefilledMarkers(paths, markers, fill);
  WriteLabelsCsv(paths.labels_csv(), labels);
  if (unlabelled.num_markers() > 0)
    WriteC3dTrajectories(paths.unlabelled_c3d(), unlabelled);
  else
    fs::remove(paths.unlabelled_c3d());
}

}  // namespace

std::string SessionRelabelOptions::Check() const {
  if (max_rounds < 1) return "max_rounds must be at least 1";
  for (const std::string& problem : {swaps.Check(), segments.Check(), labelling.Check()})
    if (!problem.empty()) return problem;
  return "";
}

SessionRelabelSummary RelabelSessionFromModel(const fs::path& dir, const GapFillOptions& fill,
                                              const SessionRelabelOptions& options,
                                              const SolveProgress& progress) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "SessionRelabelOptions: " + problem);
  const SessionPaths paths(dir);
  const SessionConfig session = ReadSessionToml(paths.session_toml());
  CheckInput(fs::exists(paths.markers_c3d()), paths.markers_c3d().string(), "",
             "no markers to label (run hamilton reconstruct first)");
  MarkerTrajectories markers = ReadC3dTrajectories(paths.markers_c3d());
  RemoveFilledSamples(&markers);
  MarkerTrajectories unlabelled = ReadUnlabelled(paths, markers);
  std::vector<LabelRecord> labels = fs::exists(paths.labels_csv())
                                        ? ReadLabelsCsv(paths.labels_csv())
                                        : std::vector<LabelRecord>{};
  SessionRelabelSummary summary;
  while (summary.rounds < options.max_rounds) {
    ++summary.rounds;
    std::vector<SegmentModel> segments;
    MarkerTrajectories predictions =
        Predictions(paths, session, markers, progress, &summary, &segments);
    if (summary.rounds == 1)
      predictions = RepairSwapsFromModel(paths, session, options.swaps, std::move(predictions),
                                         progress, &markers, &labels, &summary);
    int grouped = 0;
    if (options.group_segments) {
      const SegmentReturnSummary group =
          AssignReturningSegments(segments, 1e-3 * summary.marker_rmse_mm, options.segments,
                                  &markers, &unlabelled, &labels);
      AddGroups(group, &summary.segments);
      grouped = group.tracks_labelled;
    }
    const ModelLabellingSummary round =
        LabelFromModel(predictions, options.labelling, &markers, &unlabelled, &labels);
    AddRound(round, &summary.labelling);
    if (round.labelled + round.relabelled + grouped == 0) break;
  }
  summary.gap_fill = FillGaps(&markers, fill);
  WriteResults(paths, markers, unlabelled, labels, summary.gap_fill);
  return summary;
}

}  // namespace hamilton
