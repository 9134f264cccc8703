#pragma once
// Labelling of a take with several subjects in the volume (docs/two_subjects.md): every subject's
// calibrated skeleton labels the tracks on its own (reconstruct/labelling.h, any pose or T-pose,
// the other subject's points being strays to it), then the claims are joined:
//   - a track claimed by one subject takes that subject's label;
//   - a track claimed by two or more goes to the claim that fits best: the RMS, over the track's
//     frames, of the differences between its distances to the markers of the claimed label's
//     segment (as the claiming subject labelled them) and the skeleton's rest distances; a claim
//     with no segment mate seen cannot be measured and loses to one that can; when none can, the
//     track goes to the claiming subject whose other markers (as decided so far) lie nearest to it
//     (mean over its frames), and stays unlabelled when no claiming subject has any in view;
//   - a track claimed by none stays unlabelled;
//   - a subject that lost tracks labels the take again without them (so that a subject that took
//     another's body for its own, two bodies of nearly the same proportions, looks for its own),
//     and the claims are joined again; at most as many rounds as subjects.
// Labels index the markers of CombineSkeletons(subjects) (core/subjects.h): subject after subject.

#include <vector>

#include "core/subjects.h"
#include "reconstruct/correspondence.h"
#include "reconstruct/labelling.h"
#include "reconstruct/tracking.h"

namespace hamilton {

struct SubjectLabellingSummary {
  std::vector<LabellingSummary> subjects;  // LabelTracks' summary per subject, in their order
  int contested_tracks = 0;                // tracks claimed by more than one subject
  int unresolved_tracks = 0;               // of them, left unlabelled (no claim measurable)
  int relabelled = 0;  // rounds in which subjects that lost tracks labelled again without them
};

// The label of every track (index into the combined skeleton's markers, or -1). kAuto's
// auto_min_share applies to each subject's share of the points (options.auto_min_share times the
// subject's markers over all subjects' markers). Subjects are labelled on up to num_threads
// threads (0: core/parallel.h's default). Throws std::invalid_argument for unusable options or no
// subject.
std::vector<int> LabelSubjectTracks(const std::vector<PrefixedSkeleton>& subjects,
                                    const std::vector<std::vector<FramePoint>>& frames,
                                    const std::vector<Track>& tracks, double rate_hz,
                                    const LabellingOptions& options, int num_threads = 0,
                                    SubjectLabellingSummary* summary = nullptr);

}  // namespace hamilton
