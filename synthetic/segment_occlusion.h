#pragma once
// Whole-segment occlusions of the capture take (`hamilton synth --segment-occlusion
// SEGMENT:TIME:SECONDS`): every marker of one segment (a foot, a forearm) hidden from every camera
// at once for a while, as when a limb passes behind a body or a prop. A returning marker then has
// no segment mate in view to predict it from: the case for labelling from the skeleton's pose
// (docs/model_labelling.md). The truth, truth/segment_occlusions.csv, says which markers were
// hidden over which frames; estimators never read it.

#include <filesystem>
#include <string>
#include <vector>

#include "core/skeleton.h"
#include "synthetic/capture_artifacts.h"

namespace hamilton {

struct SegmentOcclusion {
  std::string segment;      // a segment name of the (first) subject's skeleton
  double time_s = 0.0;      // start, seconds from the capture's start
  double duration_s = 1.0;  // seconds
  // Empty when usable, else what is wrong.
  std::string Check() const;
};

// Parses SEGMENT:TIME:SECONDS (e.g. foot_l:0.8:1.0). Throws InputError (place
// "--segment-occlusion TEXT") for a malformed text, a negative time or a duration not in (0, 10] s.
SegmentOcclusion ParseSegmentOcclusion(const std::string& text);

// One blackout per marker of each occlusion's segment: hidden from every camera (camera -1) over
// the frames [ceil(time_s * rate_hz), ceil((time_s + duration_s) * rate_hz)) clipped to the take.
// Throws std::invalid_argument for an unknown segment, a segment without markers or an occlusion
// that starts past the take's end.
std::vector<LongOcclusion> SegmentBlackouts(const Skeleton& skeleton,
                                            const std::vector<SegmentOcclusion>& occlusions,
                                            double rate_hz, int num_frames);

// truth/segment_occlusions.csv: header `segment,marker,first_frame,last_frame` (frames inclusive,
// from 0), one row per hidden marker. Written atomically.
void WriteSegmentOcclusionsCsv(const std::filesystem::path& path, const Skeleton& skeleton,
                               const std::vector<LongOcclusion>& blackouts);

}  // namespace hamilton
