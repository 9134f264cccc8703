#include "synthetic/synthetic_session.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/rig_changes_toml.h"
#include "core/io/subject_io.h"
#include "core/io/text_io.h"
#include "core/io/trc.h"
#include "core/subjects.h"
#include "synthetic/bvh_motion.h"
#include "synthetic/capture_artifacts.h"
#include "synthetic/humanoid_measurements.h"
#include "synthetic/random.h"

namespace hamilton {

namespace fs = std::filesystem;

BoardConfig SyntheticSessionOptions::DefaultSyntheticBoard() {
  BoardConfig board;
  board.type = BoardType::kCharuco;
  board.cols = 8;
  board.rows = 6;
  board.square_m = 0.10;
  board.marker_m = 0.075;
  board.dictionary = "DICT_6X6_250";
  return board;
}

int SyntheticSessionOptions::NumFrames() const {
  return static_cast<int>(std::lround(duration_s * rate_hz));
}

std::string SyntheticSessionOptions::Check() const {
  if (name.empty()) return "name must not be empty";
  if (!(rate_hz > 0.0 && rate_hz <= 10000.0)) return "rate_hz must be in (0, 10000]";
  if (!(duration_s > 0.0) || NumFrames() < 1) return "duration_s must give at least one frame";
  if (!(bvh_start_s >= 0.0)) return "bvh_start_s must not be negative";
  if (!(motion_start_s >= 0.0 && motion_start_s <= 3600.0))
    return "motion_start_s must be in [0, 3600]";
  if (!board_take && !wand_take) return "the session needs a board take or a wand take";
  if (lframe_markers_m.size() < 3) return "lframe_markers_m needs at least three markers";
  if (lframe_frames < 1) return "lframe_frames must be at least 1";
  if (!(focal_guess_factor > 0.0)) return "focal_guess_factor must be positive";
  if (!(scale_spread >= 0.0 && scale_spread <= 0.3)) return "scale_spread must be in [0, 0.3]";
  if (!(limb_spread >= 0.0 && limb_spread <= 0.15)) return "limb_spread must be in [0, 0.15]";
  if (model.empty()) return "model must name the subject's model";
  if (subjects < 1 || subjects > 4) return "subjects must be in [1, 4]";
  if (subjects > 1 && !(static_take.duration_s > 0.0 && humanoid.medial_markers))
    return "several subjects need a static take each (static_take.duration_s > 0, medial markers)";
  if (functional_take.enabled &&
      !(subjects == 1 && static_take.duration_s > 0.0 && humanoid.medial_markers))
    return "a functional take needs one subject with a static take (and the medial markers)";
  if (functional_take.enabled && functional_take.take == static_take.take)
    return "the functional take's folder must differ from the static take's";
  for (const SegmentOcclusion& o : segment_occlusions)
    if (const std::string problem = o.Check(); !problem.empty())
      return "segment occlusion of '" + o.segment + "': " + problem;
  for (const auto& [what, problem] : {std::pair<const char*, std::string>{"rig", rig.Check()},
                                      {"humanoid", humanoid.Check()},
                                      {"walk", walk.Check()},
                                      {"board", board.Check()},
                                      {"calibration", calibration.Check()},
                                      {"capture", capture.Check()},
                                      {"wand", wand.Check()},
                                      {"static_take", static_take.Check()},
                                      {"functional_take", functional_take.Check()}})
    if (!problem.empty()) return std::string(what) + ": " + problem;
  return "";
}

std::vector<std::pair<std::string, std::string>> SyntheticPresets() {
  return {
      {"tiny",
       "6 cameras, 120 Hz, 1 s (120 frames), 45 markers on 22 segments, T-pose then walking; "
       "calibration take of 80 frames; for unit and end-to-end tests"},
      {"small",
       "8 cameras, 240 Hz, 2 s (480 frames), 45 markers on 22 segments, T-pose then walking with "
       "arm swing; calibration take of 240 frames; the demo"},
      {"hard",
       "small's rig for 6 s (1440 frames) of a fast gait (1.3 strides/s of 1.6 m, arm swing "
       "30 deg) after the T-pose, with 3 static reflections per camera (in 90 % of frames), 1 "
       "spurious blob per camera and frame, overlapping blobs merged as a detector does, and 4 "
       "long occlusions (a marker seen by one camera only for 0.25-1 s)"},
  };
}

void ApplyHardConditions(SyntheticSessionOptions* options) {
  CaptureOptions& capture = options->capture;
  capture.reflections_per_camera = 3;
  capture.reflection_presence = 0.9;
  capture.ghosts_per_frame = 1.0;
  capture.merge_overlapping = true;
  capture.long_occlusions = 4;
  capture.long_occlusion_min_frames = static_cast<int>(std::lround(0.25 * options->rate_hz));
  capture.long_occlusion_max_frames = static_cast<int>(std::lround(1.0 * options->rate_hz));
  WalkOptions& walk = options->walk;
  walk.stride_hz = 1.3;
  walk.stride_length_m = 1.6;
  walk.arm_swing_deg = 30.0;
}

SyntheticSessionOptions SyntheticPreset(const std::string& name) {
  SyntheticSessionOptions options;
  options.name = name;
  if (name == "tiny") {
    options.rate_hz = 120.0;
    options.duration_s = 1.0;
    options.rig.num_cameras = 6;
    options.rig.azimuth_offset_deg = 30.0;
    options.calibration.num_frames = 80;
    options.calibration.frames_per_key = 4;
    options.calibration.floor_frames = 12;  // 0.1 s of the board on the floor
    options.wand.num_frames = 600;          // 5 s at 120 Hz
    options.wand.frames_per_key = 20;
    return options;
  }
  if (name == "small") {
    options.rate_hz = 240.0;
    options.duration_s = 2.0;
    options.rig.num_cameras = 8;
    options.calibration.num_frames = 240;
    options.calibration.frames_per_key = 6;
    options.calibration.floor_frames = 24;  // 0.1 s of the board on the floor
    options.wand.num_frames = 2400;         // 20 s at 120 Hz
    return options;
  }
  if (name == "hard") {
    options = SyntheticPreset("small");
    options.name = name;
    options.duration_s = 6.0;
    ApplyHardConditions(&options);
    return options;
  }
  std::string list;
  for (const auto& [preset, description] : SyntheticPresets())
    list += (list.empty() ? "" : ", ") + preset;
  throw InputError("", "--preset", "unknown preset '" + name + "' (presets: " + list + ")");
}

namespace {

// Subject k's body (k = 0: the body of a single-subject session of the same seed).
Humanoid MakeSubjectBody(const SyntheticSessionOptions& options, int k) {
  HumanoidOptions humanoid_options = options.humanoid;
  if (options.bvh_path.empty()) humanoid_options.root_xy = WalkStartXy(options.walk);
  if (options.vary_subject) {
    const std::string stream =
        k == 0 ? "subject_proportions" : "subject_proportions_" + std::to_string(k + 1);
    Rng rng = Rng::Stream(options.seed, stream);
    humanoid_options.scale *= rng.Uniform(1.0 - options.scale_spread, 1.0 + options.scale_spread);
    humanoid_options.arm_factor = rng.Uniform(1.0 - options.limb_spread, 1.0 + options.limb_spread);
    humanoid_options.leg_factor = rng.Uniform(1.0 - options.limb_spread, 1.0 + options.limb_spread);
  }
  return MakeHumanoid(humanoid_options);
}

// The motion of `humanoid` from the take's start (the procedural walk or the BVH file), turned by
// yaw_rad about the vertical through the volume centre, one pose per capture frame; the
// humanoid's rest position set to the first pose's.
std::vector<SkeletonPose> MakeSubjectMotion(const SyntheticSessionOptions& options, double yaw_rad,
                                            Humanoid* humanoid) {
  const int skipped_frames =
      static_cast<int>(std::lround(options.motion_start_s * options.rate_hz));
  const int motion_frames = options.NumFrames() + skipped_frames;
  std::vector<SkeletonPose> poses;
  if (options.bvh_path.empty()) {
    poses = GenerateWalk(*humanoid, options.walk, options.rate_hz, motion_frames);
  } else {
    BvhMotionOptions bvh;
    bvh.tpose_s = options.walk.tpose_s;
    bvh.blend_s = options.walk.blend_s;
    bvh.volume_center_xy = options.walk.path_center_xy;
    bvh.start_s = options.bvh_start_s;
    poses = MotionFromBvhFile(options.bvh_path, *humanoid, bvh, options.rate_hz, motion_frames);
  }
  poses.erase(poses.begin(), poses.begin() + skipped_frames);
  if (yaw_rad != 0.0) {
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
    const Eigen::Vector3d center(options.walk.path_center_xy.x(), options.walk.path_center_xy.y(),
                                 0.0);
    for (SkeletonPose& pose : poses) {
      pose.root_translation = center + turn * (pose.root_translation - center);
      pose.rotations[0] = turn * pose.rotations[0];
    }
  }
  // The T-pose frames are the rest pose: the root's rest position is where the motion starts (or,
  // for a take started in motion, the root's position in its first frame).
  humanoid->skeleton.segments[0].offset_in_parent = poses.front().root_translation;
  return poses;
}

std::string SubjectName(int k) { return "S" + std::to_string(k + 1); }

// Subjects 2, ... of options.subjects: body, motion, static take (the subject alone, its own
// noise) and measurements.
std::vector<SyntheticSession::Subject> MakeMoreSubjects(const SyntheticSessionOptions& options,
                                                        const Rig& rig, bool has_static) {
  std::vector<SyntheticSession::Subject> subjects;
  for (int k = 1; k < options.subjects; ++k) {
    SyntheticSession::Subject s;
    s.name = SubjectName(k);
    s.humanoid = MakeSubjectBody(options, k);
    s.poses = MakeSubjectMotion(options, 2.0 * M_PI * k / options.subjects, &s.humanoid);
    if (has_static) {
      s.static_poses = StaticPoses(s.humanoid.skeleton, options.static_take, options.rate_hz);
      s.static_take = GenerateCaptureTake(rig, s.humanoid, s.static_poses, options.capture,
                                          options.seed ^ (0x5354415449435eedull + k));
      s.subject = HumanoidMeasurements(s.humanoid, 2.0 * options.capture.marker_radius_m);
    }
    subjects.push_back(std::move(s));
  }
  return subjects;
}

// session.toml's [[subject]] tables, one per subject (S1 first).
std::vector<SessionSubject> SessionSubjects(const SyntheticSessionOptions& options) {
  std::vector<SessionSubject> subjects;
  for (int k = 0; k < options.subjects; ++k) {
    const std::string name = SubjectName(k);
    subjects.push_back({.model = options.model,
                        .static_take = "static_" + name,
                        .name = name,
                        .prefix = name,
                        .skeleton = "skeleton_" + name + ".toml",
                        .measurements = "subject_" + name + ".toml"});
  }
  return subjects;
}

// Every subject's markers in every frame, the marker set's columns (subject after subject).
std::vector<Eigen::Vector3d> TakeMarkerPositions(const SyntheticSession& session, int frame) {
  std::vector<Eigen::Vector3d> positions =
      MarkerPositions(session.humanoid.skeleton, session.poses[frame]);
  for (const SyntheticSession::Subject& s : session.more_subjects) {
    const std::vector<Eigen::Vector3d> more = MarkerPositions(s.humanoid.skeleton, s.poses[frame]);
    positions.insert(positions.end(), more.begin(), more.end());
  }
  return positions;
}

}  // namespace

SyntheticSession GenerateSyntheticSession(const SyntheticSessionOptions& options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "SyntheticSessionOptions: " + problem);
  SyntheticSession session;
  session.options = options;
  const int num_frames = options.NumFrames();
  // The motion is generated from its start; the take keeps its last num_frames frames.
  session.rig = GenerateSyntheticRig(options.rig, options.seed);
  session.humanoid = MakeSubjectBody(options, 0);
  session.poses = MakeSubjectMotion(options, 0.0, &session.humanoid);

