#include "calib/calibrate_rig.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <map>
#include <stdexcept>

#include "calib/camera_graph.h"
#include "calib/floor.h"
#include "core/error.h"
#include "core/parallel.h"

namespace hamilton {

namespace {

// Median of the Rayleigh distribution over sigma: the median pixel error of isotropic Gaussian
// noise.
constexpr double kRayleighMedian = 1.1774100225154747;  // sqrt(2 ln 2)

struct CameraViews {
  std::vector<BoardView> usable;  // calibration views, then the floor view if usable
  IntrinsicsInit init;
};

std::string FileOf(const RigCalibrationInput& camera) {
  return camera.calibration_file.empty() ? "camera " + camera.name : camera.calibration_file;
}

void Report(const RigCalibrationOptions& options, const std::string& stage, int done, int total) {
  if (options.progress) options.progress(stage, done, total);
}

// The usable views of one camera; InputError when too few.
std::vector<BoardView> UsableViews(const BoardConfig& board, const RigCalibrationInput& camera,
                                   const RigCalibrationOptions& options) {
  std::vector<BoardView> usable;
  const std::vector<BoardView> views = MakeBoardViews(camera.calibration, board, FileOf(camera));
  for (const BoardView& view : views)
    if (IsUsableView(view, options.views)) usable.push_back(view);
  const int from_take = static_cast<int>(usable.size());
  if (!camera.floor.frames.empty()) {
    BoardView floor = MakeFloorView(camera.floor, board,
                                    camera.floor_file.empty() ? FileOf(camera) : camera.floor_file);
    if (IsUsableView(floor, options.views)) usable.push_back(std::move(floor));
  }
  CheckInput(static_cast<int>(usable.size()) >= options.intrinsics.min_views, FileOf(camera), "",
             "camera " + camera.name + " has " + std::to_string(from_take) +
                 " usable board views (of " + std::to_string(views.size()) +
                 " frames with corners; a view needs at least " +
                 std::to_string(options.views.min_corners) +
                 " corners spread over the board) but calibration needs at least " +
                 std::to_string(options.intrinsics.min_views));
  return usable;
}

// InitializeIntrinsics for every camera, on up to bundle_adjustment.num_threads threads (the
// cameras are independent). Progress is reported from the calling thread only.
void InitializeAllIntrinsics(const std::vector<RigCalibrationInput>& cameras,
                             const RigCalibrationOptions& options,
                             std::vector<CameraViews>* views) {
  const int n = static_cast<int>(cameras.size());
  std::atomic<int> done{0};
  Report(options, "intrinsics", 0, n);
  // A camera that fails stops the others; the error is the first camera's (by index).
  ParallelFor(n, std::max(1, options.bundle_adjustment.num_threads), [&](long c, int) {
    (*views)[c].init = InitializeIntrinsics(cameras[c].name, cameras[c].width, cameras[c].height,
                                            (*views)[c].usable, options.intrinsics);
    ++done;
  });
  Report(options, "intrinsics", done, n);
}

// First extrinsics, cam_from_world, and whether the floor set the world frame.
std::vector<Rigid3d> InitialExtrinsics(const std::vector<RigCalibrationInput>& cameras,
                                       const BoardPosesPerCamera& cam_from_board,
                                       const RigCalibrationOptions& options,
                                       RigCalibrationSummary* summary) {
  const CameraGraph graph = BuildCameraGraph(cam_from_board);
  const int root = ChooseRootCamera(graph);
  const SpanningTree tree = MaxSpanningTree(graph, root);
  for (size_t c = 0; c < cameras.size(); ++c)
    CheckInput(tree.Reaches(static_cast<int>(c)), FileOf(cameras[c]), "",
               "camera " + cameras[c].name +
                   " shares no board view (a frame where both see the board) with the cameras of "
                   "camera " +
                   cameras[root].name + "'s group: the rig cannot be put together");
  const std::vector<Rigid3d> cam_from_root =
      ChainTreePoses(tree, cam_from_board, options.averaging);
  const std::vector<bool> placed(cameras.size(), true);
  std::optional<Rigid3d> root_from_world =
      RootFromWorldByFloor(cam_from_root, placed, cam_from_board, options.averaging);
  summary->root_camera = cameras[root].name;
  summary->floor_used = root_from_world.has_value();
  // Without a floor view the first camera is the world frame: cam0_from_world = identity.
  if (!root_from_world) root_from_world = cam_from_root[0].Inverse();
  std::vector<Rigid3d> cam_from_world;
  for (const Rigid3d& pose : cam_from_root) cam_from_world.push_back(pose * *root_from_world);
  return cam_from_world;
}

// Board poses (one per frame any camera placed, plus the floor) and the observations referring to
// them.
void BuildProblem(const std::vector<CameraViews>& views, const BoardPosesPerCamera& cam_from_board,
                  const RigCalibrationOptions& options, BundleAdjustmentState* state,
                  std::vector<BoardObservations>* observations) {
  std::map<int, std::vector<Rigid3d>> world_from_board_samples;
  for (size_t c = 0; c < views.size(); ++c)
    for (const auto& [frame, pose] : cam_from_board[c])
      world_from_board_samples[frame].push_back(state->cameras[c].cam_from_world.Inverse() * pose);
  std::map<int, int> board_of_frame;
  for (const auto& [frame, samples] : world_from_board_samples) {
    board_of_frame[frame] = static_cast<int>(state->world_from_board.size());
    const bool floor = frame == kFloorFrame;
    state->world_from_board.push_back(floor ? WorldFromFloorBoard()
                                            : RobustMeanPose(samples, options.averaging));
    state->board_fixed.push_back(floor);
  }
  for (size_t c = 0; c < views.size(); ++c)
    for (const BoardView& view : views[c].usable) {
      if (!cam_from_board[c].count(view.frame)) continue;  // PnP found no pose
      BoardObservations& o = observations->emplace_back();
      o.camera = static_cast<int>(c);
      o.board = board_of_frame.at(view.frame);
      o.points_in_board = view.points_in_board;
      o.pixels = view.pixels;
    }
}

// Drops corners whose error exceeds the outlier threshold; returns how many went, per camera.
std::vector<int> DropOutliers(const RigCalibrationOptions& options,
                              const BundleAdjustmentState& state,
                              std::vector<BoardObservations>* observations) {
  std::vector<int> dropped(state.cameras.size(), 0);
  const std::vector<std::vector<double>> errors = ReprojectionErrors(*observations, state);
  std::vector<double> all;
  for (const std::vector<double>& e : errors) all.insert(all.end(), e.begin(), e.end());
  if (all.empty() || !(options.outlier_sigmas > 0.0)) return dropped;
  std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
  const double sigma = all[all.size() / 2] / kRayleighMedian;
  const double threshold = std::max(options.outlier_sigmas * sigma, options.min_outlier_px);
  for (size_t i = 0; i < observations->size(); ++i) {
    BoardObservations& o = (*observations)[i];
    BoardObservations kept;
    kept.camera = o.camera;
    kept.board = o.board;
    for (size_t k = 0; k < o.pixels.size(); ++k) {
      if (errors[i][k] > threshold) {
        ++dropped[o.camera];
        continue;
      }
      kept.points_in_board.push_back(o.points_in_board[k]);
      kept.pixels.push_back(o.pixels[k]);
    }
    o = std::move(kept);
  }
  return dropped;
}

BundleAdjustmentSummary Adjust(const std::vector<BoardObservations>& observations,
                               const RigCalibrationOptions& options, int pass,
                               BundleAdjustmentState* state) {
  BundleAdjustmentOptions ba = options.bundle_adjustment;
  const std::string stage = "bundle adjustment " + std::to_string(pass);
  if (options.progress && !ba.progress)
    ba.progress = [&](int iteration, double) {
      Report(options, stage, iteration, ba.max_iterations);
    };
  const BundleAdjustmentSummary result = BundleAdjust(observations, ba, state);
  if (!result.usable)
    throw std::runtime_error("calibration: the bundle adjustment failed: " + result.message);
  return result;
}

void Summarize(const std::vector<BoardObservations>& observations,
               const BundleAdjustmentState& state, const BundleAdjustmentSummary& ba,
               RigCalibrationSummary* summary) {
  const std::vector<std::vector<double>> errors = ReprojectionErrors(observations, state);
  std::vector<double> sum_squares(state.cameras.size(), 0.0);
  double total = 0.0;
  summary->num_observations = 0;
  for (size_t i = 0; i < observations.size(); ++i) {
    CameraCalibrationSummary& camera = summary->cameras[observations[i].camera];
    ++camera.num_views;
    camera.num_observations += static_cast<int>(errors[i].size());
    for (double e : errors[i]) sum_squares[observations[i].camera] += e * e;
  }
  for (size_t c = 0; c < state.cameras.size(); ++c) {
    CameraCalibrationSummary& camera = summary->cameras[c];
    camera.rms_px =
        camera.num_observations ? std::sqrt(sum_squares[c] / (2.0 * camera.num_observations)) : 0.0;
    total += sum_squares[c];
    summary->num_observations += camera.num_observations;
  }
  const double n2 = 2.0 * summary->num_observations;
  summary->rms_px = summary->num_observations ? std::sqrt(total / n2) : 0.0;
  summary->num_free_parameters = ba.num_free_parameters;
  summary->sigma_estimate_px =
      n2 > ba.num_free_parameters ? std::sqrt(total / (n2 - ba.num_free_parameters)) : 0.0;
  summary->num_board_poses = static_cast<int>(state.world_from_board.size());
  summary->termination = ba.termination;
  summary->message = ba.message;
}

}  // namespace

std::string RigCalibrationOptions::Check() const {
  for (const std::string& problem :
       {views.Check(), intrinsics.Check(), averaging.Check(), bundle_adjustment.Check()})
    if (!problem.empty()) return problem;
  if (!(outlier_sigmas >= 0.0)) return "RigCalibrationOptions: outlier_sigmas must not be negative";
  if (!(min_outlier_px >= 0.0)) return "RigCalibrationOptions: min_outlier_px must not be negative";
  return "";
}

Rig CalibrateRig(const BoardConfig& board, const std::vector<RigCalibrationInput>& cameras,
                 const RigCalibrationOptions& options, RigCalibrationSummary* summary) {
  const auto start = std::chrono::steady_clock::now();
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  const std::string board_problem = board.Check();
  CheckInput(board_problem.empty(), "", "[board]", board_problem);
  CheckInput(cameras.size() >= 2, "", "",
             "rig calibration needs at least 2 cameras, got " + std::to_string(cameras.size()));
  RigCalibrationSummary local;
  if (!summary) summary = &local;
  *summary = RigCalibrationSummary();

  const int n = static_cast<int>(cameras.size());
  std::vector<CameraViews> views(n);
  BoardPosesPerCamera cam_from_board(n);
  BundleAdjustmentState state;
  for (int c = 0; c < n; ++c) {
    CheckInput(cameras[c].width > 0 && cameras[c].height > 0, FileOf(cameras[c]), "",
               "camera " + cameras[c].name + ": the image size must be positive");
    views[c].usable = UsableViews(board, cameras[c], options);
  }
  InitializeAllIntrinsics(cameras, options, &views);
  for (int c = 0; c < n; ++c) {
    cam_from_board[c] = views[c].init.cam_from_board;
    state.cameras.push_back(views[c].init.camera);
    summary->cameras.push_back(
        {.name = cameras[c].name, .init_rms_px = views[c].init.calibrate_rms_px});
  }
  Report(options, "intrinsics", n, n);

  const std::vector<Rigid3d> cam_from_world =
      InitialExtrinsics(cameras, cam_from_board, options, summary);
  for (int c = 0; c < n; ++c) state.cameras[c].cam_from_world = cam_from_world[c];
  if (!summary->floor_used) state.fixed_camera = 0;

  std::vector<BoardObservations> observations;
  BuildProblem(views, cam_from_board, options, &state, &observations);
  BundleAdjustmentSummary ba = Adjust(observations, options, 1, &state);
  summary->iterations = ba.iterations;
  if (options.outlier_sigmas > 0.0) {
    const std::vector<int> dropped = DropOutliers(options, state, &observations);
    int total_dropped = 0;
    for (int c = 0; c < n; ++c) total_dropped += summary->cameras[c].num_outliers = dropped[c];
    if (total_dropped > 0) {  // else the first adjustment is already the answer
      ba = Adjust(observations, options, 2, &state);
      summary->iterations += ba.iterations;
    }
  }
  Summarize(observations, state, ba, summary);

  Rig rig;
  rig.cameras = state.cameras;
  rig.adjusted = true;
  rig.error_px = summary->rms_px;
  summary->time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return rig;
}

}  // namespace hamilton
