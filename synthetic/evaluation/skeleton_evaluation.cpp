#include <algorithm>
#include <cmath>

#include "synthetic/evaluation/evaluation.h"

namespace hamilton {

SkeletonEvaluation EvaluateSkeleton(const Skeleton& calibrated, const Skeleton& truth) {
  SkeletonEvaluation e;
  double length_squared = 0.0, offset_squared = 0.0;
  for (const Segment& t : truth.segments) {
    const std::optional<int> c = calibrated.FindSegment(t.name);
    if (t.parent < 0 || !c || calibrated.segments[*c].parent < 0) continue;
    if (calibrated.segments[calibrated.segments[*c].parent].name != truth.segments[t.parent].name)
      continue;
    const double error_mm =
        1e3 * (calibrated.segments[*c].offset_in_parent.norm() - t.offset_in_parent.norm());
    e.segment_names.push_back(t.name);
    e.segment_errors_mm.push_back(error_mm);
    length_squared += error_mm * error_mm;
    e.segment_length_max_mm = std::max(e.segment_length_max_mm, std::abs(error_mm));
    ++e.segments;
  }
  for (const MarkerAttachment& t : truth.markers) {
    const std::optional<int> c = calibrated.FindMarker(t.name);
    if (!c) continue;
    const MarkerAttachment& m = calibrated.markers[*c];
    if (calibrated.segments[m.segment].name != truth.segments[t.segment].name) continue;
    const double error_mm = 1e3 * (m.offset_in_segment - t.offset_in_segment).norm();
    offset_squared += error_mm * error_mm;
    e.marker_offset_max_mm = std::max(e.marker_offset_max_mm, error_mm);
    ++e.markers;
  }
  if (e.segments > 0) e.segment_length_rms_mm = std::sqrt(length_squared / e.segments);
  if (e.markers > 0) e.marker_offset_rms_mm = std::sqrt(offset_squared / e.markers);
  return e;
}

}  // namespace hamilton
