// Per-subject figures of a take with several subjects (evaluation.h SubjectEvaluation).
#include <algorithm>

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

}  // namespace hamilton
