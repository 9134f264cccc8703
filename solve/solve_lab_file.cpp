#include "solve/solve_lab_file.h"

#include <algorithm>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/io/angles_csv.h"
#include "core/io/c3d.h"
#include "core/io/c3d_stream.h"
#include "core/io/marker_stream.h"
#include "core/trajectory_chunks.h"
#include "solve/cgm1_ik.h"
#include "solve/cgm1_skeleton_toml.h"
#include "solve/marker_frame.h"
#include "solve/model_alternatives.h"
#include "solve/model_reader.h"
#include "solve/progression_frame.h"

namespace hamilton {

namespace {

constexpr double kDegAsMetres = 1e-3;  // C3dFromTrajectories writes metres as millimetres

// The columns of the trial's labels that the model uses, in trial order.
std::vector<int> ModelColumns(const Model& model, const std::vector<std::string>& labels) {
  std::vector<int> kept;
  for (size_t m = 0; m < labels.size(); ++m)
    if (model.HasMarker(std::string(BareMarkerLabel(labels[m]))))
      kept.push_back(static_cast<int>(m));
  return kept;
}

void AddAngleParameters(const std::vector<std::string>& angle_names, C3dFile* file) {
  file->Set("POINT", C3dParameter::Strings("ANGLES", angle_names));
  file->Set("POINT", C3dParameter::Strings("ANGLE_UNITS", {"deg"}, true));
  file->Set("POINT", C3dParameter::Strings("TYPE_GROUPS", {"ANGLES", "ANGLE"}));
}

// The trial's columns, rate and first frame, without its frames.
MarkerTrajectories Shape(const MarkerTrajectories& chunk) {
  MarkerTrajectories shape;
  shape.rate_hz = chunk.rate_hz;
  shape.first_frame = chunk.first_frame;
  shape.labels = chunk.labels;
  return shape;
}

// What the first pass over the trial finds: what the second pass needs before its first frame.
struct TrialScan {
  MarkerTrajectories shape;  // the trial's columns, rate and first frame; no frames
  int frames = 0;
  ProgressionFrame progression;
  std::vector<SuspectLabel> suspects;
  float max_residual_mm = 0.0f;  // of the model's markers, which solved.c3d keeps
};

// The first pass: reads the trial's markers a chunk at a time. `rigid`: the calibrated rigid
// skeleton of the mislabel check, nullptr for none.
TrialScan ScanTrial(MarkerStreamReader& reader, const Model& model, const MarkerIndex& index,
                    const Skeleton* rigid, const LabSolveOptions& options) {
  TrialScan scan;
  ProgressionFinder progression(index);
  std::optional<MislabelFinder> mislabel;
  if (rigid) mislabel.emplace(*rigid, reader.labels(), options.mislabel);
  const std::vector<int> kept = ModelColumns(model, reader.labels());
  MarkerTrajectories chunk = reader.Read(options.chunk_frames);
  scan.shape = Shape(chunk);
  for (; chunk.num_frames > 0; chunk = reader.Read(options.chunk_frames)) {
    scan.frames += chunk.num_frames;
    progression.Add(chunk);
    if (mislabel) mislabel->Add(chunk);
    scan.max_residual_mm =
        std::max(scan.max_residual_mm, C3dMaxResidualMm(SelectMarkers(chunk, kept)));
  }
  scan.progression = progression.Result();
  if (mislabel) scan.suspects = mislabel->Result();
  return scan;
}

// solved.c3d's header and parameters: SolvedC3d's for the scanned trial.
C3dFile SolvedMetadata(const Model& model, const TrialScan& scan) {
  const Cgm1Kinematics none = EmptyKinematics(model, 0);
  C3dFile file = C3dMetadataFromTrajectories(SolvedPoints(model, scan.shape, none), scan.frames,
                                             scan.max_residual_mm);
  AddAngleParameters(none.angle_names, &file);
  return file;
}

// angles.csv and solved.c3d, fed a chunk of solved frames at a time.
class SolvedWriters {
 public:
  SolvedWriters(const Model& model, const TrialScan& scan, const LabSolveSummary& summary)
      : model_(model),
        angles_(summary.angles_path, EmptyKinematics(model, 0).angle_names, scan.shape.rate_hz),
        solved_(summary.solved_path, SolvedMetadata(model, scan)) {}
  // The frames of `markers` and their kinematics `k`.
  void Append(const MarkerTrajectories& markers, const Cgm1Kinematics& k) {
    angles_.Append(k.angles);
    solved_.Append(SolvedPoints(model_, markers, k));
  }
  void Finish() {
    angles_.Finish();
    solved_.Finish();
  }

 private:
  const Model& model_;
  AnglesCsvStreamWriter angles_;
  C3dCountedWriter solved_;
};

// The kinematics of the trial's chunks, direct or IK.
struct ChunkSolver {
  explicit ChunkSolver(const Model& m) : model(m) {}

  Model model;
  std::optional<Cgm1DirectStream> direct;
  std::optional<Cgm1IkStream> ik;

