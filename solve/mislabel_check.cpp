#include "solve/mislabel_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "core/error.h"
#include "core/trajectory_chunks.h"
#include "solve/marker_frame.h"

namespace hamilton {

namespace {

using RigidPair = MislabelFinder::RigidPair;

std::vector<std::vector<RigidPair>> SegmentPairs(const Skeleton& skeleton,
                                                 const std::vector<std::string>& labels) {
  std::map<std::string, int, std::less<>> column;
  for (size_t m = 0; m < labels.size(); ++m)
    column.emplace(std::string(BareMarkerLabel(labels[m])), static_cast<int>(m));
  std::vector<std::vector<std::pair<int, Eigen::Vector3d>>> members(skeleton.segments.size());
  for (const MarkerAttachment& m : skeleton.markers)
    if (auto it = column.find(m.name); it != column.end())
      members[m.segment].push_back({it->second, m.offset_in_segment});
  std::vector<std::vector<RigidPair>> pairs(skeleton.segments.size());
  for (size_t s = 0; s < members.size(); ++s)
    for (size_t i = 0; i < members[s].size(); ++i)
      for (size_t j = i + 1; j < members[s].size(); ++j)
        pairs[s].push_back({members[s][i].first, members[s][j].first,
                            (members[s][i].second - members[s][j].second).norm()});
  return pairs;
}

double Jump(const MarkerTrajectories& t, int f, int m) {
  if (f == 0 || !t.Valid(f - 1, m)) return INFINITY;
  return (t.At(f, m) - t.At(f - 1, m)).norm();
}

// Blames, in frame f, the markers of one segment's broken pairs (see the header).
void BlameFrame(const MarkerTrajectories& t, int f, const std::vector<RigidPair>& pairs,
                double gate_m, std::vector<double>* blamed) {
  std::map<int, int> visible_pairs, broken_pairs;
  std::map<int, double> worst;
  std::vector<const RigidPair*> broken;
  for (const RigidPair& p : pairs) {
    if (!t.Valid(f, p.a) || !t.Valid(f, p.b)) continue;
    ++visible_pairs[p.a];
    ++visible_pairs[p.b];
    const double e = std::abs((t.At(f, p.a) - t.At(f, p.b)).norm() - p.distance);
    if (e <= gate_m) continue;
    ++broken_pairs[p.a];
    ++broken_pairs[p.b];
    worst[p.a] = std::max(worst[p.a], e);
    worst[p.b] = std::max(worst[p.b], e);
    broken.push_back(&p);
  }
  const size_t n = static_cast<size_t>(t.num_markers());
  auto blame = [&](int m) { (*blamed)[f * n + m] = std::max((*blamed)[f * n + m], worst[m]); };
  for (const auto& [m, count] : broken_pairs)
    if (visible_pairs[m] >= 2 && 2 * count > visible_pairs[m]) blame(m);
  for (const RigidPair* p : broken) {
    if (visible_pairs[p->a] >= 2 || visible_pairs[p->b] >= 2) continue;
    // A lone pair: the marker blamed in the frame before stays blamed, else the one that jumped.
    const bool a_before = f > 0 && (*blamed)[(f - 1) * n + p->a] > 0.0;
    const bool b_before = f > 0 && (*blamed)[(f - 1) * n + p->b] > 0.0;
    if (a_before != b_before) {
      blame(a_before ? p->a : p->b);
    } else {
      blame(Jump(t, f, p->a) >= Jump(t, f, p->b) ? p->a : p->b);
    }
  }
}

}  // namespace

std::string MislabelCheckOptions::Check() const {
  if (!(gate_m > 0.0) || !std::isfinite(gate_m)) return "gate_m must be positive";
  if (min_frames < 1) return "min_frames must be at least 1";
  return {};
}

MislabelFinder::MislabelFinder(const Skeleton& skeleton, const std::vector<std::string>& labels,
                               const MislabelCheckOptions& options)
    : options_(options),
      pairs_(SegmentPairs(skeleton, labels)),
      blamed_(labels.size(), 0.0),
      open_(labels.size()) {
  last_.labels = labels;
  for (size_t m = 0; m < labels.size(); ++m) open_[m] = {labels[m], -1, -1, 0.0};
}

void MislabelFinder::Add(const MarkerTrajectories& chunk) {
  CheckArgument(chunk.labels == last_.labels, "MislabelFinder: the chunk's columns differ");
  if (chunk.num_frames == 0) return;
  // The chunk after the frame before it (whose markers and blame the first frame's blame reads).
  const int offset = frames_ > 0 ? 1 : 0;
  MarkerTrajectories joined;
  if (offset > 0) {
    joined = last_;
    AppendFrames(chunk, &joined);
  }
  const MarkerTrajectories& t = offset > 0 ? joined : chunk;
  const size_t n = static_cast<size_t>(t.num_markers());
  std::vector<double> blamed(static_cast<size_t>(t.num_frames) * n, 0.0);
  if (offset > 0) std::copy(blamed_.begin(), blamed_.end(), blamed.begin());
  for (int f = offset; f < t.num_frames; ++f)
    for (const std::vector<RigidPair>& segment : pairs_)
      BlameFrame(t, f, segment, options_.gate_m, &blamed);
  Runs(blamed, offset, chunk.num_frames);
  last_.Resize(1);
  for (int m = 0; m < t.num_markers(); ++m)
    if (t.Valid(t.num_frames - 1, m)) last_.Set(0, m, t.At(t.num_frames - 1, m), 0.0f);
  blamed_.assign(blamed.end() - static_cast<std::ptrdiff_t>(n), blamed.end());
  frames_ += chunk.num_frames;
}

// Extends, opens and closes each marker's runs of blamed frames over rows [first_row, first_row +
// rows) of `blamed` (take frames frames_, ...).
void MislabelFinder::Runs(const std::vector<double>& blamed, int first_row, int rows) {
  const size_t n = open_.size();
  for (size_t m = 0; m < n; ++m)
    for (int r = 0; r < rows; ++r) {
      const double e = blamed[static_cast<size_t>(first_row + r) * n + m];
      SuspectLabel& run = open_[m];
      if (e <= 0.0) {
        CloseRun(m);
        continue;
      }
      if (run.first_frame < 0) run.first_frame = frames_ + r;
      run.last_frame = frames_ + r;
      run.max_error_m = std::max(run.max_error_m, e);
    }
}

void MislabelFinder::CloseRun(size_t m) {
  SuspectLabel& run = open_[m];
  if (run.first_frame < 0) return;
  if (run.last_frame - run.first_frame + 1 >= options_.min_frames) suspects_.push_back(run);
  run = {run.marker, -1, -1, 0.0};
}

std::vector<SuspectLabel> MislabelFinder::Result() const {
  std::vector<SuspectLabel> suspects = suspects_;
  for (const SuspectLabel& run : open_)
    if (run.first_frame >= 0 && run.last_frame - run.first_frame + 1 >= options_.min_frames)
      suspects.push_back(run);
  std::sort(suspects.begin(), suspects.end(), [](const SuspectLabel& a, const SuspectLabel& b) {
    return a.first_frame != b.first_frame ? a.first_frame < b.first_frame : a.marker < b.marker;
  });
  return suspects;
}

std::vector<SuspectLabel> FindMislabelledMarkers(const Skeleton& skeleton,
                                                 const MarkerTrajectories& markers,
                                                 const MislabelCheckOptions& options) {
  MislabelFinder finder(skeleton, markers.labels, options);
  finder.Add(markers);
  return finder.Result();
}

std::string FormatSuspectLabels(const std::vector<SuspectLabel>& suspects, int first_frame,
                                const std::string& file) {
  std::ostringstream out;
  for (const SuspectLabel& s : suspects) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "warning: %s: %s looks mislabelled in frames %d-%d (its distance to a marker of "
                  "its segment is off by up to %.0f mm)\n",
                  file.c_str(), s.marker.c_str(), first_frame + s.first_frame,
                  first_frame + s.last_frame, s.max_error_m * 1000.0);
    out << line;
  }
  return out.str();
}

}  // namespace hamilton
