#include "core/subjects.h"

#include <set>

#include "core/error.h"

namespace hamilton {

std::string PrefixedLabel(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + ":" + name;
}

bool HasSubjectPrefix(const std::string& label, const std::string& prefix) {
  if (prefix.empty()) return label.find(':') == std::string::npos;
  return label.size() > prefix.size() && label.compare(0, prefix.size(), prefix) == 0 &&
         label[prefix.size()] == ':';
}

Skeleton CombineSkeletons(const std::vector<PrefixedSkeleton>& subjects) {
  CheckArgument(!subjects.empty(), "CombineSkeletons: no subject");
  if (subjects.size() == 1 && subjects.front().prefix.empty()) return subjects.front().skeleton;
  std::set<std::string> prefixes;
  for (const PrefixedSkeleton& s : subjects) {
    CheckArgument(s.prefix.find(':') == std::string::npos,
                  "CombineSkeletons: prefix '" + s.prefix + "' holds a ':'");
    CheckArgument(prefixes.insert(s.prefix).second,
                  "CombineSkeletons: prefix '" + s.prefix + "' given twice");
  }
  Skeleton combined;
  combined.name = "subjects";
  combined.segments.push_back({"world", -1, Eigen::Vector3d::Zero()});
  for (const PrefixedSkeleton& s : subjects) {
    const int first = static_cast<int>(combined.segments.size());
    for (const Segment& segment : s.skeleton.segments)
      combined.segments.push_back({PrefixedLabel(s.prefix, segment.name),
                                   segment.parent < 0 ? 0 : first + segment.parent,
                                   segment.offset_in_parent});
    for (MarkerAttachment marker : s.skeleton.markers) {
      marker.name = PrefixedLabel(s.prefix, marker.name);
      marker.segment += first;
      combined.markers.push_back(marker);
    }
  }
  return combined;
}

MarkerTrajectories SelectSubject(const MarkerTrajectories& trajectories,
                                 const std::string& prefix) {
  std::vector<int> keep;
  for (int m = 0; m < trajectories.num_markers(); ++m)
    if (HasSubjectPrefix(trajectories.labels[m], prefix)) keep.push_back(m);
  return SelectMarkers(trajectories, keep);
}

MarkerTrajectories SelectSubjectUnprefixed(const MarkerTrajectories& trajectories,
                                           const std::string& prefix) {
  MarkerTrajectories own = SelectSubject(trajectories, prefix);
  if (!prefix.empty())
    for (std::string& label : own.labels) label = label.substr(prefix.size() + 1);
  return own;
}

}  // namespace hamilton
