// Fill methods in the marker x time picture (report/fill_status.h).
#include "report/fill_status.h"

#include <algorithm>
#include <map>
#include <string>

namespace hamilton::report {

namespace {

// method_of[frame * markers + marker]: index into methods, -1 when no run covers the sample.
std::vector<int> MethodPerSample(const MarkerTrajectories& markers,
                                 const std::vector<FillRecord>& fills,
                                 std::vector<std::string>* methods) {
  std::vector<int> method_of(static_cast<size_t>(markers.num_frames) * markers.num_markers(), -1);
  std::map<std::string, int> marker_index;
  for (int m = 0; m < markers.num_markers(); ++m) marker_index.emplace(markers.labels[m], m);
  for (const FillRecord& fill : fills) {
    const auto marker = marker_index.find(fill.marker);
    if (marker == marker_index.end()) continue;
    auto method = std::find(methods->begin(), methods->end(), fill.method);
    if (method == methods->end()) method = methods->insert(methods->end(), fill.method);
    const int k = static_cast<int>(method - methods->begin());
    const int last = std::min(fill.last_frame, markers.num_frames - 1);
    for (int f = std::max(0, fill.first_frame); f <= last; ++f)
      method_of[markers.Index(f, marker->second)] = k;
  }
  return method_of;
}

}  // namespace

void AddFillMethods(const MarkerTrajectories& markers, const std::vector<FillRecord>& fills,
                    StatusGrid* grid) {
  const std::vector<int> method_of = MethodPerSample(markers, fills, &grid->fill_methods);
  const int methods = static_cast<int>(grid->fill_methods.size());
  std::vector<int> counts(methods);
  for (int m = 0; m < markers.num_markers(); ++m) {
    for (int bin = 0; bin < grid->bins; ++bin) {
      uint8_t& code = grid->codes[static_cast<size_t>(m) * grid->bins + bin];
      if (code != kStatusFilled) continue;
      std::fill(counts.begin(), counts.end(), 0);
      const int begin = bin * grid->frames_per_bin;
      const int end = std::min(markers.num_frames, begin + grid->frames_per_bin);
      for (int f = begin; f < end; ++f) {
        const size_t i = markers.Index(f, m);
        if (markers.residuals[i] == 0.0f && method_of[i] >= 0) ++counts[method_of[i]];
      }
      const auto best = std::max_element(counts.begin(), counts.end());
      if (best != counts.end() && *best > 0)
        code = static_cast<uint8_t>(kStatusFilledBy + (best - counts.begin()));
    }
  }
}

}  // namespace hamilton::report
