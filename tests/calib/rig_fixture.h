#pragma once
// A synthetic calibration scene built from core types only, for the calib tests: cameras on a ring
// looking at the middle of the volume, a board moved through it, the board on the floor at the
// world origin, corners projected with Camera::Project and Gaussian noise from a fixed seed. The
// truth stays here: the estimator sees only the corners.

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "calib/calibrate_rig.h"
#include "core/board.h"
#include "core/camera.h"
#include "core/rig.h"

namespace hamilton::testing {

struct RigSceneOptions {
  int num_cameras = 4;
  int num_frames = 100;
  double noise_px = 0.0;
  unsigned seed = 1;
  bool floor = true;
  double ring_radius_m = 2.8;
  double camera_height_m = 2.2;
};

struct RigScene {
  BoardConfig board;
  std::vector<Camera> truth;
  std::vector<Rigid3d> world_from_board;  // per frame of the take
  std::vector<RigCalibrationInput> inputs;
};

// cam_from_world of a camera at `center` looking at `target`, image y pointing down (world Z up).
inline Rigid3d LookAt(const Eigen::Vector3d& center, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - center).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;
  R.row(0) = x;
  R.row(1) = y;
  R.row(2) = z;
  const Eigen::Quaterniond q(R);
  return Rigid3d(q, -(q * center));
}

inline std::vector<Camera> RingCameras(const RigSceneOptions& options) {
  std::vector<Camera> cameras;
  for (int c = 0; c < options.num_cameras; ++c) {
    const double angle = 2.0 * M_PI * c / options.num_cameras + 0.3;
    const Eigen::Vector3d center(options.ring_radius_m * std::cos(angle),
                                 options.ring_radius_m * std::sin(angle),
                                 options.camera_height_m + 0.1 * c);
    Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
    K(0, 0) = 1100.0 + 20.0 * c;
    K(1, 1) = 1102.0 + 20.0 * c;
    K(0, 2) = 640.0 + 3.0 * c;
    K(1, 2) = 512.0 - 2.0 * c;
    const std::vector<double> distortion = {-0.12 + 0.01 * c, 0.06, 0.0008, -0.0005, -0.01};
    char name[16];
    std::snprintf(name, sizeof(name), "cam_%02d", c + 1);
    cameras.push_back(MakeCamera(name, 1280, 1024, K, distortion,
                                 LookAt(center, Eigen::Vector3d(0.0, 0.0, 0.9))));
  }
  return cameras;
}

// The board's pose for one frame: its centre somewhere in the volume, its printed face (-z) turned
// towards a random direction around the ring and tilted a little.
inline Rigid3d RandomBoardPose(const BoardConfig& board, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double heading = M_PI * unit(rng);
  const double tilt = 0.35 * unit(rng);
  const double roll = 0.5 * unit(rng);
  // Face normal -z_board points along `facing`; start from a board standing upright.
  const Eigen::Vector3d facing(std::cos(heading) * std::cos(tilt),
                               std::sin(heading) * std::cos(tilt), std::sin(tilt));
  const Eigen::Vector3d z = -facing;
  Eigen::Vector3d x = Eigen::Vector3d::UnitZ().cross(z).normalized();
  Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d world_from_board_rotation;
  world_from_board_rotation.col(0) = x;
  world_from_board_rotation.col(1) = y;
  world_from_board_rotation.col(2) = z;
  const Eigen::Quaterniond q =
      Eigen::Quaterniond(world_from_board_rotation) *
      Eigen::Quaterniond(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d centre_in_board(0.5 * board.cols * board.square_m,
                                        0.5 * board.rows * board.square_m, 0.0);
  const Eigen::Vector3d centre(0.9 * unit(rng), 0.9 * unit(rng), 1.1 + 0.5 * unit(rng));
  return Rigid3d(q, centre - q * centre_in_board);
}

// The corners `camera` sees of the board at `world_from_board` (printed face towards the camera,
// inside the image), with Gaussian noise.
inline std::vector<CornerObservation> Observe(const Camera& camera, const BoardConfig& board,
                                              const Rigid3d& world_from_board, double noise_px,
                                              std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<CornerObservation> seen;
  const Eigen::Vector3d normal_in_world = world_from_board.rotation * -Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d to_camera =
      (camera.CenterInWorld() - world_from_board.translation).normalized();
  if (normal_in_world.dot(to_camera) < std::cos(70.0 * M_PI / 180.0)) return seen;
  const std::vector<Eigen::Vector3d> corners = board.CornersInBoard();
  for (size_t id = 0; id < corners.size(); ++id) {
    const std::optional<Eigen::Vector2d> pixel =
        camera.Project(world_from_board * corners[id], 0.1);
    if (!pixel || !camera.InImage(*pixel, 2.0)) continue;
    CornerObservation observation;
    observation.corner_id = static_cast<int>(id);
    observation.pixel = *pixel;
    if (noise_px > 0.0) observation.pixel += noise_px * Eigen::Vector2d(noise(rng), noise(rng));
    seen.push_back(observation);
  }
  return seen;
}

inline RigScene MakeRigScene(const RigSceneOptions& options) {
  RigScene scene;
  scene.board.type = BoardType::kCharuco;
  scene.board.cols = 8;
  scene.board.rows = 6;
  scene.board.square_m = 0.1;
  scene.board.marker_m = 0.075;
  scene.truth = RingCameras(options);
  std::mt19937 rng(options.seed);
  for (int f = 0; f < options.num_frames; ++f)
    scene.world_from_board.push_back(RandomBoardPose(scene.board, rng));
  for (const Camera& camera : scene.truth) {
    RigCalibrationInput& input = scene.inputs.emplace_back();
    input.name = camera.name;
    input.width = camera.width;
    input.height = camera.height;
    input.calibration_file = camera.name + ".corners.csv";
    input.floor_file = "floor/" + camera.name + ".corners.csv";
    for (const Rigid3d& pose : scene.world_from_board)
      input.calibration.frames.push_back(Observe(camera, scene.board, pose, options.noise_px, rng));
    if (options.floor)
      input.floor.frames.push_back(
          Observe(camera, scene.board, WorldFromFloorBoard(), options.noise_px, rng));
  }
  return scene;
}

}  // namespace hamilton::testing