  if (options.board_take) {
    session.calibration =
        GenerateBoardTake(session.rig, options.board, options.calibration, options.seed);
    session.floor =
        GenerateFloorView(session.rig, options.board, options.calibration, options.seed);
  }
  if (options.wand_take) {
    session.wand = GenerateWandTake(session.rig, options.wand, options.seed);
    session.lframe =
        GenerateLFrameTake(session.rig, options.lframe_markers_m, options.lframe_frames,
                           session.wand.reflections, options.wand.blobs, options.seed);
  }
  const bool has_static = options.static_take.duration_s > 0.0 && options.humanoid.medial_markers;
  session.more_subjects = MakeMoreSubjects(options, session.rig, has_static);
  std::vector<Performer> performers = {{&session.humanoid, &session.poses}};
  std::vector<PrefixedSkeleton> prefixed = {{"", session.humanoid.skeleton}};
  if (options.subjects > 1) prefixed.front().prefix = SubjectName(0);
  for (const SyntheticSession::Subject& s : session.more_subjects) {
    performers.push_back({&s.humanoid, &s.poses});
    prefixed.push_back({s.name, s.humanoid.skeleton});
  }
  session.marker_set = CombineSkeletons(prefixed);
  session.segment_blackouts = SegmentBlackouts(
      session.humanoid.skeleton, options.segment_occlusions, options.rate_hz, num_frames);
  CaptureOptions capture = options.capture;
  capture.blackouts.insert(capture.blackouts.end(), session.segment_blackouts.begin(),
                           session.segment_blackouts.end());
  session.capture = GenerateCaptureTake(session.rig, performers, capture, options.seed);
  if (has_static) {
    session.static_poses =
        StaticPoses(session.humanoid.skeleton, options.static_take, options.rate_hz);
    // Its own noise and occlusions: the seed mixed so that no stream repeats the capture's.
    session.static_take =
        GenerateCaptureTake(session.rig, session.humanoid, session.static_poses, options.capture,
                            options.seed ^ 0x5354415449435eedull);
    session.subject = HumanoidMeasurements(session.humanoid, 2.0 * options.capture.marker_radius_m);
  }
  if (options.functional_take.enabled) {
    session.functional_poses =
        FunctionalPoses(session.humanoid.skeleton, options.functional_take, options.rate_hz);
    session.functional_take =
        GenerateCaptureTake(session.rig, session.humanoid, session.functional_poses,
                            options.capture, options.seed ^ 0x46554e4354494f4eull);
  }

