#include "reconstruct/segment_return.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>

#include "core/error.h"
#include "core/rigid_fit.h"
#include "reconstruct/model_labelling.h"

namespace hamilton {

std::string SegmentReturnOptions::Check() const {
  if (!(reach_margin_m >= 0.0 && std::isfinite(reach_margin_m)))
    return "reach_margin_m must be finite and not negative";
  if (!(rms_factor > 0.0 && std::isfinite(rms_factor))) return "rms_factor must be positive";
  if (!(min_bound_m > 0.0 && max_bound_m >= min_bound_m && std::isfinite(max_bound_m)))
    return "the bounds must satisfy 0 < min_bound_m <= max_bound_m";
  if (!(min_confidence >= 0.0 && min_confidence < 1.0)) return "min_confidence must be in [0, 1)";
  if (!(max_turn_deg > 0.0 && max_turn_deg <= 180.0)) return "max_turn_deg must be in (0, 180]";
  if (min_markers < 2) return "min_markers must be at least 2";
  if (min_track_frames < 1) return "min_track_frames must be at least 1";
  if (max_candidates < min_markers || max_candidates > 10)
    return "max_candidates must be in [min_markers, 10]";
  return "";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Stretch {
  int first = 0, last = 0;  // inclusive
};

struct Assignment {
  std::vector<int> track_of_marker;  // per segment marker: candidate index, or -1
  double rms = kInf;
};

// Runs of solved frames in which none of the segment's labels is measured.
std::vector<Stretch> HiddenStretches(const SegmentModel& s, const MarkerTrajectories& markers) {
  std::vector<Stretch> out;
  bool open = false;
  for (int f = 0; f < markers.num_frames; ++f) {
    bool hidden = s.world_from_segment[f].has_value();
    for (int c : s.columns) hidden = hidden && !markers.Valid(f, c);
    if (hidden && !open) out.push_back({f, f});
    if (hidden) out.back().last = f;
    open = hidden;
  }
  return out;
}

double Reach(const SegmentModel& s, double margin) {
  double reach = 0.0;
  for (const Eigen::Vector3d& o : s.offsets) reach = std::max(reach, o.norm());
  return reach + margin;
}

bool Near(const SegmentModel& s, const MarkerTrajectories& unlabelled, int u, int f, double reach) {
  return unlabelled.Valid(f, u) &&
         (unlabelled.At(f, u) - s.world_from_segment[f]->translation).norm() <= reach;
}

int ValidCount(const MarkerTrajectories& t, int column) {
  int count = 0;
  for (int f = 0; f < t.num_frames; ++f) count += t.Valid(f, column) ? 1 : 0;
  return count;
}

// The unlabelled tracks seen near the joint in the stretch.
std::vector<int> CandidateTracks(const SegmentModel& s, const Stretch& st,
                                 const MarkerTrajectories& unlabelled,
                                 const SegmentReturnOptions& options) {
  const double reach = Reach(s, options.reach_margin_m);
  std::vector<int> out;
  for (int u = 0; u < unlabelled.num_markers(); ++u) {
    if (ValidCount(unlabelled, u) < options.min_track_frames) continue;
    for (int f = st.first; f <= st.last; ++f)
      if (Near(s, unlabelled, u, f, reach)) {
        out.push_back(u);
        break;
      }
  }
  return out;
}

// The frame of the stretch where most candidates are seen near the joint (the earliest of them),
// and those candidates, the nearest max_candidates.
int ReferenceFrame(const SegmentModel& s, const Stretch& st, const MarkerTrajectories& unlabelled,
                   const std::vector<int>& candidates, const SegmentReturnOptions& options,
                   std::vector<int>* seen) {
  const double reach = Reach(s, options.reach_margin_m);
  int best_frame = -1;
  for (int f = st.first; f <= st.last; ++f) {
    std::vector<int> here;
    for (int u : candidates)
      if (Near(s, unlabelled, u, f, reach)) here.push_back(u);
    if (here.size() > seen->size()) *seen = std::move(here), best_frame = f;
  }
  if (best_frame < 0) return -1;
  const Eigen::Vector3d joint = s.world_from_segment[best_frame]->translation;
  auto distance = [&](int u) { return (unlabelled.At(best_frame, u) - joint).norm(); };
  std::sort(seen->begin(), seen->end(), [&](int a, int b) { return distance(a) < distance(b); });
  if (static_cast<int>(seen->size()) > options.max_candidates) seen->resize(options.max_candidates);
  return best_frame;
}

// True when track u holds no sample where label column c is measured.
bool FreeFor(const MarkerTrajectories& markers, int c, const MarkerTrajectories& unlabelled,
             int u) {
  for (int f = 0; f < markers.num_frames; ++f)
    if (unlabelled.Valid(f, u) && markers.Valid(f, c)) return false;
  return true;
}

// free[i][k]: FreeFor the segment's marker i and candidate seen[k], once for every enumeration.
std::vector<std::vector<char>> FreeTable(const SegmentModel& s, const std::vector<int>& seen,
                                         const MarkerTrajectories& markers,
                                         const MarkerTrajectories& unlabelled) {
  std::vector<std::vector<char>> free(s.columns.size(), std::vector<char>(seen.size(), 0));
  for (size_t i = 0; i < s.columns.size(); ++i)
    for (size_t k = 0; k < seen.size(); ++k)
      free[i][k] = FreeFor(markers, s.columns[i], unlabelled, seen[k]) ? 1 : 0;
  return free;
}

// The RMS of the assignment's points about the joint after the rotation fit, or kInf when the
// rotation is undetermined or turns too far from the expected one (held.rotation).
double FitAssignment(const SegmentModel& s, const Rigid3d& held,
                     const std::vector<Eigen::Vector3d>& points, const std::vector<int>& track_of,
                     double max_turn_rad) {
  std::vector<Eigen::Vector3d> from{Eigen::Vector3d::Zero()}, to{held.translation};
  RigidFitOptions fit_options;
  fit_options.weights.push_back(1e6);  // the joint centre stays where the parent puts it
  for (size_t i = 0; i < track_of.size(); ++i)
    if (track_of[i] >= 0) {
      from.push_back(s.offsets[i]);
      to.push_back(points[track_of[i]]);
      fit_options.weights.push_back(1.0);
    }
  const std::optional<Rigid3d> fit = FitRigid(from, to, fit_options);
  if (!fit || fit->rotation.angularDistance(held.rotation) > max_turn_rad) return kInf;
  double sum = 0.0;
  for (size_t i = 1; i < from.size(); ++i)
    sum += (held.translation + fit->rotation * from[i] - to[i]).squaredNorm();
  return std::sqrt(sum / static_cast<double>(from.size() - 1));
}

// Every assignment of `count` distinct candidates to distinct markers, from marker i on.
void Enumerate(size_t i, int count, std::vector<int>* track_of, std::vector<char>* used,
               const std::function<void(const std::vector<int>&)>& visit) {
  if (count == 0) return visit(*track_of);
  if (i == track_of->size() || static_cast<int>(track_of->size() - i) < count) return;
  Enumerate(i + 1, count, track_of, used, visit);  // marker i left out
  for (size_t u = 0; u < used->size(); ++u) {
    if ((*used)[u]) continue;
    (*used)[u] = 1, (*track_of)[i] = static_cast<int>(u);
    Enumerate(i + 1, count - 1, track_of, used, visit);
    (*used)[u] = 0, (*track_of)[i] = -1;
  }
}

// The segment's rotation at frame f as it was relative to its parent in the last frame before
// the stretch (where its markers were seen), or nullopt when there is no such frame.
std::optional<Eigen::Quaterniond> ExpectedRotation(const SegmentModel& s, const Stretch& st,
                                                   int f) {
  const int before = st.first - 1;
  if (before < 0 || !s.world_from_segment[before]) return std::nullopt;
  const Eigen::Quaterniond seen = s.world_from_segment[before]->rotation;
  if (s.world_from_parent.empty()) return seen;  // the root
  if (!s.world_from_parent[before] || !s.world_from_parent[f]) return std::nullopt;
  return (s.world_from_parent[f]->rotation * s.world_from_parent[before]->rotation.conjugate() *
          seen)
      .normalized();
}

// The best and the next best assignment of `count` of the seen candidates at frame f, the
// segment expected to turn as `expected` says.
std::pair<Assignment, double> BestAssignment(const SegmentModel& s, int f, int count,
                                             const Eigen::Quaterniond& expected,
                                             const std::vector<int>& seen,
                                             const std::vector<std::vector<char>>& free,
                                             const MarkerTrajectories& unlabelled,
                                             const SegmentReturnOptions& options) {
  std::vector<Eigen::Vector3d> points;
  for (int u : seen) points.push_back(unlabelled.At(f, u));
  const double max_turn = options.max_turn_deg * std::numbers::pi / 180.0;
  const Rigid3d held(expected, s.world_from_segment[f]->translation);
  Assignment best;
  double next = kInf;
  std::vector<int> track_of(s.columns.size(), -1);
  std::vector<char> used(seen.size(), 0);
  Enumerate(0, count, &track_of, &used, [&](const std::vector<int>& a) {
    for (size_t i = 0; i < a.size(); ++i)
      if (a[i] >= 0 && !free[i][a[i]]) return;
    const double rms = FitAssignment(s, held, points, a, max_turn);
    if (rms < best.rms)
      next = best.rms, best = {a, rms};
    else
      next = std::min(next, rms);
  });
  return {best, next};
}

// The assignment of the most candidates that fits within the bound (a candidate that is no
// marker of the segment, a ghost or a neighbour's marker, is left out by a smaller count), or
// the best of min(candidates, markers) when none does; and the next best of the same count.
std::pair<Assignment, double> ChooseAssignment(const SegmentModel& s, int f,
                                               const Eigen::Quaterniond& expected,
                                               const std::vector<int>& seen, double bound,
                                               const MarkerTrajectories& markers,
                                               const MarkerTrajectories& unlabelled,
                                               const SegmentReturnOptions& options) {
  const int most = std::min(static_cast<int>(seen.size()), static_cast<int>(s.columns.size()));
  const std::vector<std::vector<char>> free = FreeTable(s, seen, markers, unlabelled);
  std::pair<Assignment, double> first;
  for (int count = most; count >= options.min_markers; --count) {
    auto chosen = BestAssignment(s, f, count, expected, seen, free, unlabelled, options);
    if (chosen.first.rms <= bound) return chosen;
    if (count == most) first = std::move(chosen);
  }
  return first;
}

// Moves the samples of column `from` of `source` over [first, last] to column `to` of `target`.
void MoveSamples(int from, int first, int last, int to, MarkerTrajectories* source,
                 MarkerTrajectories* target) {
  const Eigen::Vector3d nan = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  for (int f = std::max(first, 0); f <= std::min(last, source->num_frames - 1); ++f) {
    if (!source->Valid(f, from)) continue;
    const size_t i = source->Index(f, from);
    target->Set(f, to, source->positions[i], source->residuals[i], source->camera_masks[i]);
    source->Set(f, from, nan, -1.0f);
  }
}

// Moves track u of `unlabelled` into label column c of `markers`; returns its record.
LabelRecord MoveTrack(int u, int c, double confidence, MarkerTrajectories* markers,
                      MarkerTrajectories* unlabelled, long* samples) {
  LabelRecord record{markers->labels[c], -1, -1, confidence, {kModelLabelledFlag}};
  for (int f = 0; f < unlabelled->num_frames; ++f) {
    if (!unlabelled->Valid(f, u)) continue;
    if (record.first_frame < 0) record.first_frame = f;
    record.last_frame = f;
    ++*samples;
  }
  MoveSamples(u, record.first_frame, record.last_frame, c, unlabelled, markers);
  return record;
}

// A labelled stretch flagged `unverified`, moved out to an unlabelled column while the segments
// are assigned: its label, its record and the column it was moved to.
struct Extracted {
  int column = 0;
  LabelRecord record;
  int track = 0;
};

// One more than the largest number of the tracks' names U001, U002, ...
int NextTrackNumber(const MarkerTrajectories& unlabelled) {
  int largest = 0;
  for (const std::string& label : unlabelled.labels) {
    int number = 0;
    if (std::sscanf(label.c_str(), "U%d", &number) == 1) largest = std::max(largest, number);
  }
  return largest + 1;
}

std::string TrackName(int number) {
  char name[16];
  std::snprintf(name, sizeof(name), "U%03d", number);
  return name;
}

// `t` with empty columns `extra` after its own, over `frames` frames.
MarkerTrajectories WithColumns(const MarkerTrajectories& t, const std::vector<std::string>& extra,
                               int frames) {
  MarkerTrajectories out;
  out.rate_hz = t.rate_hz;
  out.first_frame = t.first_frame;
  out.labels = t.labels;
  out.labels.insert(out.labels.end(), extra.begin(), extra.end());
  out.Resize(frames);
  for (int f = 0; f < std::min(frames, t.num_frames); ++f)
    for (int m = 0; m < t.num_markers(); ++m) {
      const size_t i = t.Index(f, m);
      out.Set(f, m, t.positions[i], t.residuals[i], t.camera_masks[i]);
    }
  return out;
}

// The unverified stretches of the segments' labels, out of `markers` and `labels` into new
// columns of `unlabelled`: a segment whose only measured samples are unsure counts as hidden.
std::vector<Extracted> ExtractUnverified(const std::vector<SegmentModel>& segments,
                                         MarkerTrajectories* markers,
                                         MarkerTrajectories* unlabelled,
                                         std::vector<LabelRecord>* labels) {
  std::vector<char> of_a_segment(markers->num_markers(), 0);
  for (const SegmentModel& s : segments)
    for (int c : s.columns) of_a_segment[c] = 1;
  std::vector<Extracted> out;
  std::vector<LabelRecord> kept;
  std::vector<std::string> names;
  for (const LabelRecord& r : *labels) {
    const auto it = std::find(markers->labels.begin(), markers->labels.end(), r.marker);
    const int c = static_cast<int>(it - markers->labels.begin());
    if (it == markers->labels.end() || !of_a_segment[c] || !r.HasFlag(kUnverifiedFlag)) {
      kept.push_back(r);
      continue;
    }
    out.push_back({c, r, unlabelled->num_markers() + static_cast<int>(names.size())});
    names.push_back(TrackName(NextTrackNumber(*unlabelled) + static_cast<int>(names.size())));
  }
  if (out.empty()) return out;
  *unlabelled = WithColumns(*unlabelled, names, markers->num_frames);
  for (const Extracted& e : out)
    MoveSamples(e.column, e.record.first_frame, e.record.last_frame, e.track, markers, unlabelled);
  *labels = std::move(kept);
  return out;
}

// The extracted stretches no segment took go back to their labels where those are still free,
// with their records; the others stay unlabelled tracks (a segment took them, or their label).
void RestoreUnassigned(const std::vector<Extracted>& extracted, MarkerTrajectories* markers,
                       MarkerTrajectories* unlabelled, std::vector<LabelRecord>* labels) {
  for (const Extracted& e : extracted) {
    bool empty = true, free = true;
    for (int f = 0; f < markers->num_frames; ++f) {
      if (!unlabelled->Valid(f, e.track)) continue;
      empty = false;
      free = free && !markers->Valid(f, e.column);
    }
    if (empty || !free) continue;
    MoveSamples(e.track, 0, markers->num_frames - 1, e.column, unlabelled, markers);
    labels->push_back(e.record);
  }
}

void CheckInputs(const std::vector<SegmentModel>& segments, const SegmentReturnOptions& options,
                 const MarkerTrajectories& markers, const MarkerTrajectories& unlabelled) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "SegmentReturnOptions: " + problem);
  CheckArgument(unlabelled.num_markers() == 0 || unlabelled.num_frames == markers.num_frames,
                "AssignReturningSegments: the unlabelled tracks need the markers' frames");
  for (const SegmentModel& s : segments) {
    CheckArgument(s.columns.size() == s.offsets.size() &&
                      static_cast<int>(s.world_from_segment.size()) == markers.num_frames &&
                      (s.world_from_parent.empty() ||
                       static_cast<int>(s.world_from_parent.size()) == markers.num_frames),
                  "AssignReturningSegments: segment " + s.name +
                      " needs one offset per column and one pose per frame");
    for (int c : s.columns)
      CheckArgument(c >= 0 && c < markers.num_markers(),
                    "AssignReturningSegments: segment " + s.name + " has a column out of range");
  }
}

