#pragma once
// The bumped-camera check of the reconstruction: a camera that moves during a take (knocked, or a
// mount that creeps) shows as a step in its leave-one-out reprojection residuals
// (reconstruct/leave_one_out.h) against the markers the other cameras triangulate. The check
// samples every `frame_stride`-th frame, takes each camera's per-frame median residual (a 2D
// vector, robust to the odd wrong match), finds steps in that series relative to the camera's own
// noise floor (reconstruct/step_detection.h), places each step at the exact frame from the
// frames around it, and re-solves the camera's pose after the step from the other cameras' points
// and its centroids of them (reconstruct/camera_resection.h, intrinsics fixed; with
// resolve_intrinsics its intrinsics too, reconstruct/intrinsics_resection.h).
//
// One call is one round: it re-solves the steps of the one camera whose step is the most
// significant (the others are not re-solved). A moved camera whose views the correspondence kept (a
// small move) drags the other cameras' leave-one-out points along and shows as a smaller step in
// their residuals too; once it is repaired and the frames reconstructed with the pose valid in each
// (RigAtFrame), the next round sees the others as they are. The caller repeats until a round finds
// nothing (reconstruct/reconstruct_session.cpp). A step that the re-solve cannot explain (a knock
// beyond the leave-one-out search radius) is tried again with the wide search
// (reconstruct/bump_search.h). See docs/bumped_cameras.md.

#include <optional>
#include <string>
#include <vector>

#include "core/centroids.h"
#include "core/io/rig_changes_toml.h"
#include "core/rig.h"
#include "reconstruct/bump_search.h"
#include "reconstruct/camera_resection.h"
#include "reconstruct/correspondence.h"
#include "reconstruct/intrinsics_resection.h"
#include "reconstruct/leave_one_out.h"
#include "reconstruct/step_detection.h"

namespace hamilton {

struct BumpCheckOptions {
  bool enabled = true;
  // Every n-th frame feeds the residual series; steps are then placed at the exact frame.
  int frame_stride = 4;
  int min_points = 4;  // a frame's median residual needs this many markers seen by the camera
  // Floor of a camera's noise floor (pixels), so that a series that happens to be very quiet does
  // not make every wobble significant.
  double min_sigma_px = 0.02;
  // After the first re-solve, the camera's centroids are matched again to the projections through
  // the new pose within this radius (pixels), and the pose solved once more.
  double rematch_radius_px = 1.5;
  // The re-solve uses every frame of the stretch after a step, up to this many (evenly spread).
  int max_solve_frames = 480;
  // A re-solved pose is taken when at least this share of the camera's leave-one-out markers
  // after the step find a centroid within rematch_radius_px of their projection through it (a
  // right pose matches nearly all; a move beyond the search radius, matched to the wrong
  // centroids, leaves a pose that matches few). Else the step is listed as unrepaired.
  double min_inlier_share = 0.6;
  // The residual series uses the points as found (LeaveOneOutOptions::retriangulate false, cheap);
  // the re-solve after a step triangulates them again without the camera (exact).
  LeaveOneOutOptions leave_one_out;
  StepDetectionOptions steps;
  ResectionOptions resection;
  // A step whose re-solve fails the inlier test is tried again with the wide search (a knock
  // beyond leave_one_out.search_radius_px; reconstruct/bump_search.h).
  WideSearchOptions wide_search;
  // The re-solve after a step refines the camera's intrinsics too (fx, fy, cx, cy; k1, k2 when
  // the data determine them: reconstruct/intrinsics_resection.h), for a lens knocked with the
  // camera (hamilton reconstruct --bump-intrinsics). False: the intrinsics stay rig.toml's.
  bool resolve_intrinsics = false;
  IntrinsicsResectionOptions intrinsics;
  int num_threads = 0;  // 0: all hardware threads
  int max_rounds = 8;   // rounds of check, repair and reconstruction (each repairs one camera)
  // A round that repairs a step of a camera leaves that camera's other steps of the round that no
  // pose explains to the next round, which measures the camera's residuals again through the
  // repaired pose; there a real one is found again (and listed as unrepaired if still
  // unexplained). After a knock beyond the search radius the round's series, measured through
  // the old pose, matched wrong centroids after the knock and shows spurious steps around it
  // (docs/bumped_cameras.md). False lists them as unrepaired at once.
  bool defer_beside_repair = true;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

// A camera found to move.
struct CameraChange {
  int camera = 0;          // rig camera index
  std::string name;        // its name
  int from_frame = 0;      // first frame with the new pose
  Rigid3d cam_from_world;  // the re-solved pose from from_frame on
  // The re-solved intrinsics from from_frame on (BumpCheckOptions::resolve_intrinsics); nullopt:
  // rig.toml's.
  std::optional<LensParameters> lens;
  IntrinsicsResectionSummary intrinsics;  // how they were solved (when lens is set)
  double focal_change_percent = 0.0;  // mean of fx and fy against the previous ones, when re-solved
  Eigen::Vector2d step_px = Eigen::Vector2d::Zero();  // residual level after minus before, pixels
  double z = 0.0;              // significance of the step (StepDetectionOptions::min_z)
  double turn_deg = 0.0;       // rotation between the previous pose and the new one, degrees
  double shift_mm = 0.0;       // movement of the camera centre, millimetres
  int points = 0;              // 2D-3D pairs of the final re-solve
  double rms_px = 0.0;         // their RMS reprojection error after it
  double inlier_share = 0.0;   // see BumpCheckOptions::min_inlier_share
  double image_move_px = 0.0;  // mean movement of the markers' images from the old pose, pixels
  // Found by the camera's leave-one-out matches vanishing (a move beyond the search radius, no
  // residual step to see) rather than by a step: step_px and z are 0.
  bool lost_views = false;
};

struct BumpCheckSummary {
  bool ran = false;
  int rounds = 0;
  int frames_sampled = 0;              // per round
  std::vector<double> noise_floor_px;  // per camera: |sigma| of its median residual series
  std::vector<CameraChange> changes;   // by from_frame
  // Steps found whose re-solve failed the inlier test (the camera moved beyond what the search
  // radius can match, or the step is no move): not in `changes`, the frames keep the old pose.
  std::vector<CameraChange> unrepaired;
  // Steps of the repaired camera that no pose explained, left to the next round
  // (BumpCheckOptions::defer_beside_repair).
  std::vector<CameraChange> deferred;
  double seconds = 0.0;  // the check, the repairs and the reconstruction of frames again
};

// The rig valid in `frame`: each camera with the pose of its last change at or before it, and that
// change's intrinsics (rig.toml's when the change has none).
Rig RigAtFrame(const Rig& rig, const std::vector<CameraChange>& changes, int frame);

// One round. `known` are the changes found in earlier rounds, `skip` cameras not to look at again
// (their steps were unrepaired); centroids[c] belongs to rig camera c; frames[f] are the
// correspondences of frame f found with RigAtFrame(rig, known, f). Returns the new changes and
// the unrepaired steps, all of one camera (none of either: nothing more moved). Throws
// std::invalid_argument for invalid options or sizes.
BumpCheckSummary CheckBumpedCameras(const Rig& rig, const std::vector<CameraChange>& known,
                                    const std::vector<int>& skip,
                                    const std::vector<CameraCentroids>& centroids,
                                    const std::vector<std::vector<FramePoint>>& frames,
                                    const BumpCheckOptions& options = {});

// The changes in rig_changes.toml's terms (camera names from `rig`).
std::vector<RigChange> ToRigChanges(const Rig& rig, const std::vector<CameraChange>& changes);

}  // namespace hamilton
