#include "calib/wand/calibrate_wand.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "calib/pose_averaging.h"
#include "calib/wand/short_wand.h"
#include "calib/wand/wand_bundle_adjustment.h"
#include "calib/wand/wand_statistics.h"
#include "core/error.h"

namespace hamilton {

namespace {

// Median of the Rayleigh distribution over sigma: the median pixel error of isotropic Gaussian
// noise.
constexpr double kRayleighMedian = 1.1774100225154747;  // sqrt(2 ln 2)

void Report(const WandCalibrationOptions& options, const std::string& stage, int done, int total) {
  if (options.progress) options.progress(stage, done, total);
}

std::string FileOf(const WandCalibrationInput& input) {
  return input.wand_file.empty() ? "camera " + input.name : input.wand_file;
}

// The frames in which the wand was identified, after the reflections are masked; a one- or
// two-marker wand as calib/wand/short_wand.h finds it.
std::map<int, std::vector<Eigen::Vector2d>> IdentifyInTake(
    const CameraCentroids& take, const ReflectionMask& mask, const std::vector<double>& markers_m,
    const WandIdentificationOptions& options) {
  const int num_markers = static_cast<int>(markers_m.size());
  const std::vector<double> fractions =
      num_markers >= 3 ? WandFractions(markers_m) : std::vector<double>();
  std::map<int, std::vector<Eigen::Vector2d>> sightings;
  for (size_t f = 0; f < take.frames.size(); ++f) {
    const std::vector<Centroid> blobs = mask.Apply(take.frames[f]);
    std::optional<std::vector<Eigen::Vector2d>> wand =
        num_markers >= 3 ? IdentifyWand(blobs, fractions, options)
                         : IdentifyShortWand(blobs, num_markers, options);
    if (wand) sightings.emplace(static_cast<int>(f), std::move(*wand));
  }
  return sightings;
}

// First wand poses for the frames seen by two or more active cameras (their frames in
// `wand_frames`), and their observations.
void FirstWands(const std::vector<bool>& active, const WandSightings& sightings,
                const std::vector<double>& markers_m, double max_length_error, int num_frames,
                WandAdjustmentState* state, std::vector<int>* wand_frames,
                std::vector<WandObservation>* observations) {
  const double length = markers_m.back() - markers_m.front();
  const int last = static_cast<int>(markers_m.size()) - 1;
  for (int frame = 0; frame < num_frames; ++frame) {
    const std::optional<Eigen::Vector3d> first =
        TriangulateWandMarker(state->cameras, active, sightings, frame, 0);
    const std::optional<Eigen::Vector3d> end =
        TriangulateWandMarker(state->cameras, active, sightings, frame, last);
    if (!first || !end) continue;
    const double seen = (*end - *first).norm();
    // A one-marker wand is a point (no length to check, its direction unused).
    if (last > 0 && !(std::abs(seen - length) <= max_length_error * length)) continue;
    const int wand = static_cast<int>(state->wands.size());
    wand_frames->push_back(frame);
    state->wands.push_back(
        {*first, last > 0 ? Eigen::Vector3d((*end - *first) / seen) : Eigen::Vector3d::UnitX()});
    for (size_t c = 0; c < state->cameras.size(); ++c) {
      if (!active[c]) continue;
      const auto it = sightings[c].find(frame);
      if (it == sightings[c].end()) continue;
      for (int m = 0; m <= last; ++m)
        observations->push_back({static_cast<int>(c), wand, m, it->second[m]});
    }
  }
}

// The outlier threshold under `state`: outlier_sigmas times the robust noise estimate (the median
// pixel error over the Rayleigh median), at least min_outlier_px.
double OutlierThreshold(const std::vector<double>& errors, const WandCalibrationOptions& options) {
  const double sigma = Median(errors) / kRayleighMedian;
  return std::max(options.min_outlier_px, options.outlier_sigmas * sigma);
}

// Drops observations beyond the outlier threshold; returns how many went, per camera in `dropped`.
int DropOutliers(const std::vector<double>& markers_m, const WandAdjustmentState& state,
                 const WandCalibrationOptions& options, std::vector<WandObservation>* observations,
                 std::vector<int>* dropped) {
  if (options.outlier_sigmas <= 0.0 || observations->empty()) return 0;
  const std::vector<double> errors = WandReprojectionErrors(*observations, markers_m, state);
  const double threshold = OutlierThreshold(errors, options);
  std::vector<WandObservation> kept;
  for (size_t i = 0; i < observations->size(); ++i) {
    if (errors[i] <= threshold) {
      kept.push_back((*observations)[i]);
    } else {
      ++(*dropped)[(*observations)[i].camera];
    }
  }
  const int count = static_cast<int>(observations->size() - kept.size());
  *observations = std::move(kept);
  return count;
}

int NumFrames(const std::vector<WandCalibrationInput>& cameras) {
  size_t frames = 0;
  for (const WandCalibrationInput& c : cameras) frames = std::max(frames, c.wand.frames.size());
  return static_cast<int>(frames);
}

// Masks and identification per camera; cameras with too few frames are inactive (a warning).
WandSightings IdentifyAll(const std::vector<WandCalibrationInput>& cameras,
                          const std::vector<double>& markers_m,
                          const WandCalibrationOptions& options, std::vector<ReflectionMask>* masks,
                          std::vector<bool>* active, WandCalibrationSummary* summary) {
  WandSightings sightings(cameras.size());
  for (size_t c = 0; c < cameras.size(); ++c) {
    Report(options, "wand identification", static_cast<int>(c), static_cast<int>(cameras.size()));
    masks->push_back(FindStaticReflections(cameras[c].wand, options.reflections));
    sightings[c] =
        IdentifyInTake(cameras[c].wand, masks->back(), markers_m, options.identification);
    WandCameraSummary& camera = summary->cameras[c];
    camera.reflections = static_cast<int>(masks->back().centers.size());
    camera.frames_identified = static_cast<int>(sightings[c].size());
    (*active)[c] = camera.frames_identified >= options.min_frames_per_camera;
    if (!(*active)[c])
      summary->warnings.push_back(
          "camera " + cameras[c].name + " (" + FileOf(cameras[c]) + ") identified the wand in " +
          std::to_string(camera.frames_identified) + " frames (at least " +
          std::to_string(options.min_frames_per_camera) + " needed): left out of the rig");
  }
  return sightings;
}

// Throws InputError naming the first camera left out when fewer than two remain.
void CheckEnoughCameras(const std::vector<WandCalibrationInput>& cameras,
                        const std::vector<bool>& active, const WandCalibrationSummary& summary) {
  int count = 0;
  for (bool a : active) count += a ? 1 : 0;
  if (count >= 2) return;
  for (size_t c = 0; c < cameras.size(); ++c)
    if (!active[c])
      throw InputError(
          FileOf(cameras[c]), "",
          "only " + std::to_string(count) +
              " camera(s) can be calibrated from the wand take: " + summary.warnings.front());
  throw InputError("", "", "a wand calibration needs at least two cameras");
}

// Places the active cameras by the pair poses; unplaced cameras become inactive (a warning).
void PlaceCameras(const std::vector<WandCalibrationInput>& inputs,
                  const std::vector<double>& markers_m, const WandCalibrationOptions& options,
                  const WandSightings& sightings, std::vector<bool>* active,
                  WandAdjustmentState* state, WandCalibrationSummary* summary) {
  WandSightings used(sightings.size());
  for (size_t c = 0; c < sightings.size(); ++c)
    if ((*active)[c]) used[c] = sightings[c];
  const WandInitialPoses poses =
      EstimateWandInitialPoses(state->cameras, used, markers_m, options.pairs);
  state->fixed_camera = poses.root;
  summary->root_camera = inputs[poses.root].name;
  for (size_t c = 0; c < inputs.size(); ++c) {
    state->cameras[c].cam_from_world = poses.cam_from_root[c];
    if (!(*active)[c] || poses.placed[c]) continue;
    (*active)[c] = false;
    summary->warnings.push_back("camera " + inputs[c].name + " (" + FileOf(inputs[c]) +
                                ") shares too few wand frames with the others for a relative "
                                "pose: left out of the rig");
  }
}

// The first adjustment, outlier rejection, the second; with `controls` (a one-marker wand's
// L-frame) too. Adds to the summary's iterations and outliers.
BundleAdjustmentSummary Adjust(const std::vector<double>& markers_m,
                               const WandCalibrationOptions& options,
                               const std::vector<ControlPointObservation>& controls,
                               std::vector<WandObservation>* observations,
                               WandAdjustmentState* state, WandCalibrationSummary* summary) {
  BundleAdjustmentOptions ba = options.bundle_adjustment;
  if (markers_m.size() == 1 && controls.empty() && options.lframe_in_adjustment)
    ba.max_iterations = std::min(ba.max_iterations, options.one_marker_free_iterations);
  const auto progress = options.progress;
  if (progress) ba.progress = [&progress](int i, double) { progress("bundle adjustment", i, 0); };
  BundleAdjustmentSummary result = WandBundleAdjust(*observations, markers_m, ba, state, controls);
  if (!result.usable) throw std::runtime_error("wand bundle adjustment failed: " + result.message);
  summary->iterations += result.iterations;
  std::vector<int> dropped(state->cameras.size(), 0);
  if (DropOutliers(markers_m, *state, options, observations, &dropped) > 0) {
    result = WandBundleAdjust(*observations, markers_m, ba, state, controls);
    if (!result.usable)
      throw std::runtime_error("wand bundle adjustment failed: " + result.message);
    summary->iterations += result.iterations;
  }
  for (size_t c = 0; c < dropped.size(); ++c) summary->cameras[c].outliers += dropped[c];
  summary->termination = result.termination;
  summary->num_free_parameters = result.num_free_parameters;
  return result;
}

// The L-frame take's files of every camera, and the folder (or first file) that names it.
std::vector<CameraCentroids> LFrameTakes(const std::vector<WandCalibrationInput>& inputs,
                                         std::string* name) {
  std::vector<CameraCentroids> takes;
  std::string file;
  for (const WandCalibrationInput& input : inputs) {
    takes.push_back(input.lframe);
    if (file.empty() && !input.lframe.frames.empty()) file = input.lframe_file;
  }
  const std::filesystem::path folder = std::filesystem::path(file).parent_path();
  *name = folder.empty() ? file : folder.string();
  if (file.empty()) name->clear();
  return takes;
}

// A one-marker wand has no length: the L-frame gives the rig (cameras and wand points) its scale.
// Throws InputError naming the first camera's L-frame file when there is no L-frame take.
void ScaleByLFrame(const std::vector<WandCalibrationInput>& inputs,
                   const std::vector<Eigen::Vector3d>& layout,
                   const std::vector<ReflectionMask>& masks, const std::vector<bool>& active,
                   const WandCalibrationOptions& options, WandAdjustmentState* state) {
  std::string name;
  const std::vector<CameraCentroids> takes = LFrameTakes(inputs, &name);
  CheckInput(!layout.empty() && !name.empty(), name.empty() ? inputs.front().lframe_file : name, "",
             "a one-marker wand has no length: its calibration takes the scale from the L-frame, "
             "which needs an L-frame take (calibration/lframe/<camera>.csv) and [lframe] "
             "markers_m");
  const double scale =
      LFrameScale(state->cameras, active, takes, masks, layout, name, options.lframe);
  for (Camera& camera : state->cameras) camera.cam_from_world.translation *= scale;
  for (WandPose& wand : state->wands) wand.origin *= scale;
}

// Moves the rig into the L-frame's world when there is an L-frame take.
void SetWorldByLFrame(const std::vector<WandCalibrationInput>& inputs,
                      const std::vector<Eigen::Vector3d>& layout,
                      const std::vector<ReflectionMask>& masks, const std::vector<bool>& active,
                      const WandCalibrationOptions& options, WandAdjustmentState* state,
                      WandCalibrationSummary* summary) {
  std::string name;
  const std::vector<CameraCentroids> takes = LFrameTakes(inputs, &name);
  if (layout.empty() || name.empty()) return;
  const Rigid3d root_from_world = RigFromWorldByLFrame(state->cameras, active, takes, masks, layout,
                                                       name, options.lframe, &summary->lframe);
  for (Camera& camera : state->cameras)
    camera.cam_from_world = camera.cam_from_world * root_from_world;
  const Rigid3d world_from_root = root_from_world.Inverse();
  for (WandPose& wand : state->wands) {
    wand.origin = world_from_root * wand.origin;
    wand.direction = world_from_root.rotation * wand.direction;
  }
  summary->lframe_used = true;
}

// A one-marker wand's observations found again under the adjusted cameras (ReidentifyPoints),
// within the outlier threshold of the current fit.
std::vector<WandObservation> ReidentifyAll(
    const std::vector<WandCalibrationInput>& inputs, const std::vector<ReflectionMask>& masks,
    const std::vector<bool>& active, const std::vector<int>& wand_frames,
    const std::vector<double>& markers_m, const WandCalibrationOptions& options,
    const std::vector<WandObservation>& observations, const WandAdjustmentState& state) {
  std::vector<const CameraCentroids*> takes;
  for (const WandCalibrationInput& input : inputs) takes.push_back(&input.wand);
  const double radius =
      OutlierThreshold(WandReprojectionErrors(observations, markers_m, state), options);
  return ReidentifyPoints(state.cameras, active, takes, masks, state.wands, wand_frames, radius);
}

// The L-frame's steady blobs as control points at the layout's positions in the world it defines.
std::vector<ControlPointObservation> LFrameControls(const std::vector<Eigen::Vector3d>& layout,
                                                    const LFrameSummary& lframe) {
  std::vector<ControlPointObservation> controls;
  for (const LFrameSighting& s : lframe.sightings)
    controls.push_back({s.camera, layout[s.marker], s.pixel, s.frames});
  return controls;
}

// A one-marker wand, once the L-frame has given the rig its scale and world: the adjustment again
// with the L-frame's markers as control points, which then set the world and the scale (no camera
// held) and, as a board view does, constrain each camera's intrinsics.
void AdjustWithLFrame(const std::vector<double>& markers_m,
                      const std::vector<Eigen::Vector3d>& layout,
                      const WandCalibrationOptions& options,
                      std::vector<WandObservation>* observations, WandAdjustmentState* state,
                      WandCalibrationSummary* summary) {
  if (!options.lframe_in_adjustment || !summary->lframe_used) return;
  state->fixed_camera = -1;
  Adjust(markers_m, options, LFrameControls(layout, summary->lframe), observations, state, summary);
}

}  // namespace

std::string WandCalibrationOptions::Check() const {
  for (const std::string& problem : {reflections.Check(), identification.Check(), pairs.Check(),
                                     bundle_adjustment.Check(), lframe.Check()})
    if (!problem.empty()) return problem;
  if (num_distortion < 0 || num_distortion > 8)
    return "WandCalibrationOptions: num_distortion must be in [0, 8]";
  if (min_frames_per_camera < 5)
    return "WandCalibrationOptions: min_frames_per_camera must be at least 5";
  if (!(max_length_error > 0.0 && max_length_error < 1.0))
    return "WandCalibrationOptions: max_length_error must be in (0, 1)";
  if (one_marker_free_iterations < 1)
    return "WandCalibrationOptions: one_marker_free_iterations must be at least 1";
  if (!(outlier_sigmas >= 0.0 && min_outlier_px >= 0.0))
    return "WandCalibrationOptions: outlier thresholds must not be negative";
  return "";
}

Rig CalibrateWand(const std::vector<double>& markers_m,
                  const std::vector<Eigen::Vector3d>& lframe_layout,
                  const std::vector<WandCalibrationInput>& cameras,
                  const WandCalibrationOptions& options, WandCalibrationSummary* summary) {
  const auto start = std::chrono::steady_clock::now();
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  CheckArgument(!markers_m.empty(), "CalibrateWand: the wand needs at least one marker");
  for (size_t i = 1; i < markers_m.size(); ++i)
    CheckArgument(markers_m[i] > markers_m[i - 1], "CalibrateWand: markers_m must increase");
  WandCalibrationSummary local;
  WandCalibrationSummary& s = summary ? *summary : local;
  s = WandCalibrationSummary();
  for (const WandCalibrationInput& input : cameras) s.cameras.emplace_back().name = input.name;

  std::vector<ReflectionMask> masks;
  std::vector<bool> active(cameras.size(), false);
  WandSightings sightings = IdentifyAll(cameras, markers_m, options, &masks, &active, &s);
  CheckEnoughCameras(cameras, active, s);

  WandAdjustmentState state;
  for (const WandCalibrationInput& input : cameras) {
    Camera& camera = state.cameras.emplace_back(input.first);
    camera.name = input.name;
    camera.num_distortion = options.num_distortion;
    for (int k = kK1 + options.num_distortion; k < kNumIntrinsics; ++k) camera.intrinsics[k] = 0.0;
  }
  Report(options, "relative poses", 0, 0);
  PlaceCameras(cameras, markers_m, options, sightings, &active, &state, &s);
  CheckEnoughCameras(cameras, active, s);
  if (markers_m.size() == 2)
    sightings =
        OrderTwoMarkerSightings(state.cameras, active, sightings, options.pairs.end_margin_px);

  std::vector<WandObservation> observations;
  std::vector<int> wand_frames;
  FirstWands(active, sightings, markers_m, options.max_length_error, NumFrames(cameras), &state,
             &wand_frames, &observations);
  s.frames_used = static_cast<int>(state.wands.size());
  Adjust(markers_m, options, {}, &observations, &state, &s);
  if (markers_m.size() == 1) ScaleByLFrame(cameras, lframe_layout, masks, active, options, &state);
  SetWorldByLFrame(cameras, lframe_layout, masks, active, options, &state, &s);
  if (markers_m.size() == 1) {
    if (options.reidentify_one_marker) {
      observations = ReidentifyAll(cameras, masks, active, wand_frames, markers_m, options,
                                   observations, state);
      for (WandCameraSummary& camera : s.cameras) camera.outliers = 0;  // judged again
    }
    AdjustWithLFrame(markers_m, lframe_layout, options, &observations, &state, &s);
  }
  SummariseWandResiduals(observations, markers_m, state, s.num_free_parameters, &s);
  if (markers_m.size() >= 2)
    SummariseWandLength(state.cameras, active, sightings, static_cast<int>(markers_m.size()) - 1,
                        NumFrames(cameras), &s);

  Rig rig;
  rig.adjusted = true;
  rig.error_px = s.rms_px;
  for (size_t c = 0; c < cameras.size(); ++c) {
    s.cameras[c].calibrated = active[c];
    if (active[c]) rig.cameras.push_back(state.cameras[c]);
  }
  s.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return rig;
}

}  // namespace hamilton
