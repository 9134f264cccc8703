#include "reconstruct/subject_labelling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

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

// The mean over track t's frames of its distance to the nearest point of a track that `combined`
// gives to subject k (labels in [first, end)); kUnmeasured when no such track is seen with it.
double NearestOwnDistance(const std::vector<int>& combined, int first, int end,
                          const std::vector<std::vector<FramePoint>>& frames,
                          const std::vector<Track>& tracks, int t) {
  const Track& track = tracks[t];
  double sum = 0.0;
  long count = 0;
  for (int f = track.first_frame; f <= track.last_frame(); ++f) {
    if (!track.Has(f)) continue;
    double nearest = kUnmeasured;
    for (size_t u = 0; u < tracks.size(); ++u)
      if (combined[u] >= first && combined[u] < end && tracks[u].Has(f))
        nearest = std::min(nearest, (frames[f][tracks[u].PointAt(f)].position -
                                     frames[f][track.PointAt(f)].position)
                                        .norm());
    if (nearest < kUnmeasured) sum += nearest, ++count;
  }
  return count > 0 ? sum / count : kUnmeasured;
}

// The combined label of every track from each subject's labels (labels[k][t]); contested tracks
// to the best measurable claim. lost[k] gets the tracks subject k claimed and another won.
std::vector<int> JoinClaims(const std::vector<PrefixedSkeleton>& subjects,
                            const std::vector<std::vector<int>>& labels,
                            const std::vector<std::vector<FramePoint>>& frames,
                            const std::vector<Track>& tracks, SubjectLabellingSummary* s,
                            std::vector<std::vector<int>>* lost) {
  const int num_subjects = static_cast<int>(subjects.size());
  std::vector<int> first_marker(num_subjects, 0);  // of each subject in the combined skeleton
  for (int k = 1; k < num_subjects; ++k)
    first_marker[k] =
        first_marker[k - 1] + static_cast<int>(subjects[k - 1].skeleton.markers.size());
  std::vector<std::vector<Eigen::Vector3d>> rest(num_subjects);
  for (int k = 0; k < num_subjects; ++k)
    rest[k] = MarkerPositions(subjects[k].skeleton, SkeletonPose::Rest(subjects[k].skeleton));
  s->contested_tracks = s->unresolved_tracks = 0;
  lost->assign(num_subjects, {});
  std::vector<int> combined(tracks.size(), -1);
  std::vector<std::pair<int, std::vector<int>>> unmeasured;  // tracks and their claims
  for (size_t t = 0; t < tracks.size(); ++t) {
    std::vector<int> claims;
    for (int k = 0; k < num_subjects; ++k)
      if (labels[k][t] >= 0) claims.push_back(k);
    if (claims.empty()) continue;
    if (claims.size() == 1) {
      combined[t] = first_marker[claims[0]] + labels[claims[0]][t];
      continue;
    }
    ++s->contested_tracks;
    double best = kUnmeasured;
    int winner = -1;
    for (int k : claims) {
      const double e = ClaimMismatch(subjects[k].skeleton, rest[k], labels[k], frames, tracks,
                                     static_cast<int>(t), labels[k][t]);
      if (e < best) best = e, winner = k;
    }
    if (winner < 0) {
      unmeasured.push_back({static_cast<int>(t), claims});
      continue;
    }
    combined[t] = first_marker[winner] + labels[winner][t];
    for (int k : claims)
      if (k != winner) (*lost)[k].push_back(static_cast<int>(t));
  }
  // Claims no rigidity measures (a label alone on its segment, or no mate in view): to the
  // subject whose other markers lie nearest.
  const std::vector<int> decided = combined;
  for (const auto& [t, claims] : unmeasured) {
    double best = kUnmeasured;
    int winner = -1;
    for (int k : claims) {
      const int end = first_marker[k] + static_cast<int>(subjects[k].skeleton.markers.size());
      const double d = NearestOwnDistance(decided, first_marker[k], end, frames, tracks, t);
      if (d < best) best = d, winner = k;
    }
    if (winner < 0) {
      ++s->unresolved_tracks;
      continue;
    }
    combined[t] = first_marker[winner] + labels[winner][t];
    for (int k : claims)
      if (k != winner) (*lost)[k].push_back(t);
  }
  return combined;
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
  // Each subject's tracks: all, less those another subject won from it in an earlier round
  // (emptied, so that its labelling never sees them).
  std::vector<std::vector<Track>> own(num_subjects, tracks);
  std::vector<char> run(num_subjects, 1);
  std::vector<int> combined;
  for (int round = 0;; ++round) {
    std::vector<int> to_run;
    for (int k = 0; k < num_subjects; ++k)
      if (run[k]) to_run.push_back(k);
    ParallelFor(static_cast<long>(to_run.size()), ThreadCount(num_threads, to_run.size()),
                [&](long i, int) {
                  const int k = to_run[i];
                  LabellingOptions o = options;
                  o.auto_min_share *= static_cast<double>(subjects[k].skeleton.markers.size()) /
                                      static_cast<double>(all_markers);
                  labels[k] =
                      LabelTracks(subjects[k].skeleton, frames, own[k], rate_hz, o, &s.subjects[k]);
                });
    std::vector<std::vector<int>> lost;
    combined = JoinClaims(subjects, labels, frames, tracks, &s, &lost);
    // A subject that lost tracks labels again without them (it may have taken another subject's
    // body for its own), at most once per subject.
    bool again = false;
    for (int k = 0; k < num_subjects; ++k) {
      run[k] = !lost[k].empty() && round < num_subjects;
      for (int t : lost[k]) own[k][t].points.clear();
      again = again || run[k];
    }
    if (!again) break;
    ++s.relabelled;
  }
  if (summary) *summary = s;
  return combined;
}

}  // namespace hamilton
