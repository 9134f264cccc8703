#pragma once
// Several subjects in one take (docs/two_subjects.md): every subject's markers carry Vicon's
// subject prefix in the labelled output ("S1:LASI", "S2:LASI"), and the subjects' skeletons can be
// joined into one skeleton whose markers are the output's columns, so that the code written for one
// marker set (swap repair, label confidence, the columns of markers.c3d) serves them all.

#include <string>
#include <vector>

#include "core/skeleton.h"
#include "core/trajectories.h"

namespace hamilton {

// A subject's skeleton and the prefix of its labels (without the ':'; empty: no prefix).
struct PrefixedSkeleton {
  std::string prefix;
  Skeleton skeleton;
};

// "PREFIX:NAME", or NAME when the prefix is empty.
std::string PrefixedLabel(const std::string& prefix, const std::string& name);

// True when `label` is "PREFIX:..." (with an empty prefix: any label without a ':').
bool HasSubjectPrefix(const std::string& label, const std::string& prefix);

// One skeleton holding every subject: a root segment "world" at the origin (no markers), each
// subject's segments after it with their names prefixed, each subject's root a child of "world" at
// its rest position. Markers come subject after subject in each skeleton's order, named
// PrefixedLabel(prefix, name). At rest every segment frame stays parallel to the world, so marker
// rest positions (and the distances within a segment) are each subject's own. One subject with an
// empty prefix is returned as it is. Throws std::invalid_argument for an empty list, a prefix
// given twice or a prefix holding ':'.
Skeleton CombineSkeletons(const std::vector<PrefixedSkeleton>& subjects);

// The columns of `trajectories` labelled "PREFIX:...", the prefix kept in their labels
// (SelectMarkers).
MarkerTrajectories SelectSubject(const MarkerTrajectories& trajectories, const std::string& prefix);

// SelectSubject with the prefix taken off the labels ("S1:LASI" -> "LASI"): the subject's columns
// named as its own skeleton names its markers.
MarkerTrajectories SelectSubjectUnprefixed(const MarkerTrajectories& trajectories,
                                           const std::string& prefix);

}  // namespace hamilton
