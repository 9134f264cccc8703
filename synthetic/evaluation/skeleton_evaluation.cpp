#include <algorithm>
#include <cmath>

#include "synthetic/evaluation/evaluation.h"

namespace hamilton {

namespace {

// The rest-pose origin of `segment` relative to the mean offset of the markers its parent carries
// in both skeletons (parent frame, metres); nullopt when a skeleton lacks it or its parent has no
// such marker.
std::optional<Eigen::Vector3d> CentreFromParentMarkers(const Skeleton& skeleton,
                                                       const Skeleton& other,
                                                       const std::string& segment) {
  const std::optional<int> s = skeleton.FindSegment(segment);
  if (!s || skeleton.segments[*s].parent < 0) return std::nullopt;
  const int parent = skeleton.segments[*s].parent;
  const std::string& parent_name = skeleton.segments[parent].name;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const MarkerAttachment& m : skeleton.markers) {
    const std::optional<int> o = other.FindMarker(m.name);
    if (m.segment != parent || !o || other.segments[other.markers[*o].segment].name != parent_name)
      continue;
    sum += m.offset_in_segment;
    ++n;
  }
  if (n == 0) return std::nullopt;
  return skeleton.segments[*s].offset_in_parent - sum / n;
}

double CentreErrorMm(const Skeleton& calibrated, const Skeleton& truth,
                     const std::string& segment) {
  const std::optional<Eigen::Vector3d> c = CentreFromParentMarkers(calibrated, truth, segment);
  const std::optional<Eigen::Vector3d> t = CentreFromParentMarkers(truth, calibrated, segment);
  if (!c || !t) return kNoValue;
  return 1e3 * (*c - *t).norm();
}

}  // namespace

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
  for (int side = 0; side < 2; ++side) {
    e.hip_centre_error_mm[side] = CentreErrorMm(calibrated, truth, side ? "thigh_r" : "thigh_l");
    e.knee_centre_error_mm[side] = CentreErrorMm(calibrated, truth, side ? "shank_r" : "shank_l");
  }
  if (e.segments > 0) e.segment_length_rms_mm = std::sqrt(length_squared / e.segments);
  if (e.markers > 0) e.marker_offset_rms_mm = std::sqrt(offset_squared / e.markers);
  return e;
}

}  // namespace hamilton