// One stretch of one segment: assigns its candidates as a group when the fit is sure.
void AssignStretch(const SegmentModel& s, const Stretch& st, const SegmentReturnOptions& options,
                   double bound, MarkerTrajectories* markers, MarkerTrajectories* unlabelled,
                   std::vector<LabelRecord>* labels, SegmentReturnSummary* summary) {
  const std::vector<int> candidates = CandidateTracks(s, st, *unlabelled, options);
  if (candidates.empty()) return;
  ++summary->stretches;
  std::vector<int> seen;
  const int f = ReferenceFrame(s, st, *unlabelled, candidates, options, &seen);
  if (f < 0 || static_cast<int>(seen.size()) < options.min_markers) return;
  const std::optional<Eigen::Quaterniond> expected = ExpectedRotation(s, st, f);
  if (!expected) return;
  const auto [best, next] =
      ChooseAssignment(s, f, *expected, seen, bound, *markers, *unlabelled, options);
  if (!(best.rms <= bound)) return void(++summary->outside_bound);
  const double confidence = std::isfinite(next) && next > 0.0 ? 1.0 - best.rms / next : 1.0;
  if (confidence < options.min_confidence) return void(++summary->ambiguous);
  ++summary->assigned;
  for (size_t i = 0; i < best.track_of_marker.size(); ++i) {
    if (best.track_of_marker[i] < 0) continue;
    labels->push_back(MoveTrack(seen[best.track_of_marker[i]], s.columns[i], confidence, markers,
                                unlabelled, &summary->samples));
    ++summary->tracks_labelled;
  }
}

}  // namespace

