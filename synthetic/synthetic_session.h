#pragma once
// Whole synthetic sessions (the session folder of ../shared/DESIGN.md) with exact ground truth:
// a rig, a humanoid with Plug-in Gait markers, a motion (T-pose then procedural walking, or a BVH
// file), the calibration take (moving board and floor view) and the capture take (2D centroids).
// COLMAP's scene/synthetic.h is the model: options with checked defaults, a generator, a writer.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/board.h"
#include "core/rig.h"
#include "core/session.h"
#include "core/skeleton.h"
#include "core/subject.h"
#include "core/trajectories.h"
#include "synthetic/board_take.h"
#include "synthetic/capture.h"
#include "synthetic/functional_take.h"
#include "synthetic/humanoid.h"
#include "synthetic/motion.h"
#include "synthetic/rig_generator.h"
#include "synthetic/segment_occlusion.h"
#include "synthetic/static_take.h"
#include "synthetic/wand_take.h"

namespace hamilton {

struct SyntheticSessionOptions {
  std::string name = "synthetic";
  double rate_hz = 240.0;   // capture frame rate, Hz
  double duration_s = 2.0;  // length of the capture take, seconds (frames = round(duration * rate))
  uint64_t seed = 1;        // every random choice derives from it
  SyntheticRigOptions rig;
  HumanoidOptions humanoid;
  // The subject's proportions drawn from the seed, so that the truth is not the model's nominal
  // body: humanoid.scale times a factor in [1 - scale_spread, 1 + scale_spread], arm and leg
  // factors in [1 - limb_spread, 1 + limb_spread] (uniform).
  bool vary_subject = true;
  double scale_spread = 0.1;
  double limb_spread = 0.05;
  // The static trial (static/<camera>.csv) and the subject's model: session.toml [subject] names
  // them, and subject.toml holds the lab's measurements (synthetic/humanoid_measurements.h), when
  // the humanoid carries the medial markers its model needs and static.duration_s > 0.
  StaticTakeOptions static_take;
  // A functional (range-of-motion) take of the hips and knees beside the static take,
  // <functional_take.take>/<camera>.csv, named by session.toml [subject].functional, with its
  // true poses in truth/functional_joints.csv (functional_take.enabled; one subject only).
  FunctionalTakeOptions functional_take;
  std::string model = "humanoid";
  WalkOptions walk;
  // Subjects in the volume at once (docs/two_subjects.md): 1, or up to 4. Subject k (from 0) has
  // its own body (proportions drawn from the seed's stream "subject_proportions_<k+1>"; subject 0's
  // are those of a single-subject session), the same kind of motion generated for that body and
  // turned by k * 360 / subjects degrees about the vertical through walk.path_center_xy (two
  // subjects walk the circle on opposite sides), its own static take (static_S<k+1>/, the subject
  // alone in the volume) and subject_S<k+1>.toml; labels carry the prefix S<k+1>.
  int subjects = 1;
  // When set, the motion comes from this BVH file (CMU-style joint names, Y up; see
  // synthetic/bvh_motion.h) instead of the procedural walk, after walk.tpose_s of T-pose.
  std::filesystem::path bvh_path;
  double bvh_start_s = 0.0;  // seconds of the BVH file skipped at its start
  // Seconds of the motion (T-pose, blend, walk or BVH) before the capture take starts: 0 starts in
  // the T-pose; at walk.tpose_s + walk.blend_s (0.75 s) or more the take starts in motion, with no
  // T-pose at all (`hamilton synth --start S`).
  double motion_start_s = 0.0;
  BoardConfig board = DefaultSyntheticBoard();
  BoardTakeOptions calibration;
  CaptureOptions capture;
  // Whole-segment occlusions of the capture take (synthetic/segment_occlusion.h), segments of the
  // first subject, recorded in truth/segment_occlusions.csv. None by default.
  std::vector<SegmentOcclusion> segment_occlusions;
  // Which calibration takes the session holds: the moving board and its floor view, a wand take
  // and an L-frame on the floor, or both.
  bool board_take = true;
  bool wand_take = false;
  WandTakeOptions wand;  // its blob noise is the capture's centroid noise in the presets
  // The L-frame ([lframe] markers_m: it defines the world frame) and how long it lies still.
  std::vector<Eigen::Vector3d> lframe_markers_m = {
      {0.0, 0.0, 0.012}, {0.20, 0.0, 0.012}, {0.45, 0.0, 0.012}, {0.0, 0.30, 0.012}};
  // 5 s at 120 Hz: the L-frame markers' triangulation noise (a tenth of a millimetre) over its
  // 0.3-0.45 m arms tilts the world, and the cameras 4-5 m away with it: by ~2 mm after 60 frames,
  // under 1 mm after 600 (tiny, seed 7: 1.9 and 0.76 mm).
  int lframe_frames = 600;
  // [intrinsics] focal_px, the first guess of a wand calibration: the rig's mean focal length
  // times this.
  double focal_guess_factor = 1.075;