  SessionConfig& config = session.config;
  config.name = options.name;
  config.rate_hz = options.rate_hz;
  config.frames = num_frames;
  for (const Camera& camera : session.rig.cameras) config.cameras.push_back(camera.name);
  config.image_size = {options.rig.width, options.rig.height};
  if (options.board_take) config.board = options.board;
  if (has_static && options.subjects == 1)
    config.subject = SessionSubject{options.model, options.static_take.take};
  if (options.functional_take.enabled) config.subject->functional = {options.functional_take.take};
  if (has_static && options.subjects > 1) config.subjects = SessionSubjects(options);
  if (options.wand_take) {
    config.wand_markers_m = options.wand.markers_m;
    config.lframe_markers_m = options.lframe_markers_m;
    double focal_sum = 0.0;
    for (const Camera& camera : session.rig.cameras) focal_sum += camera.fx();
    config.focal_px = focal_sum / session.rig.cameras.size() * options.focal_guess_factor;
  }

  const Skeleton& skeleton = session.marker_set;
  MarkerTrajectories& markers = session.markers;
  markers.rate_hz = options.rate_hz;
  markers.first_frame = 0;
  for (const MarkerAttachment& m : skeleton.markers) markers.labels.push_back(m.name);
  markers.Resize(num_frames);
  for (int frame = 0; frame < num_frames; ++frame) {
    const std::vector<Eigen::Vector3d> positions = TakeMarkerPositions(session, frame);
    std::vector<uint8_t> mask(positions.size(), 0);
    for (size_t c = 0; c < session.capture.source.size() && c < 7; ++c)
      for (int source : session.capture.source[c][frame])
        if (source >= 0) mask[source] |= static_cast<uint8_t>(1u << c);
    for (size_t m = 0; m < positions.size(); ++m)
      markers.Set(frame, static_cast<int>(m), positions[m], 0.0f, mask[m]);
  }
  return session;
}