SegmentReturnSummary AssignReturningSegments(const std::vector<SegmentModel>& segments,
                                             double marker_rms_m,
                                             const SegmentReturnOptions& options,
                                             MarkerTrajectories* markers,
                                             MarkerTrajectories* unlabelled,
                                             std::vector<LabelRecord>* labels) {
  CheckInputs(segments, options, *markers, *unlabelled);
  const double scaled = options.rms_factor * marker_rms_m;
  const double bound = std::isfinite(scaled)
                           ? std::clamp(scaled, options.min_bound_m, options.max_bound_m)
                           : options.max_bound_m;
  SegmentReturnSummary summary;
  const std::vector<Extracted> extracted =
      options.unverified_as_unlabelled ? ExtractUnverified(segments, markers, unlabelled, labels)
                                       : std::vector<Extracted>{};
  for (const SegmentModel& s : segments) {
    if (static_cast<int>(s.columns.size()) < options.min_markers) continue;
    for (const Stretch& st : HiddenStretches(s, *markers))
      AssignStretch(s, st, options, bound, markers, unlabelled, labels, &summary);
  }
  RestoreUnassigned(extracted, markers, unlabelled, labels);
  SortLabelRecords(*markers, labels);
  DropEmptyTracks(unlabelled);
  return summary;
}

}  // namespace hamilton
