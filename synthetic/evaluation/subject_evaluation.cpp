// Per-subject figures of a take with several subjects (evaluation.h SubjectEvaluation).
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/session.h"
#include "core/subjects.h"
#include "synthetic/evaluation/evaluation.h"

namespace hamilton {

namespace fs = std::filesystem;

namespace {

// truth_views of the truth columns labelled "PREFIX:..." (SelectSubject's columns, in order).
std::vector<int> SubjectViews(const MarkerTrajectories& truth, const std::vector<int>& views,
                              const std::string& prefix) {
  if (views.empty()) return {};
  std::vector<int> keep;
  for (int m = 0; m < truth.num_markers(); ++m)
    if (HasSubjectPrefix(truth.labels[m], prefix)) keep.push_back(m);
  std::vector<int> out;
  out.reserve(static_cast<size_t>(truth.num_frames) * keep.size());
  for (int f = 0; f < truth.num_frames; ++f)
    for (int m : keep) out.push_back(views[truth.Index(f, m)]);
  return out;
}

std::string Fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "null";
  std::ostringstream out;
  out << std::setprecision(decimals) << std::fixed << value;
  return out.str();
}

}  // namespace

long CountCrossSubjectSamples(const MarkerTrajectories& output, const MarkerTrajectories& truth,
                              const std::string& prefix, const EvaluationOptions& options) {
  long count = 0;
  const int frames = std::min(output.num_frames, truth.num_frames);
  for (int m = 0; m < output.num_markers(); ++m) {
    if (!HasSubjectPrefix(output.labels[m], prefix)) continue;
    for (int f = 0; f < frames; ++f) {
      if (!output.Valid(f, m)) continue;
      for (int t = 0; t < truth.num_markers(); ++t)
        if (!HasSubjectPrefix(truth.labels[t], prefix) && truth.Valid(f, t) &&
            (output.At(f, m) - truth.At(f, t)).norm() < options.label_gate_m) {
          ++count;
          break;
        }
    }
  }
  return count;
}

std::vector<SubjectEvaluation> EvaluateSessionSubjects(const fs::path& dir,
                                                       const MarkerTrajectories* observed,
                                                       const MarkerTrajectories* truth,
                                                       const std::vector<int>& truth_views,
                                                       const EvaluationOptions& options) {
  const SessionPaths paths(dir);
  if (!fs::exists(paths.session_toml())) return {};
  std::vector<SubjectEvaluation> evaluations;
  for (const SessionSubject& subject : ReadSessionToml(paths.session_toml()).subjects) {
    SubjectEvaluation e;
    e.name = subject.name;
    e.prefix = subject.prefix;
    std::optional<MarkerTrajectories> own;
    if (observed && truth) {
      own = SelectSubject(*observed, subject.prefix);
      e.reconstruction =
          EvaluateReconstruction(*own, SelectSubject(*truth, subject.prefix),
                                 SubjectViews(*truth, truth_views, subject.prefix), options);
      e.cross_subject_samples =
          CountCrossSubjectSamples(*observed, *truth, subject.prefix, options);
    }
    const fs::path skeleton = paths.subject_skeleton(subject);
    const fs::path true_dir = paths.truth() / subject.name;
    if (fs::exists(skeleton) && fs::exists(true_dir / "skeleton.toml"))
      e.skeleton = EvaluateSkeleton(ReadSkeletonToml(skeleton),
                                    ReadSkeletonToml(true_dir / "skeleton.toml"));
    const fs::path joints = paths.subject_results(subject) / "joints.csv";
    if (own && fs::exists(skeleton) && fs::exists(joints) && fs::exists(true_dir / "joints.csv"))
      e.solve = EvaluateSolve(ReadSkeletonToml(skeleton), ReadJointsCsv(joints),
                              ReadJointsCsv(true_dir / "joints.csv"),
                              SelectSubjectUnprefixed(*observed, subject.prefix));
    evaluations.push_back(std::move(e));
  }
  return evaluations;
}

std::string SubjectsToJson(const std::vector<SubjectEvaluation>& subjects) {
  if (subjects.empty()) return "";
  std::ostringstream out;
  out << ",\n  \"subjects\": {";
  for (size_t i = 0; i < subjects.size(); ++i) {
    const SubjectEvaluation& e = subjects[i];
    out << (i ? ", " : "") << "\"" << e.name << "\": {\"reconstruction\": ";
    if (e.reconstruction) {
      const ReconstructionEvaluation& r = *e.reconstruction;
      out << "{\"marker_rmse_mm\": " << Fixed(r.marker_rmse_mm, 4)
          << ", \"coverage\": " << Fixed(r.coverage, 6)
          << ", \"label_accuracy\": " << Fixed(r.label_accuracy, 6) << ", \"swaps\": " << r.swaps
          << ", \"ghost_share\": " << Fixed(r.ghost_share, 6)
          << ", \"cross_subject_samples\": " << e.cross_subject_samples
          << ", \"output_samples\": " << r.output_samples << "}";
    } else {
      out << "null";
    }
    out << ", \"solve\": ";
    if (e.solve)
      out << "{\"joint_angle_rmse_deg\": " << Fixed(e.solve->joint_angle_rmse_deg, 4)
          << ", \"joint_angle_max_deg\": " << Fixed(e.solve->joint_angle_max_deg, 4)
          << ", \"marker_residual_rmse_mm\": " << Fixed(e.solve->marker_residual_rmse_mm, 4) << "}";
    else
      out << "null";
    out << ", \"segment_length_error_mm_rms\": "
        << (e.skeleton ? Fixed(e.skeleton->segment_length_rms_mm, 4) : "null") << "}";
  }
  out << "}";
  return out.str();
}

std::string SubjectsToTable(const std::vector<SubjectEvaluation>& subjects) {
  std::ostringstream out;
  auto row = [&out](const std::string& name, const std::string& value) {
    out << "  " << std::left << std::setw(40) << name << value << "\n";
  };
  for (const SubjectEvaluation& e : subjects) {
    out << "subject " << e.name << " (labels " << e.prefix << ":...)\n";
    if (e.reconstruction) {
      const ReconstructionEvaluation& r = *e.reconstruction;
      row("marker RMSE (mm)", Fixed(r.marker_rmse_mm, 3));
      row("coverage (seen by >= 2 cameras)", Fixed(100.0 * r.coverage, 2) + " %");
      row("label accuracy", Fixed(100.0 * r.label_accuracy, 3) + " %");
      row("label swaps", std::to_string(r.swaps));
      row("samples on another subject's markers", std::to_string(e.cross_subject_samples));
    }
    if (e.solve) {
      row("joint angle RMSE (deg)", Fixed(e.solve->joint_angle_rmse_deg, 3));
      row("marker residual RMSE (mm)", Fixed(e.solve->marker_residual_rmse_mm, 3));
    }
    if (e.skeleton)
      row("segment length error (mm) RMS", Fixed(e.skeleton->segment_length_rms_mm, 3));
  }
  return out.str();
}

}  // namespace hamilton
