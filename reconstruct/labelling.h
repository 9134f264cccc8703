#pragma once
// Labelling of tracks against a skeleton's marker set.
//
// 1. The first labels, in one of two ways (LabellingOptions::start):
//    Any pose (reconstruct/labelling_any_pose.h): the skeleton's segment constellations, joints
//    and kinematic chain label the points of the fullest early frame, whatever the pose.
//    T-pose: the take starts in the skeleton's rest pose (a T-pose), anywhere on the floor and
//    facing any direction. The rest-pose marker template is fitted to the points of an early frame
//    by a rigid transform: yaw hypotheses about Z, each refined by ICP with optimal one-to-one
//    (Hungarian) matching; the lowest cost wins and its matches label the tracks.
// 2. Through the take: when a marker's track has ended, a new unlabelled track takes the label
//    back if it lies where the marker should be. The prediction moves the marker's last seen
//    position with the markers that were seen both then and now, preferring markers on its own
//    segment (rigid: a Kabsch fit of three or more), then neighbouring segments, then a
//    translation. A track takes a label only within a gate and only when no other label or track
//    comes close (ambiguities wait for a later frame: the label then applies to the whole track).
// Tracks that fit no label (ghosts, strays) stay unlabelled.

#include <string>
#include <vector>

#include "core/skeleton.h"
#include "reconstruct/correspondence.h"
#include "reconstruct/labelling_any_pose.h"
#include "reconstruct/tracking.h"

namespace hamilton {

struct LabellingOptions {
  // How the first labels are found. kAuto: in any pose, falling back to the T-pose template when
  // the any-pose labelling matches fewer than auto_min_share of the frame's points.
  enum class Start { kAuto, kAnyPose, kTPose };
  Start start = Start::kAuto;
  double auto_min_share = 0.5;
  AnyPoseOptions any_pose;
  int tpose_search_frames = 10;  // the first labels come from the fullest of the first frames
  int yaw_hypotheses = 24;       // starting yaws about Z, evenly spaced
  int icp_iterations = 20;
  double tpose_gate_m = 0.06;  // a template marker matches a point within this
  // Relabelling: a track within this of a lost marker's prediction may take its label; the gate
  // grows by relabel_gate_growth_mps for every second since the marker was last seen, up to
  // relabel_max_gate_m.
  double relabel_gate_m = 0.025;
  double relabel_gate_growth_mps = 0.5;
  double relabel_max_gate_m = 0.08;
  // With markers of the label's segment in view, the candidate's distances to them must match the
  // segment's rigid distances (measured in the T-pose) within this (RMS, metres).
  double rigid_distance_gate_m = 0.015;
  // A match must beat every alternative (another label for the track, another track for the
  // label) by this factor and by ambiguity_margin_m, or it waits.
  double ambiguity_factor = 2.0;
  double ambiguity_margin_m = 0.005;
  int min_track_frames = 3;          // shorter tracks are not labelled (ghosts are short)
  double min_rigid_spread_m = 0.01;  // reference markers spread less than this: no rotation fit
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct LabellingSummary {
  int tpose_frame = -1;        // the frame of the first labels (T-pose fit or any pose)
  int tpose_matched = 0;       // template markers matched in the T-pose
  double tpose_rms_m = 0.0;    // RMS distance of the matched template markers
  double tpose_yaw_rad = 0.0;  // the subject's heading
  bool any_pose = false;       // the first labels came from the any-pose labelling
  AnyPoseFit any_pose_fit;     // its result (when it ran)
  int first_points = 0;        // points (of tracks long enough) in the first labelled frame
  int labelled_tracks = 0;
  int unlabelled_tracks = 0;
};

// The label of every track: an index into skeleton.markers, or -1. frames[f] are the points the
// tracks refer to; rate_hz converts gate growth to frames.
std::vector<int> LabelTracks(const Skeleton& skeleton,
                             const std::vector<std::vector<FramePoint>>& frames,
                             const std::vector<Track>& tracks, double rate_hz,
                             const LabellingOptions& options = {},
                             LabellingSummary* summary = nullptr);

}  // namespace hamilton
