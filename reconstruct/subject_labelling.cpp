#include "reconstruct/subject_labelling.h"

#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/parallel.h"

namespace hamilton {

namespace {

constexpr double kUnmeasured = std::numeric_limits<double>::infinity();

// How well track t fits label l of one subject whose tracks carry `labels`: the RMS difference
// (metres) between t's distances to the tracks holding l's segment mates, in the frames both are
// seen, and the skeleton's rest distances; kUnmeasured when no mate is seen with it.
double ClaimMismatch(const Skeleton& skeleton, const std::vector<Eigen::Vector3d>& rest,
                     const std::vector<int>& labels,
                     const std::vector<std::vector<FramePoint>>& frames,
                     const std::vector<Track>& tracks, int t, int l) {
  const Track& track = tracks[t];
  double sum = 0.0;
  long count = 0;
  for (size_t u = 0; u < tracks.size(); ++u) {
    const int mate = labels[u];
    if (static_cast<int>(u) == t || mate < 0 || mate == l ||
        skeleton.markers[mate].segment != skeleton.markers[l].segment)
      continue;
    const double rest_distance = (rest[mate] - rest[l]).norm();
    const Track& other = tracks[u];
    const int first = std::max(track.first_frame, other.first_frame);
    const int last = std::min(track.last_frame(), other.last_frame());
    for (int f = first; f <= last; ++f) {
      if (!track.Has(f) || !other.Has(f)) continue;
      const double d =
          (frames[f][track.PointAt(f)].position - frames[f][other.PointAt(f)].position).norm();
      sum += (d - rest_distance) * (d - rest_distance);
      ++count;
    }
  }
  return count > 0 ? std::sqrt(sum / count) : kUnmeasured;
}

}  // namespace

std::vector<int> LabelSubjectTracks(const std::vector<PrefixedSkeleton>& subjects,
                                    const std::vector<std::vector<FramePoint>>& frames,
                                    const std::vector<Track>& tracks, double rate_hz,
                                    const LabellingOptions& options, int num_threads,
                                    SubjectLabellingSummary* summary) {
  CheckArgument(!subjects.empty(), "LabelSubjectTracks: no subject");
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  const int num_subjects = static_cast<int>(subjects.size());
  size_t all_markers = 0;
  for (const PrefixedSkeleton& s : subjects) all_markers += s.skeleton.markers.size();
  CheckArgument(all_markers > 0, "LabelSubjectTracks: the subjects have no markers");

  SubjectLabellingSummary s;
  s.subjects.resize(num_subjects);
  std::vector<std::vector<int>> labels(num_subjects);
  ParallelFor(num_subjects, ThreadCount(num_threads, num_subjects), [&](long k, int) {
    LabellingOptions own = options;
    own.auto_min_share *=
        static_cast<double>(subjects[k].skeleton.markers.size()) / static_cast<double>(all_markers);
    labels[k] = LabelTracks(subjects[k].skeleton, frames, tracks, rate_hz, own, &s.subjects[k]);
  });

  std::vector<int> first_marker(num_subjects, 0);  // of each subject in the combined skeleton
  for (int k = 1; k < num_subjects; ++k)
    first_marker[k] =
        first_marker[k - 1] + static_cast<int>(subjects[k - 1].skeleton.markers.size());
  std::vector<std::vector<Eigen::Vector3d>> rest(num_subjects);
  for (int k = 0; k < num_subjects; ++k)
    rest[k] = MarkerPositions(subjects[k].skeleton, SkeletonPose::Rest(subjects[k].skeleton));

  std::vector<int> combined(tracks.size(), -1);
  for (size_t t = 0; t < tracks.size(); ++t) {
    std::vector<int> claims;
    for (int k = 0; k < num_subjects; ++k)
      if (labels[k][t] >= 0) claims.push_back(k);
    if (claims.empty()) continue;
    if (claims.size() == 1) {
      combined[t] = first_marker[claims[0]] + labels[claims[0]][t];
      continue;
    }
    ++s.contested_tracks;
    double best = kUnmeasured;
    for (int k : claims) {
      const double e = ClaimMismatch(subjects[k].skeleton, rest[k], labels[k], frames, tracks,
                                     static_cast<int>(t), labels[k][t]);
      if (e < best) {
        best = e;
        combined[t] = first_marker[k] + labels[k][t];
      }
    }
    if (combined[t] < 0) ++s.unresolved_tracks;
  }
  if (summary) *summary = s;
  return combined;
}

}  // namespace hamilton
