#pragma once
// The conditions of a hard capture take (`hamilton synth --preset hard`) beyond centroid noise and
// occlusion by the body: static reflections (fixed bright spots per camera), long occlusions (a
// marker hidden from all cameras but one for up to a second), and the truth file that says which
// centroid is a marker, a spurious blob (ghost), a reflection or a merge of several blobs.
// Estimators never read that file.

#include <filesystem>
#include <vector>

#include "core/centroids.h"
#include "core/rig.h"
#include "core/skeleton.h"
#include "synthetic/marker_blobs.h"
#include "synthetic/random.h"

namespace hamilton {

// One marker hidden from every camera but `camera` over frames first_frame..last_frame.
struct LongOcclusion {
  int marker = 0;
  int first_frame = 0;
  int last_frame = 0;  // inclusive
  int camera = 0;      // the one camera that still sees it (when nothing else hides it)
};

// `count` long occlusions of random markers, lengths uniform in [min_frames, max_frames] (clipped
// to the take), starting after the first quarter of the take (where the T-pose is), each kept
// visible to one random camera. Deterministic in `rng`.
std::vector<LongOcclusion> ScheduleLongOcclusions(int count, int min_frames, int max_frames,
                                                  int num_markers, int num_cameras, int num_frames,
                                                  Rng* rng);

// True when one of `occlusions` hides `marker` from `camera` in `frame`.
bool HiddenByLongOcclusion(const std::vector<LongOcclusion>& occlusions, int camera, int marker,
                           int frame);

// The static reflections of every camera of `rig`: per_camera fixed pixels uniform in each image,
// of radius_px. Deterministic in `seed`.
std::vector<std::vector<Centroid>> GenerateCaptureReflections(const Rig& rig, int per_camera,
                                                              double radius_px, uint64_t seed);

// Adds each reflection of one camera to one frame's blobs with probability `presence`, with
// source `source`.
void AddReflectionBlobs(const std::vector<Centroid>& reflections, double presence, int source,
                        Rng* rng, std::vector<ImageBlob>* blobs);

// truth/centroid_kinds/<camera>.csv: header `frame,index,kind,marker`, one row per centroid of
// capture/<camera>.csv in the same order (index: its row within the frame, from 0); kind `marker`
// (marker: its name), `ghost` (a spurious blob), `reflection` or `merged` (several blobs, markers
// or not, seen as one; marker empty). `sources[frame][row]` holds the marker index or the
// capture's negative kinds (synthetic/capture.h). Throws std::runtime_error on I/O failure.
void WriteCentroidKindsCsv(const std::filesystem::path& path, const Skeleton& skeleton,
                           const std::vector<std::vector<int>>& sources);

}  // namespace hamilton
