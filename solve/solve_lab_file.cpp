#include "solve/solve_lab_file.h"

#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/io/angles_csv.h"
#include "core/io/c3d.h"
#include "core/io/markers_io.h"
#include "solve/cgm1_ik.h"
#include "solve/cgm1_skeleton_toml.h"
#include "solve/marker_frame.h"
#include "solve/model_alternatives.h"
#include "solve/model_reader.h"

namespace hamilton {

namespace {

constexpr double kDegAsMetres = 1e-3;  // C3dFromTrajectories writes metres as millimetres

// The trial's model markers (others dropped), then the joint centres, then the angles.
MarkerTrajectories SolvedPoints(const Model& model, const MarkerTrajectories& markers,
                                const Cgm1Kinematics& r) {
  std::vector<int> kept;
  MarkerTrajectories out;
  out.rate_hz = markers.rate_hz;
  out.first_frame = markers.first_frame;
  for (int m = 0; m < markers.num_markers(); ++m)
    if (model.HasMarker(std::string(BareMarkerLabel(markers.labels[m])))) {
      kept.push_back(m);
      out.labels.push_back(markers.labels[m]);
    }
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

}  // namespace

std::string LabSolveOptions::Check() const {
  if (method != "direct" && method != "ik") return "method must be direct or ik";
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
  file.Set("POINT", C3dParameter::Strings("ANGLES", result.angle_names));
  file.Set("POINT", C3dParameter::Strings("ANGLE_UNITS", {"deg"}, true));
  file.Set("POINT", C3dParameter::Strings("TYPE_GROUPS", {"ANGLES", "ANGLE"}));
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
  LabSolveSummary summary;
  const MarkerTrajectories markers = ReadMarkersOnly(motion);
  const MarkerIndex index(markers);
  const Model model_file = ModelForTrial(LoadModel(subject.model), index);
  CheckInput(index.Missing(model_file.markers).size() < model_file.markers.size(), motion.string(),
             "POINT:LABELS", "no trajectory label matches a marker of the model " + *model);
  if (!subject.rigid.skeleton.segments.empty()) {
    summary.suspect_labels =
        FindMislabelledMarkers(subject.rigid.skeleton, markers, options.mislabel);
    summary.warnings =
        FormatSuspectLabels(summary.suspect_labels, markers.first_frame, motion.string());
  }
  Cgm1Kinematics result;
  if (options.method == "ik") {
    CheckInput(!subject.rigid.skeleton.segments.empty(), skeleton.string(), "[[segment]]",
               "no rigid skeleton for IK mode: calibrate the subject again");
    const Cgm1IkResult ik =
        SolveCgm1Ik(model_file, subject.subject, subject.rigid, markers, options.ik);
    result = ik.kinematics;
    summary.ik = ik.ik;
  } else {
    result = SolveCgm1Direct(model_file, subject.subject, markers);
  }

  summary.model = subject.model;
  summary.direct = result.summary;
  summary.method = options.method;
  summary.angles_path = out_dir / "angles.csv";
  summary.solved_path = out_dir / "solved.c3d";
  const AngleTable table{markers.rate_hz, result.angle_names, result.angles};
  const C3dFile solved =
      SolvedC3d(model_file, markers, result);  // built before anything is written
  WriteAnglesCsv(summary.angles_path, table);
  WriteC3d(summary.solved_path, solved);
  return summary;
}

}  // namespace hamilton