void WriteVisibilityCsv(const fs::path& path, const Skeleton& skeleton,
                        const CaptureTake& capture) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "frame,marker,cameras\n";
    for (int frame = 0; frame < capture.num_frames; ++frame)
      for (int m = 0; m < capture.num_markers; ++m)
        out << frame << ',' << skeleton.markers[m].name << ','
            << capture.cameras_seeing[static_cast<size_t>(frame) * capture.num_markers + m] << '\n';
  });
}

void WriteTrueBumps(const fs::path& path, const Rig& rig, const std::vector<CameraBump>& bumps) {
  std::string header =
      "truth: the cameras bumped during the capture (hamilton synth --bump), each turned about\n"
      "its own x axis through its centre; the pose after each bump in rig.toml's convention.";
  for (const CameraBump& bump : bumps) {
    char line[200];
    std::snprintf(line, sizeof(line), "\n%s turned %.6g deg from frame %d",
                  rig.cameras.at(bump.camera).name.c_str(), bump.degrees, bump.from_frame);
    header += line;
    if (bump.focal_percent == 0.0) continue;
    std::snprintf(line, sizeof(line), ", focal length %+.6g %%", bump.focal_percent);
    header += line;
  }
  WriteRigChangesToml(path, TrueRigChanges(rig, bumps), header);
}

