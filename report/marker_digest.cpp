#include "report/marker_digest.h"

#include <algorithm>
#include <bit>
#include <map>
#include <set>
#include <utility>

#include "report/charts.h"
#include "report/format.h"

namespace hamilton::report {

namespace {

constexpr char kResidualTitle[] = "Reconstruction residual per marker";
constexpr char kRaysTitle[] = "Rays per marker (cameras 1-7 of the C3D camera mask)";

}  // namespace

MarkerDigest::MarkerDigest(const std::vector<std::string>& labels, double rate_hz, int frames,
                           int chart_points, int status_bins,
                           const std::optional<std::vector<FillRecord>>& fills)
    : labels_(labels),
      frames_(frames),
      counts_(labels.size()),
      residuals_(kResidualTitle, "mm", rate_hz, frames, chart_points, labels),
      rays_(kRaysTitle, "cameras", rate_hz, frames, chart_points, labels) {
  grid_.markers = labels;
  grid_.rate_hz = rate_hz;
  grid_.frames_per_bin = FramesPerBin(frames, status_bins);
  grid_.bins = (frames + grid_.frames_per_bin - 1) / grid_.frames_per_bin;
  const size_t cells = static_cast<size_t>(grid_.bins) * labels.size();
  bin_missing_.assign(cells, 0);
  bin_filled_.assign(cells, 0);
  runs_.resize(labels.size());
  cursor_.assign(labels.size(), 0);
  if (!fills) return;
  // Methods in the order of their first run on a marker of the take.
  std::map<std::string, int> marker_index;
  for (size_t m = 0; m < labels.size(); ++m) marker_index.emplace(labels[m], static_cast<int>(m));
  for (const FillRecord& fill : *fills) {
    const auto marker = marker_index.find(fill.marker);
    if (marker == marker_index.end()) continue;
    auto& methods = grid_.fill_methods;
    auto method = std::find(methods.begin(), methods.end(), fill.method);
    if (method == methods.end()) method = methods.insert(methods.end(), fill.method);
    runs_[marker->second].push_back(
        {fill.first_frame, fill.last_frame, static_cast<int>(method - methods.begin())});
  }
  for (std::vector<Run>& runs : runs_) runs = Disjoint(runs);
  bin_method_.assign(cells * grid_.fill_methods.size(), 0);
}

std::vector<MarkerDigest::Run> MarkerDigest::Disjoint(const std::vector<Run>& runs) {
  // A sweep over the runs' ends: between two ends the covering run latest in the file wins.
  std::vector<std::pair<int, int>> ends;  // (frame, run + 1 where it starts, -(run + 1) after it)
  for (size_t i = 0; i < runs.size(); ++i) {
    ends.emplace_back(runs[i].first, static_cast<int>(i) + 1);
    ends.emplace_back(runs[i].last + 1, -(static_cast<int>(i) + 1));
  }
  std::sort(ends.begin(), ends.end());
  std::set<int> active;
  std::vector<Run> out;
  for (size_t e = 0; e < ends.size();) {
    const int frame = ends[e].first;
    for (; e < ends.size() && ends[e].first == frame; ++e) {
      if (ends[e].second > 0)
        active.insert(ends[e].second - 1);
      else
        active.erase(-ends[e].second - 1);
    }
    if (active.empty() || e == ends.size()) continue;
    const int method = runs[*active.rbegin()].method, last = ends[e].first - 1;
    if (!out.empty() && out.back().last == frame - 1 && out.back().method == method)
      out.back().last = last;
    else
      out.push_back({frame, last, method});
  }
  return out;
}

int MarkerDigest::MethodOf(int marker, int frame) {
  const std::vector<Run>& runs = runs_[marker];
  size_t& k = cursor_[marker];
  while (k < runs.size() && runs[k].last < frame) ++k;
  return k < runs.size() && runs[k].first <= frame ? runs[k].method : -1;
}

void MarkerDigest::Add(const MarkerTrajectories& chunk) {
  const int markers = static_cast<int>(labels_.size());
  const size_t methods = grid_.fill_methods.size();
  for (int f = 0; f < chunk.num_frames; ++f) {
    const int frame = frames_seen_ + f;
    const int bin = std::min(grid_.bins - 1, frame / grid_.frames_per_bin);
    for (int m = 0; m < markers; ++m) {
      const size_t i = chunk.Index(f, m);
      const float r = chunk.residuals[i];
      const size_t cell = static_cast<size_t>(m) * grid_.bins + bin;
      MarkerCounts& c = counts_[m];
      if (r < 0.0f) {
        ++bin_missing_[cell];
        ++c.missing;
        if (c.current++ == 0) ++c.runs;
        c.longest = std::max(c.longest, c.current);
        continue;
      }
      c.current = 0;
      if (r == 0.0f) {
        ++bin_filled_[cell];
        ++c.filled;
        if (methods)
          if (const int k = MethodOf(m, frame); k >= 0) ++bin_method_[cell * methods + k];
        continue;
      }
      if (!(r > 0.0f)) continue;  // a NaN residual: neither measured, missing nor filled
      c.residual_sum += r, ++c.measured;
      residuals_.Add(m, frame, 1000.0f * r);
      rays_.Add(m, frame, static_cast<float>(std::popcount(chunk.camera_masks[i])));
    }
  }
  frames_seen_ += chunk.num_frames;
}

StatusGrid MarkerDigest::Grid() const {
  StatusGrid grid = grid_;
  grid.codes.assign(bin_missing_.size(), kStatusMeasured);
  const size_t methods = grid.fill_methods.size();
  for (size_t cell = 0; cell < grid.codes.size(); ++cell) {
    const int bin = static_cast<int>(cell % std::max(1, grid.bins));
    const int begin = bin * grid.frames_per_bin;
    const int size = std::min(frames_, begin + grid.frames_per_bin) - begin;
    StatusCode code = kStatusMeasured;
    if (bin_missing_[cell] == size)
      code = kStatusGap;
    else if (bin_missing_[cell] > 0)
      code = kStatusPartGap;
    else if (bin_filled_[cell] > 0)
      code = kStatusFilled;
    grid.codes[cell] = code;
    if (code != kStatusFilled || methods == 0) continue;
    const auto first = bin_method_.begin() + static_cast<std::ptrdiff_t>(cell * methods);
    const auto best = std::max_element(first, first + static_cast<std::ptrdiff_t>(methods));
    if (*best > 0) grid.codes[cell] = static_cast<uint8_t>(kStatusFilledBy + (best - first));
  }
  return grid;
}

Table MarkerDigest::MarkersTable() const {
  Table table{
      "Markers",
      {"marker", "present (%)", "filled (%)", "gaps", "longest gap (frames)", "mean residual (mm)"},
      {}};
  const double n = std::max(1, frames_seen_);
  for (size_t m = 0; m < labels_.size(); ++m) {
    const MarkerCounts& c = counts_[m];
    table.rows.push_back({labels_[m], Format("%.1f", 100.0 * (n - c.missing) / n),
                          Format("%.1f", 100.0 * c.filled / n), std::to_string(c.runs),
                          std::to_string(c.longest),
                          c.measured ? Format("%.3f", 1000.0 * c.residual_sum / c.measured) : "-"});
  }
  return table;
}

}  // namespace hamilton::report