  static BoardConfig DefaultSyntheticBoard();
  int NumFrames() const;
  // Empty when valid, else what is wrong (the sub-options' Check included).
  std::string Check() const;
};

// Preset names and their one-line descriptions, for --help.
std::vector<std::pair<std::string, std::string>> SyntheticPresets();
// The options of a preset ("tiny", "small"). Throws InputError listing the presets for an unknown
// name.
SyntheticSessionOptions SyntheticPreset(const std::string& name);
// The capture conditions and fast gait of the `hard` preset, applied to any options (the long
// occlusions' lengths follow options->rate_hz).
void ApplyHardConditions(SyntheticSessionOptions* options);

struct SyntheticSession {
  SyntheticSessionOptions options;
  SessionConfig config;                        // session.toml
  Rig rig;                                     // the true rig (truth/rig.toml)
  Humanoid humanoid;                           // the true subject: truth/skeleton.toml
  std::vector<SkeletonPose> poses;             // the true motion, one pose per capture frame
  std::vector<SkeletonPose> static_poses;      // the static take's (truth/static_joints.csv)
  CaptureTake static_take;                     // static/<camera>.csv (empty without a static take)
  std::vector<SkeletonPose> functional_poses;  // truth/functional_joints.csv (when enabled)
  CaptureTake functional_take;                 // functional/<camera>.csv (likewise)
  SubjectMeasurements subject;                 // subject.toml (empty without a static take)
  MarkerTrajectories markers;                  // the true marker positions (truth/markers.trc)
  BoardTake calibration;                       // calibration/<camera>.corners.csv
  BoardTake floor;                             // calibration/floor/<camera>.corners.csv
  WandTake wand;                        // calibration/wand/<camera>.csv (when options.wand_take)
  std::vector<CameraCentroids> lframe;  // calibration/lframe/<camera>.csv (likewise)
  CaptureTake capture;                  // capture/<camera>.csv
  // The markers the segment occlusions hid (truth/segment_occlusions.csv).
  std::vector<LongOcclusion> segment_blackouts;
  // With options.subjects > 1: subjects 2, 3, ... (the fields above hold subject 1, "S1"); each as
  // the fields above (its static take in static_<name>/, measurements in subject_<name>.toml,
  // truth in truth/<name>/).
  struct Subject {
    std::string name;  // S2, ...
    Humanoid humanoid;
    std::vector<SkeletonPose> poses, static_poses;
    CaptureTake static_take;
    SubjectMeasurements subject;
  };
  std::vector<Subject> more_subjects;
  // The markers of the take as truth/markers.trc labels them: the humanoid's, or with several
  // subjects every subject's with its prefix (core/subjects.h CombineSkeletons).
  Skeleton marker_set;
};

// Throws std::invalid_argument for invalid options, InputError for an unreadable BVH file.
SyntheticSession GenerateSyntheticSession(const SyntheticSessionOptions& options);

struct SyntheticWriteSummary {
  size_t files = 0;
  uintmax_t bytes = 0;
  size_t centroids = 0;       // rows of capture/*.csv
  size_t corners = 0;         // rows of calibration/*.corners.csv
  int floor_cameras = 0;      // cameras with a floor view
  size_t wand_centroids = 0;  // rows of calibration/wand/*.csv
};

// Writes the session folder into `dir` (created; existing files of the same names are replaced):
// session.toml, calibration/<camera>.corners.csv, calibration/floor/<camera>.corners.csv (cameras
// that see the floor board), capture/<camera>.csv, with a static take static/<camera>.csv and
// subject.toml, and truth/{rig.toml, skeleton.toml, markers.trc, joints.csv, visibility.csv,
// static_joints.csv, bumps.toml, centroid_kinds/<camera>.csv (synthetic/capture_artifacts.h)}.
// Nothing from truth/ is written elsewhere: there is no skeleton.toml, which `hamilton run`
// calibrates from the static take (a test that means to give a stage the true skeleton copies
// truth/skeleton.toml itself). Throws std::runtime_error on I/O failure.
struct SyntheticWriteOptions {
  // Write what the cameras deliver as files: capture/<camera>.csv and the corner files. An image
  // session (`hamilton synth --images`) leaves them out, so that the pipeline starts from pixels.
  bool camera_files = true;
};
SyntheticWriteSummary WriteSyntheticSession(const SyntheticSession& session,
                                            const std::filesystem::path& dir,
                                            const SyntheticWriteOptions& options = {});

// truth/visibility.csv: header `frame,marker,cameras`, one row per frame and marker: how many
// cameras hold that marker's centroid (after occlusion, merging and dropout).
void WriteVisibilityCsv(const std::filesystem::path& path, const Skeleton& skeleton,
                        const CaptureTake& capture);

// truth/bumps.toml: the cameras bumped during the capture (CaptureOptions::bumps) in
// rig_changes.toml's layout (core/io/rig_changes_toml.h), the pose after each bump; no [[change]]
// when none was bumped.
void WriteTrueBumps(const std::filesystem::path& path, const Rig& rig,
                    const std::vector<CameraBump>& bumps);

}  // namespace hamilton