namespace {

using Note = std::function<void(const fs::path&)>;

// One subject's files: with a static take (static_take names its folder) its measurements and the
// take's centroids (also in an image session: its images are not rendered); in `truth` its
// skeleton.toml, joints.csv and (with a static take) static_joints.csv.
void WriteSubjectFiles(const SyntheticSession::Subject& subject, const Rig& rig,
                       const SessionPaths& paths, const fs::path& measurements,
                       const std::string& static_take, const fs::path& truth, const Note& note) {
  if (!static_take.empty()) {
    WriteSubjectToml(measurements, subject.subject,
                     "the synthetic subject's measurements (synthetic/humanoid_measurements.h)");
    note(measurements);
    for (size_t c = 0; c < rig.cameras.size(); ++c) {
      const fs::path path = paths.static_csv(static_take, rig.cameras[c].name);
      WriteCentroidCsv(path, subject.static_take.centroids[c]);
      note(path);
    }
  }
  fs::create_directories(truth);
  WriteSkeletonToml(truth / "skeleton.toml", subject.humanoid.skeleton);
  note(truth / "skeleton.toml");
  JointsTake joints;
  for (const Segment& s : subject.humanoid.skeleton.segments) joints.segments.push_back(s.name);
  joints.poses = subject.poses;
  WriteJointsCsv(truth / "joints.csv", joints);
  note(truth / "joints.csv");
  if (!static_take.empty()) {
    joints.poses = subject.static_poses;
    WriteJointsCsv(truth / "static_joints.csv", joints);
    note(truth / "static_joints.csv");
  }
}

// Every subject's files: one subject as ever (subject.toml, [subject].static, truth/), several as
// [[subject]] names them (truth/<name>/).
void WriteSubjectsFiles(const SyntheticSession& session, const SessionPaths& paths,
                        const Note& note) {
  const SyntheticSession::Subject first{
      "S1",           session.humanoid, session.poses, session.static_poses, session.static_take,
      session.subject};
  const SessionConfig& config = session.config;
  if (config.subjects.empty()) {
    WriteSubjectFiles(first, session.rig, paths, paths.subject_toml(),
                      config.subject ? config.subject->static_take : "", paths.truth(), note);
    return;
  }
  for (size_t k = 0; k < config.subjects.size(); ++k) {
    const SessionSubject& s = config.subjects[k];
    WriteSubjectFiles(k == 0 ? first : session.more_subjects.at(k - 1), session.rig, paths,
                      paths.subject_measurements(s), s.static_take, paths.truth() / s.name, note);
  }
}

// The functional take's centroids (also in an image session, as the static take's) and its true
// poses, truth/functional_joints.csv.
void WriteFunctionalTake(const SyntheticSession& session, const SessionPaths& paths,
                         const Note& note) {
  for (size_t c = 0; c < session.rig.cameras.size(); ++c) {
    const fs::path path =
        paths.static_csv(session.options.functional_take.take, session.rig.cameras[c].name);
    WriteCentroidCsv(path, session.functional_take.centroids[c]);
    note(path);
  }
  JointsTake joints;
  for (const Segment& s : session.humanoid.skeleton.segments) joints.segments.push_back(s.name);
  joints.poses = session.functional_poses;
  WriteJointsCsv(paths.truth() / "functional_joints.csv", joints);
  note(paths.truth() / "functional_joints.csv");
}

}  // namespace

