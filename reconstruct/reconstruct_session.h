#pragma once
// The reconstruction stage as one call: 2D centroids of every camera -> undistortion ->
// correspondence and triangulation per frame -> tracking -> labelling against the marker set (or
// linking into unlabelled trajectories) -> smoothing -> optional gap filling -> MarkerTrajectories,
// and for a session folder results/markers.c3d, results/markers.trc and results/fills.csv. See
// docs/reconstruction.md.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/centroids.h"
#include "core/io/labels_csv.h"
#include "core/rig.h"
#include "core/skeleton.h"
#include "core/subjects.h"
#include "core/trajectories.h"
#include "reconstruct/blobs/image_centroids.h"
#include "reconstruct/bump_check.h"
#include "reconstruct/capture_reflections.h"
#include "reconstruct/correspondence.h"
#include "reconstruct/gap_fill.h"
#include "reconstruct/ghost_filter.h"
#include "reconstruct/labelling.h"
#include "reconstruct/predicted_matching.h"
#include "reconstruct/smoothing.h"
#include "reconstruct/subject_labelling.h"
#include "reconstruct/swap_repair.h"
#include "reconstruct/track_linking.h"
#include "reconstruct/track_rays.h"
#include "reconstruct/tracking.h"

namespace hamilton {

struct ReconstructOptions {
  CaptureReflectionOptions reflections;  // static reflections masked before correspondence
  CorrespondenceOptions correspondence;
  // Prediction-driven correspondence (reconstruct/predicted_matching.h), the full matcher for
  // what no prediction explains; enabled = false: the full matcher on every frame.
  PredictedMatchingOptions predicted_matching;
  GhostFilterOptions ghosts;  // after correspondence, frame by frame
  TrackingOptions tracking;
  TrackRayOptions track_rays;  // rays to start and to continue a track
  LabellingOptions labelling;
  SwapRepairOptions swaps;      // with a marker set, before smoothing
  TrackLinkingOptions linking;  // without a marker set
  SmoothingOptions smoothing;   // before gap filling
  GapFillOptions gap_fill;
  // Labelled output keeps only labelled tracks; when false, unlabelled tracks are written too
  // (after the labelled markers, as "U001", ...).
  bool drop_unlabelled = true;
  int num_threads = 0;  // correspondence threads; 0: all hardware threads
  // The image front-end of ReconstructSession: cameras recorded as images (capture/<camera>/
  // NNNNNN.png) without a centroid file get their blobs detected into capture/<camera>.csv first.
  ImageCentroidOptions images;
  // Cameras that moved during the take (reconstruct/bump_check.h): found, re-solved, and every
  // frame reconstructed with the pose valid in it. On by default (enabled = false: off).
  BumpCheckOptions bump_check;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

// One frame's triangulated points: what ReconstructSummary's point means average.
struct FramePointCounts {
  int points = 0;
  int views = 0;             // summed over the points
  double residual_px = 0.0;  // their RMS reprojection errors summed, pixels
  int samples = 0;           // points that ended in an output marker
};

struct ReconstructSummary {
  int frames = 0;
  int cameras = 0;
  long centroids = 0;
  std::vector<long> camera_centroids;  // per rig camera
  double points_per_frame = 0.0;       // triangulated points per frame (mean)
  double mean_views_per_point = 0.0;
  double mean_residual_px = 0.0;  // mean RMS reprojection error of the points, pixels
  CaptureReflectionSummary reflections;
  // Points kept from predictions and found by the full matcher (whole take, before the
  // bumped-camera check's rounds); all zero with predicted matching off.
  PredictedMatchingSummary predicted_matching;
  long ghost_points = 0;              // points dropped as ghosts (reconstruct/ghost_filter.h)
  std::vector<int> ghosts_per_frame;  // ghost points dropped in each frame of the take
  TrackRaySummary track_rays;
  int tracks = 0;  // tracks made by the tracker
  int labelled_tracks = 0;
  // Per frame (frame_points) and per track (the first frames of the tracker's tracks and of the
  // labelled ones): what the counts above add up, so that a windowed run counts each frame and
  // each track once (reconstruct/windowed_reconstruct.h).
  std::vector<FramePointCounts> frame_points;
  std::vector<int> track_first_frames, labelled_track_first_frames;
  double labelled_share = 0.0;  // share of triangulated points that ended in an output marker
  int markers = 0;              // output trajectories
  double coverage = 0.0;        // share of output samples that hold a position
  GapFillSummary gap_fill;
  LabellingSummary labelling;
  // Several subjects (reconstruct/subject_labelling.h): each one's labelling and the contested
  // tracks; `labelling` above is then the first subject's.
  SubjectLabellingSummary subject_labelling;
  int swaps_repaired = 0;
  std::vector<int> swap_repair_frames;  // each repair's first frame (swaps_repaired of them)
  std::vector<LabelRecord> labels;      // labelled stretches with their confidence (labels.csv)
  // With a marker set and drop_unlabelled: the tracks (of min_track_frames or more) no label took,
  // one per column U001, ..., smoothed as the output (results/unlabelled.c3d, for the relabelling
  // from the solved skeleton, reconstruct/model_labelling.h).
  MarkerTrajectories unlabelled;
  bool labelled = false;  // a marker set labelled the output
  double seconds = 0.0;   // wall time of the reconstruction (reading and writing excluded)
  double frames_per_second = 0.0;
  std::filesystem::path c3d_path, trc_path;  // written files (ReconstructSession)
  std::filesystem::path fills_path;          // results/fills.csv (ReconstructSession)
  std::filesystem::path labels_path;         // results/labels.csv (ReconstructSession)
  ImageCentroidSummary images;  // blob detection of ReconstructSession (no cameras: none ran)
  BumpCheckSummary bump_check;  // cameras found to move (ran = false: the check was off)
  std::filesystem::path rig_changes_path;  // results/rig_changes.toml (ReconstructSession)
  std::filesystem::path figures_path;      // results/reconstruction.toml (ReconstructSession)
};

// Called from the calling thread with the stage name and the fraction of it done (0..1).
using ReconstructProgress = std::function<void(const std::string& stage, double fraction)>;

// Reconstructs a take. centroids[c] belongs to rig.cameras[c]; every camera needs the same number
// of frames. skeleton may be null (unlabelled output). Camera mask bit c stands for rig camera c.
MarkerTrajectories Reconstruct(const Rig& rig, const std::vector<CameraCentroids>& centroids,
                               double rate_hz, const Skeleton* skeleton,
                               const ReconstructOptions& options = {},
                               ReconstructSummary* summary = nullptr,
                               const ReconstructProgress& progress = {});

// The same with several subjects in the take (docs/two_subjects.md): each labels its own markers
// (reconstruct/subject_labelling.h), the output's columns are CombineSkeletons(subjects)'s markers
// (labels "PREFIX:NAME") and swap repair and label confidence see them all. No subject: unlabelled
// output; one subject with an empty prefix: exactly the overload above.
MarkerTrajectories Reconstruct(const Rig& rig, const std::vector<CameraCentroids>& centroids,
                               double rate_hz, const std::vector<PrefixedSkeleton>& subjects,
                               const ReconstructOptions& options = {},
                               ReconstructSummary* summary = nullptr,
                               const ReconstructProgress& progress = {});

// Reads DIR/session.toml, DIR/rig.toml, DIR/capture/<camera>.csv and, when present,
// DIR/skeleton.toml; writes DIR/results/markers.c3d, DIR/results/markers.trc,
// DIR/results/fills.csv (the gaps filled, none when filling is off), DIR/results/labels.csv (the
// labelled stretches, none without a marker set) and, with the bumped-camera check on,
// DIR/results/rig_changes.toml (no [[change]] when no camera moved; with the check off a stale one
// is removed) and DIR/results/reconstruction.toml (the summary's figures). rig.toml is never
// changed; with a marker set, DIR/results/unlabelled.c3d holds the unlabelled tracks (none: no
// file). Cameras come in session.toml's order (camera mask bit c is session camera c). With
// session.toml [[subject]] tables, each subject's skeleton file (SessionSubject::skeleton) that
// exists labels its own markers (subjects without one stay unlabelled) and DIR/skeleton.toml is
// not read. Throws InputError for bad input.
ReconstructSummary ReconstructSession(const std::filesystem::path& dir,
                                      const ReconstructOptions& options = {},
                                      const ReconstructProgress& progress = {});

}  // namespace hamilton