  Cgm1Kinematics Solve(const MarkerTrajectories& chunk) {
    return direct ? direct->Solve(chunk) : ik->Solve(chunk);
  }
  Cgm1Kinematics Finish(SolveSummary* summary) {
    return direct ? EmptyKinematics(model, 0) : ik->Finish(summary);
  }
};

// The second pass: reads the trial again, solves it a chunk at a time and writes the outputs.
void SolveAndWrite(const std::filesystem::path& motion, const TrialScan& scan,
                   const LabSolveOptions& options, ChunkSolver& solver, SolvedWriters& writers,
                   LabSolveSummary& summary) {
  MarkerStreamReader reader(motion, /*markers_only=*/true);
  MarkerTrajectories pending = scan.shape;  // frames read whose kinematics are still held
  int frames = 0;
  const auto write = [&](const Cgm1Kinematics& k) {
    summary.direct.frames_with_pelvis += k.summary.frames_with_pelvis;
    writers.Append(TakeFirstFrames(k.summary.frames, &pending), k);
  };
  for (MarkerTrajectories chunk = reader.Read(options.chunk_frames); chunk.num_frames > 0;
       chunk = reader.Read(options.chunk_frames)) {
    frames += chunk.num_frames;
    CheckInput(frames <= scan.frames, motion.string(), "", "the file changed while it was solved");
    AppendFrames(chunk, &pending);
    write(solver.Solve(chunk));
  }
  CheckInput(frames == scan.frames, motion.string(), "", "the file changed while it was solved");
  write(solver.Finish(&summary.ik));
}

}  // namespace

MarkerTrajectories SolvedPoints(const Model& model, const MarkerTrajectories& markers,
                                const Cgm1Kinematics& r) {
  const std::vector<int> kept = ModelColumns(model, markers.labels);
  MarkerTrajectories out;
  out.rate_hz = markers.rate_hz;
  out.first_frame = markers.first_frame;
  for (int m : kept) out.labels.push_back(markers.labels[m]);
  for (const std::string& p : r.point_names) out.labels.push_back(p);
  for (const std::string& a : r.angle_names) out.labels.push_back(a);
  out.Resize(markers.num_frames);
  const size_t np = r.point_names.size(), na = r.angle_names.size();
  for (int f = 0; f < markers.num_frames; ++f) {
    int column = 0;
    for (int m : kept) {
      if (markers.Valid(f, m))
        out.Set(f, column, markers.At(f, m), markers.residuals[markers.Index(f, m)],
                markers.camera_masks[markers.Index(f, m)]);
      ++column;
    }
    for (size_t p = 0; p < np; ++p, ++column)
      if (r.points[f * np + p].allFinite()) out.Set(f, column, r.points[f * np + p], 0.0f);
    for (size_t a = 0; a < na; ++a, ++column)
      if (r.angles[f * na + a].allFinite())
        out.Set(f, column, r.angles[f * na + a] * kDegAsMetres, 0.0f);
  }
  return out;
}

std::string LabSolveOptions::Check() const {
  if (method != "direct" && method != "ik") return "method must be direct or ik";
  if (chunk_frames < 1) return "chunk_frames must be >= 1";
  if (std::string p = mislabel.Check(); !p.empty()) return p;
  return ik.Check();
}

std::string LabSolveSummary::Format() const {
  std::ostringstream out;
  out << "model: " << model << ", method: " << method << "\n" << direct.Format();
  if (method == "ik") out << ik.Format();
  return out.str();
}

C3dFile SolvedC3d(const Model& model, const MarkerTrajectories& markers,
                  const Cgm1Kinematics& result) {
  C3dFile file = C3dFromTrajectories(SolvedPoints(model, markers, result));
  AddAngleParameters(result.angle_names, &file);
  return file;
}

LabSolveSummary SolveLabFile(const std::filesystem::path& motion,
                             const std::filesystem::path& skeleton,
                             const std::filesystem::path& out_dir, const LabSolveOptions& options) {
  const std::string problem = options.Check();
  if (!problem.empty()) throw InputError("", "--method", problem);
  const std::optional<std::string> model = SkeletonModelName(skeleton);
  CheckInput(model.has_value(), skeleton.string(), "[model]",
             "not a calibrated subject (write one with hamilton calibrate-subject)");
  const Cgm1SkeletonFile subject = ReadCgm1SkeletonToml(skeleton);
  const bool rigid = !subject.rigid.skeleton.segments.empty();
  if (options.method == "ik")
    CheckInput(rigid, skeleton.string(), "[[segment]]",
               "no rigid skeleton for IK mode: calibrate the subject again");
  MarkerStreamReader first_pass(motion, /*markers_only=*/true);
  MarkerTrajectories labels;
  labels.labels = first_pass.labels();
  const MarkerIndex index(labels);
  const Model model_file = ModelForTrial(LoadModel(subject.model), index);
  CheckInput(index.Missing(model_file.markers).size() < model_file.markers.size(), motion.string(),
             "POINT:LABELS", "no trajectory label matches a marker of the model " + *model);
  const TrialScan scan =
      ScanTrial(first_pass, model_file, index, rigid ? &subject.rigid.skeleton : nullptr, options);
  CheckInput(scan.frames == 0 || scan.shape.rate_hz > 0.0, motion.string(), "",
             "the frame rate must be positive");

  LabSolveSummary summary;
  summary.model = subject.model;
  summary.method = options.method;
  summary.suspect_labels = scan.suspects;
  if (rigid)
    summary.warnings = FormatSuspectLabels(scan.suspects, scan.shape.first_frame, motion.string());
  summary.angles_path = out_dir / "angles.csv";
  summary.solved_path = out_dir / "solved.c3d";
  ChunkSolver solver(model_file);
  if (options.method == "ik")
    solver.ik.emplace(model_file, subject.subject, subject.rigid, scan.shape.labels,
                      scan.progression, options.ik);
  else
    solver.direct.emplace(model_file, subject.subject, index, scan.progression);
  SolvedWriters writers(model_file, scan, summary);
  SolveAndWrite(motion, scan, options, solver, writers, summary);
  summary.direct.frames = scan.frames;
  MarkerTrajectories listed = scan.shape;  // IK mode lists the labels without their prefixes
  if (options.method == "ik") listed.labels = BareMarkerLabels(listed.labels);
  ListModelMarkers(model_file, listed, index, &summary.direct);
  writers.Finish();
  return summary;
}

}  // namespace hamilton
