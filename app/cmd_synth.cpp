// `hamilton synth`: writes a synthetic session folder with exact ground truth (synthetic/).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "app/commands.h"
#include "core/error.h"
#include "synthetic/humanoid.h"
#include "synthetic/long_take.h"
#include "synthetic/render/board_render.h"
#include "synthetic/render/capture_render.h"
#include "synthetic/render/wand_render.h"
#include "synthetic/synthetic_session.h"

namespace hamilton::app {

namespace {

struct SynthFlags {
  std::string preset = "small";
  std::string out;
  uint64_t seed = 1;
  std::string motion;
  double motion_start_s = 0.0;
  double start_s = 0.0;  // seconds of the motion before the take starts
  bool images = false;
  bool capture_video = false;
  // Overrides of the preset (0: the preset's).
  int cameras = 0;
  double duration_s = 0.0;
  int calibration_frames = 0;
  std::string calibration = "board";
  int wand_frames = 0;
  // Capture conditions (-1 / empty: the preset's).
  int reflections = -1;
  double ghosts = -1.0;
  std::string merge;
  int long_occlusions = -1;
  bool fast_gait = false;
  std::vector<std::string> bumps;               // --bump CAMERA:TIME:DEGREES[:FOCAL_PERCENT]
  std::vector<std::string> segment_occlusions;  // --segment-occlusion SEGMENT:TIME:SECONDS
  // The wand of the wand take (0: the preset's three-marker wand).
  int wand_markers = 0;
  // Two subjects (docs/two_subjects.md).
  int subjects = 1;
  bool long_take = false;   // --long: the capture take written a chunk at a time
  bool functional = false;  // --functional: a range-of-motion take of the hips and knees
};

// The capture-condition flags over the preset's options.
void ApplyConditionFlags(const SynthFlags& flags, SyntheticSessionOptions* options) {
  CaptureOptions& capture = options->capture;
  if (flags.reflections >= 0) capture.reflections_per_camera = flags.reflections;
  if (flags.ghosts >= 0.0) capture.ghosts_per_frame = flags.ghosts;
  if (flags.long_occlusions >= 0) capture.long_occlusions = flags.long_occlusions;
  if (flags.merge == "overlap") capture.merge_overlapping = true;
  if (flags.merge == "near") capture.merge_overlapping = false;
  if (flags.merge == "none") {
    capture.merge_overlapping = false;
    capture.merge_distance_px = 0.0;
  }
  if (flags.fast_gait) {
    const CaptureOptions kept = options->capture;
    ApplyHardConditions(options);
    options->capture = kept;
  }
}

// --segment-occlusion SEGMENT:TIME:SECONDS (synthetic/segment_occlusion.h); an unknown segment is
// named here, as bad input, with the segments there are.
void AddSegmentOcclusions(const std::vector<std::string>& texts, SyntheticSessionOptions* options) {
  const Skeleton skeleton = MakeHumanoid(options->humanoid).skeleton;
  for (const std::string& text : texts) {
    SegmentOcclusion occlusion = ParseSegmentOcclusion(text);
    if (!skeleton.FindSegment(occlusion.segment)) {
      std::string names;
      for (const Segment& s : skeleton.segments)
        if (std::any_of(skeleton.markers.begin(), skeleton.markers.end(),
                        [&](const MarkerAttachment& m) {
                          return skeleton.segments[m.segment].name == s.name;
                        }))
          names += (names.empty() ? "" : ", ") + s.name;
      throw InputError("", "--segment-occlusion " + text,
                       "no segment '" + occlusion.segment + "' with markers (" + names + ")");
    }
    CheckInput(occlusion.time_s * options->rate_hz < options->NumFrames(), "",
               "--segment-occlusion " + text, "TIME is past the end of the capture");
    options->segment_occlusions.push_back(occlusion);
  }
}

std::string PresetHelp() {
  std::string text = "Presets:\n";
  for (const auto& [name, description] : SyntheticPresets())
    text += "  " + name + ": " + description + "\n";
  text +=
      "Every preset: 1280x1024 cameras on a 4 m ring at 2-3 m height aimed at (0, 0, 1) m, "
      "f 1100-1250 px, 5-coefficient distortion; ChArUco board 8x6 squares of 0.10 m "
      "(markers 0.075 m, DICT_6X6_250), corner noise 0.1 px; Plug-in Gait markers (+ medial knee, "
      "medial malleolus, 5th metatarsal) of 14 mm; centroid noise 0.2 px; markers hidden by the "
      "body and, for 5 % of frames in runs of ~20 frames, by other occluders; blobs closer than "
      "2 px merged. The motion starts with 0.25 s of T-pose and blends into walking over 0.5 s; "
      "--start S starts the take S seconds into the motion (--start 1 starts mid-stride, with "
      "no T-pose).\n"
      "Wand take (--calibration wand|both): a straight wand with markers at 0, 0.12, 0.50 m "
      "waved through the volume (tiny 600 frames, small 2400), 7.5 mm markers, centroid noise "
      "0.2 px, 2 % of markers lost, overlapping blobs merged, 3 static reflections per camera "
      "(in 90 % of frames), 0.3 spurious blobs per frame; an L-frame of 4 markers at the origin "
      "seen for 600 frames; [intrinsics] focal_px 7.5 % above the rig's mean focal length.\n"
      "The subject's size (0.9-1.1 x) and arm and leg proportions (0.95-1.05 x) vary with the "
      "seed; a static take of 1 s in the T-pose (static/<cam>.csv centroids, also with --images) "
      "calibrates it (`hamilton run`; model `humanoid`, subject.toml with the lab's "
      "measurements).\n"
      "Writes session.toml (with [subject]), subject.toml, calibration/<cam>.corners.csv, "
      "calibration/floor/<cam>.corners.csv, capture/<cam>.csv, static/<cam>.csv and "
      "truth/{rig.toml,skeleton.toml,markers.trc,joints.csv,visibility.csv,static_joints.csv,"
      "centroid_kinds/<cam>.csv,bumps.toml}; no skeleton.toml: the true skeleton stays in truth/. "
      "centroid_kinds says for every capture centroid whether it is a marker, a ghost (spurious "
      "blob), a reflection or a merge.\n"
      "Capture conditions (--reflections, --ghosts, --merge, --long-occlusions, --fast-gait) "
      "override the preset's: tiny and small have none of them (blobs closer than 2 px merged); "
      "hard has them all. See docs/hard_conditions.md.";
  return text;
}

// --images: the cameras deliver pixels. Capture frames and the calibration takes (moving board and
// floor view; wand and L-frame, synthetic/render/wand_render.h) are rendered as PNG (with
// --capture-video the capture take as one lossless FFV1 video per camera, capture/<cam>.mkv); the
// centroid and corner files are left for the pipeline to detect.
void RenderImages(const SyntheticSession& session, const std::filesystem::path& out,
                  bool capture_video) {
  RenderProgress progress;
  if (ShowProgress())
    progress = [](double fraction) { ProgressLine("rendering %3.0f %%", 100.0 * fraction); };
  ImageWriteSummary calibration;
  if (session.options.board_take) calibration = WriteCalibrationImages(session, out, {}, progress);
  if (session.options.wand_take) {
    const ImageWriteSummary wand = WriteWandImages(session, out, {}, progress);
    calibration.files += wand.files;
    calibration.bytes += wand.bytes;
    calibration.seconds += wand.seconds;
  }
  const ImageWriteSummary capture = capture_video
                                        ? WriteCaptureVideos(session, out, {}, {}, progress)
                                        : WriteCaptureImages(session, out, {}, progress);
  ClearProgressLine();
  std::printf("  images: calibration %zu files (%.1f MB), capture %zu %s (%.1f MB), %.1f s\n",
              calibration.files, calibration.bytes / 1e6, capture.files,
              capture_video ? "FFV1 videos" : "files", capture.bytes / 1e6,
              calibration.seconds + capture.seconds);
}

// `--long`: the capture take written a minute at a time (synthetic/long_take.h).
void RunLongSynth(const SynthFlags& flags, const SyntheticSessionOptions& options) {
  CheckInput(!flags.images && flags.motion.empty() && flags.start_s == 0.0 && flags.bumps.empty() &&
                 flags.segment_occlusions.empty(),
             "", "--long",
             "a long take is written as centroids of the procedural walk from its start (no "
             "--images, --motion, --start or --bump)");
  const auto start = std::chrono::steady_clock::now();
  const LongTakeSummary written = WriteLongSyntheticSession(options, flags.out);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("synthetic session '%s' (preset %s, seed %llu, long take) in %s\n",
              options.name.c_str(), flags.preset.c_str(),
              static_cast<unsigned long long>(options.seed), flags.out.c_str());
  std::printf("  capture %d frames at %.0f Hz in %d chunks: %zu centroids, %.1f MB of CSV\n",
              written.frames, options.rate_hz, written.chunks, written.centroids,
              written.capture_bytes / 1e6);
  std::printf("  truth/: rig, skeleton and bumps only (no per-frame truth for a long take)\n");
  std::printf("  written in %.2f s\n", seconds);
}

void RunSynth(const SynthFlags& flags) {
  SyntheticSessionOptions options = SyntheticPreset(flags.preset);
  options.seed = flags.seed;
  if (flags.cameras > 0) options.rig.num_cameras = flags.cameras;
  if (flags.duration_s > 0.0) options.duration_s = flags.duration_s;
  if (flags.calibration_frames > 0) options.calibration.num_frames = flags.calibration_frames;
  if (flags.wand_frames > 0) options.wand.num_frames = flags.wand_frames;
  if (flags.wand_markers > 0) options.wand.markers_m = StandardWandMarkers(flags.wand_markers);
  ApplyConditionFlags(flags, &options);
  options.motion_start_s = flags.start_s;
  options.board_take = flags.calibration != "wand";
  options.wand_take = flags.calibration != "board";
  if (!flags.bumps.empty()) {
    const Rig rig = GenerateSyntheticRig(options.rig, options.seed);  // the cameras' names
    for (const std::string& text : flags.bumps)
      options.capture.bumps.push_back(
          ParseCameraBump(text, rig, options.rate_hz, options.NumFrames()));
  }
  AddSegmentOcclusions(flags.segment_occlusions, &options);
  // Subjects in the volume at once (docs/two_subjects.md).
  options.subjects = flags.subjects;
  options.functional_take.enabled = flags.functional;
  CheckInput(flags.subjects == 1 || !flags.images, "--subjects", "",
             "several subjects are written as centroid files only (no --images)");
  CheckOptions(options);
  if (!flags.motion.empty()) {
    CheckInput(std::filesystem::is_regular_file(flags.motion), flags.motion, "",
               "no such BVH file (--motion)");
    options.bvh_path = flags.motion;
    options.bvh_start_s = flags.motion_start_s;
  }
  const std::filesystem::path out(flags.out);
  CheckInput(!std::filesystem::exists(out) || std::filesystem::is_directory(out), flags.out, "",
             "--out exists and is not a folder");

  if (flags.long_take) {
    CheckInput(flags.subjects == 1, "--long", "", "a long take holds one subject (no --subjects)");
    CheckInput(!flags.functional, "--long", "", "a long take has no functional take");
    RunLongSynth(flags, options);
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  const SyntheticSession session = GenerateSyntheticSession(options);
  const auto generated = std::chrono::steady_clock::now();
  SyntheticWriteOptions write_options;
  write_options.camera_files = !flags.images;
  const SyntheticWriteSummary written = WriteSyntheticSession(session, out, write_options);
  if (flags.images) RenderImages(session, out, flags.capture_video);
  const auto done = std::chrono::steady_clock::now();
  const double generate_s = std::chrono::duration<double>(generated - start).count();
  const double write_s = std::chrono::duration<double>(done - generated).count();

  std::printf("synthetic session '%s' (preset %s, seed %llu%s%s) in %s\n", options.name.c_str(),
              flags.preset.c_str(), static_cast<unsigned long long>(options.seed),
              flags.motion.empty() ? "" : ", motion ", flags.motion.c_str(), flags.out.c_str());
  std::printf("  cameras %zu, capture %d frames at %.0f Hz, %zu markers on %zu segments\n",
              session.rig.cameras.size(), session.config.frames, session.config.rate_hz,
              session.humanoid.skeleton.markers.size(), session.humanoid.skeleton.segments.size());
  if (!session.more_subjects.empty())
    std::printf("  %d subjects, %zu markers in all (labels S1:..., S2:...), one static take each\n",
                options.subjects, session.marker_set.markers.size());
  std::printf("  centroids %s %zu; samples seen by >= 2 cameras %.1f %% (>= 3: %.1f %%)\n",
              flags.images ? "in the images" : "written", session.capture.NumCentroids(),
              100.0 * session.capture.ShareSeenBy(2), 100.0 * session.capture.ShareSeenBy(3));
  if (!flags.images && options.board_take)
    std::printf("  calibration take %d frames, %zu corners; floor board seen by %d cameras\n",
                options.calibration.num_frames, written.corners, written.floor_cameras);
  if (options.wand_take && flags.images)
    std::printf(
        "  wand take %d frames and L-frame %d frames as images; first focal guess %.1f px\n",
        options.wand.num_frames, WandRenderOptions{}.lframe_frames,
        session.config.focal_px.value_or(0.0));
  else if (options.wand_take)
    std::printf(
        "  wand take %d frames, %zu centroids; L-frame %d frames; first focal guess %.1f px\n",
        options.wand.num_frames, written.wand_centroids, options.lframe_frames,
        session.config.focal_px.value_or(0.0));
  if (options.functional_take.enabled)
    std::printf(
        "  functional take %zu frames (%.2f s): star-arcs, circumduction and knee flexion "
        "of each leg -> %s/<cam>.csv\n",
        session.functional_poses.size(), options.functional_take.DurationS(),
        options.functional_take.take.c_str());
  for (const CameraBump& bump : options.capture.bumps)
    std::printf("  %s bumped by %g deg (about its x axis)%s from frame %d: truth/bumps.toml\n",
                session.rig.cameras[bump.camera].name.c_str(), bump.degrees,
                bump.focal_percent != 0.0 ? ", its focal length changed" : "", bump.from_frame);
  std::printf("  %zu session files%s, %.1f MB, generated in %.2f s, written in %.2f s\n",
              written.files, flags.images ? " besides the images" : "", written.bytes / 1e6,
              generate_s, write_s);
}

}  // namespace

void RegisterSynth(CLI::App& app) {
  auto flags = std::make_shared<SynthFlags>();
  CLI::App* cmd = app.add_subcommand(
      "synth", "Write a synthetic session (centroids, board corners and exact ground truth)");
  cmd->footer(PresetHelp());
  cmd->add_option("--preset", flags->preset, "Preset: tiny, small or hard")->capture_default_str();
  cmd->add_option("--out", flags->out, "Session folder to write")->required();
  cmd->add_option("--seed", flags->seed, "Seed of every random choice")->capture_default_str();
  cmd->add_option("--motion", flags->motion,
                  "BVH file (CMU joint names, Y up) to drive the subject instead of the procedural "
                  "walk, after the T-pose");
  cmd->add_option("--motion-start", flags->motion_start_s,
                  "Seconds of the BVH file to skip (e.g. 4.2 for the walk of CMU 131_01)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--start", flags->start_s,
                  "Seconds of the motion before the capture take starts (0: in the T-pose; from\n"
                  "0.75, the end of the T-pose and its blend into walking, the take starts in\n"
                  "motion, e.g. 1 for mid-stride)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));
  cmd->add_option("--cameras", flags->cameras, "Cameras on the ring (default: the preset's)")
      ->check(CLI::Range(2, 64));
  cmd->add_option("--duration", flags->duration_s, "Seconds of capture (default: the preset's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--calibration-frames", flags->calibration_frames,
                  "Frames of the calibration take (default: the preset's)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--calibration", flags->calibration,
                  "Calibration takes: board (moving board + floor view), wand (wand take\n"
                  "calibration/wand/<cam>.csv + L-frame calibration/lframe/<cam>.csv, with\n"
                  "[wand], [lframe] and [intrinsics] focal_px in session.toml), or both")
      ->capture_default_str()
      ->check(CLI::IsMember({"board", "wand", "both"}));
  cmd->add_option("--wand-frames", flags->wand_frames,
                  "Frames of the wand take (default: the preset's)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--wand-markers", flags->wand_markers,
                  "Markers of the wand: 3 (default: 0, 0.12, 0.50 m), 2 (0, 0.50 m: the ends\n"
                  "look alike) or 1 (a single marker: the L-frame gives the scale)")
      ->check(CLI::Range(1, 3));
  cmd->add_option("--reflections", flags->reflections,
                  "Static reflections per camera in the capture take (default: the preset's)")
      ->check(CLI::Range(0, 100));
  cmd->add_option("--ghosts", flags->ghosts,
                  "Spurious blobs per camera and frame, Poisson mean (default: the preset's)")
      ->check(CLI::Range(0.0, 99.0));
  cmd->add_option("--merge", flags->merge,
                  "Blob merging: overlap (closer than the sum of the radii: one centroid at the\n"
                  "area-weighted centre), near (closer than 2 px: one at the mean), none")
      ->check(CLI::IsMember({"overlap", "near", "none"}));
  cmd->add_option("--long-occlusions", flags->long_occlusions,
                  "Markers hidden from all cameras but one for 0.25-1 s (default: the preset's)")
      ->check(CLI::Range(0, 10000));
  cmd->add_flag(
      "--fast-gait", flags->fast_gait,
      "The hard preset's fast procedural gait (1.3 strides/s of 1.6 m, arm swing 30 deg)");
  cmd->add_option(
         "--bump", flags->bumps,
         "CAMERA:TIME:DEGREES[:FOCAL_PERCENT] (repeatable): from TIME seconds on, the\n"
         "camera (name or number from 1) is turned by DEGREES about its own x axis through\n"
         "its centre, and its focal length changed by FOCAL_PERCENT (a lens knocked);\n"
         "the capture sees the bumped camera, rig.toml never does (truth/bumps.toml)")
      ->take_all();
  cmd->add_option("--segment-occlusion", flags->segment_occlusions,
                  "SEGMENT:TIME:SECONDS (repeatable): every marker of SEGMENT (of the first\n"
                  "subject, e.g. foot_l, forearm_r) hidden from every camera for SECONDS from\n"
                  "TIME on (truth/segment_occlusions.csv; docs/model_labelling.md)")
      ->take_all();
  cmd->add_option("--subjects", flags->subjects,
                  "Subjects in the volume at once: 2 puts a second performer (its own body and\n"
                  "static take) on the opposite side of the walk; labels S1:LASI, S2:LASI, ...,\n"
                  "session.toml [[subject]] tables (docs/two_subjects.md)")
      ->capture_default_str()
      ->check(CLI::Range(1, 4));
  cmd->add_flag("--functional", flags->functional,
                "also record a functional take (functional/<cam>.csv, named by session.toml\n"
                "[subject].functional): each hip through five 30-deg star-arcs and a 25-deg\n"
                "circumduction, each knee flexed to 70 deg twice; `hamilton run` then finds the\n"
                "hips and knees by SCoRE (docs/subject_calibration.md)");
  cmd->add_flag("--long", flags->long_take,
                "write the capture take a minute at a time without holding it (hour-long takes;\n"
                "truth/ then holds no per-frame truth; docs/streaming.md)");
  cmd->add_flag("--images", flags->images,
                "Render camera images (capture/<cam>/NNNNNN.png, calibration/<cam>/NNNNNN.png,\n"
                "calibration/floor/<cam>.png; with a wand take calibration/wand/<cam>/NNNNNN.png\n"
                "and 10 frames of calibration/lframe/<cam>/) instead of writing centroid and\n"
                "corner files");
  cmd->add_flag("--capture-video", flags->capture_video,
                "With --images: write the capture take as one lossless FFV1 video per camera\n"
                "(capture/<cam>.mkv) instead of PNG folders")
      ->needs("--images");
  cmd->callback([flags] { RunSynth(*flags); });
}

}  // namespace hamilton::app