SyntheticWriteSummary WriteSyntheticSession(const SyntheticSession& session, const fs::path& dir,
                                            const SyntheticWriteOptions& options) {
  const SessionPaths paths(dir);
  fs::create_directories(dir);
  std::vector<fs::path> written;
  auto note = [&](const fs::path& path) { written.push_back(path); };

  WriteSessionToml(paths.session_toml(), session.config);
  note(paths.session_toml());
  WriteSubjectsFiles(session, paths, note);
  if (session.options.functional_take.enabled) WriteFunctionalTake(session, paths, note);

  SyntheticWriteSummary summary;
  for (size_t c = 0; c < session.rig.cameras.size(); ++c) {
    const std::string& name = session.rig.cameras[c].name;
    if (!options.camera_files) continue;
    if (session.options.board_take) {
      WriteCornersCsv(paths.calibration_corners(name), session.calibration.corners[c]);
      note(paths.calibration_corners(name));
      for (const auto& frame : session.calibration.corners[c].frames)
        summary.corners += frame.size();
      if (!session.floor.corners[c].frames.front().empty()) {
        WriteCornersCsv(paths.floor_corners(name), session.floor.corners[c]);
        note(paths.floor_corners(name));
        ++summary.floor_cameras;
      }
    }
    if (session.options.wand_take) {
      WriteCentroidCsv(paths.wand_csv(name), session.wand.centroids[c]);
      note(paths.wand_csv(name));
      WriteCentroidCsv(paths.lframe_csv(name), session.lframe[c]);
      note(paths.lframe_csv(name));
      for (const auto& frame : session.wand.centroids[c].frames)
        summary.wand_centroids += frame.size();
    }
    WriteCentroidCsv(paths.capture_csv(name), session.capture.centroids[c]);
    note(paths.capture_csv(name));
  }
  summary.centroids = session.capture.NumCentroids();

  const fs::path truth = paths.truth();
  WriteRigToml(truth / "rig.toml", session.rig);
  note(truth / "rig.toml");
  WriteTrc(truth / "markers.trc", session.markers);
  note(truth / "markers.trc");
  WriteVisibilityCsv(truth / "visibility.csv", session.marker_set, session.capture);
  note(truth / "visibility.csv");
  for (size_t c = 0; c < session.rig.cameras.size(); ++c) {
    const fs::path kinds = truth / "centroid_kinds" / (session.rig.cameras[c].name + ".csv");
    fs::create_directories(kinds.parent_path());
    WriteCentroidKindsCsv(kinds, session.marker_set, session.capture.source[c]);
    note(kinds);
  }
  WriteTrueBumps(truth / "bumps.toml", session.rig, session.options.capture.bumps);
  note(truth / "bumps.toml");
  if (!session.segment_blackouts.empty()) {
    WriteSegmentOcclusionsCsv(truth / "segment_occlusions.csv", session.marker_set,
                              session.segment_blackouts);
    note(truth / "segment_occlusions.csv");
  }

  summary.files = written.size();
  for (const fs::path& path : written) summary.bytes += fs::file_size(path);
  return summary;
}

}  // namespace hamilton
