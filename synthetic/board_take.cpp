#include "synthetic/board_take.h"

#include <cmath>

#include "core/error.h"
#include "synthetic/motion.h"
#include "synthetic/random.h"
#include "synthetic/rig_generator.h"

namespace hamilton {

namespace {

constexpr double kDeg = M_PI / 180.0;

// The mean of the board's corners (its centre), board frame, metres.
Eigen::Vector3d BoardCenter(const BoardConfig& board) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const std::vector<Eigen::Vector3d> corners = board.CornersInBoard();
  for (const Eigen::Vector3d& c : corners) sum += c;
  return sum / static_cast<double>(corners.size());
}

// world_from_board whose board centre is at `center` and whose printed face (board -z) points
// along `normal`, rolled by `roll` about it.
Rigid3d BoardPose(const BoardConfig& board, const Eigen::Vector3d& center,
                  const Eigen::Vector3d& normal, double roll) {
  const Eigen::Vector3d z = -normal.normalized();
  // Board y (down the rows) points downwards in the world as far as it can, so that an unrolled
  // board reads upright to the camera it faces.
  Eigen::Vector3d y = -Eigen::Vector3d::UnitZ() - z * z.dot(-Eigen::Vector3d::UnitZ());
  if (y.norm() < 1e-6) y = Eigen::Vector3d::UnitY() - z * z.dot(Eigen::Vector3d::UnitY());
  y.normalize();
  const Eigen::Vector3d x = y.cross(z);
  Eigen::Matrix3d world_from_board;
  world_from_board << x, y, z;
  const Eigen::Quaterniond q =
      (Eigen::Quaterniond(world_from_board) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()))
          .normalized();
  return Rigid3d(q, center - q * BoardCenter(board));
}

void AddNoiseAndKeep(std::vector<CornerObservation> seen, int min_corners, double noise_px,
                     Rng* rng, std::vector<CornerObservation>* out) {
  out->clear();
  if (static_cast<int>(seen.size()) < min_corners) return;
  for (CornerObservation& c : seen) {
    c.pixel += rng->Gaussian2(noise_px);
    out->push_back(c);
  }
}

}  // namespace

std::string BoardTakeOptions::Check() const {
  if (num_frames < 1) return "num_frames must be at least 1";
  if (floor_frames < 1) return "floor_frames must be at least 1";
  if (frames_per_key < 1) return "frames_per_key must be at least 1";
  if (!(volume_radius_m >= 0.0)) return "volume_radius_m must not be negative";
  if (!(height_min_m > 0.0 && height_max_m >= height_min_m))
    return "need 0 < height_min_m <= height_max_m";
  if (!(max_tilt_deg >= 0.0 && max_tilt_deg < 90.0)) return "max_tilt_deg must be in [0, 90)";
  if (!(max_roll_deg >= 0.0 && max_roll_deg <= 180.0)) return "max_roll_deg must be in [0, 180]";
  if (!(yaw_jitter_deg >= 0.0 && yaw_jitter_deg <= 180.0))
    return "yaw_jitter_deg must be in [0, 180]";
  if (!(max_view_angle_deg > 0.0 && max_view_angle_deg < 90.0))
    return "max_view_angle_deg must be in (0, 90)";
  if (!(margin_px >= 0.0)) return "margin_px must not be negative";
  if (min_corners < 1) return "min_corners must be at least 1";
  if (!(noise_px >= 0.0)) return "noise_px must not be negative";
  return "";
}

std::vector<CornerObservation> VisibleCorners(const Camera& camera, const BoardConfig& board,
                                              const Rigid3d& world_from_board,
                                              const BoardTakeOptions& options) {
  std::vector<CornerObservation> seen;
  const Eigen::Vector3d face_normal = -(world_from_board.rotation * Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d center = camera.CenterInWorld();
  const double min_cos = std::cos(options.max_view_angle_deg * kDeg);
  const std::vector<Eigen::Vector3d> corners = board.CornersInBoard();
  for (size_t id = 0; id < corners.size(); ++id) {
    const Eigen::Vector3d p = world_from_board * corners[id];
    const Eigen::Vector3d to_camera = (center - p).normalized();
    if (face_normal.dot(to_camera) < min_cos) continue;
    Eigen::Vector2d pixel;
    if (!ProjectsSafely(camera, camera.cam_from_world * p, &pixel, options.margin_px)) continue;
    seen.push_back({static_cast<int>(id), pixel});
  }
  return seen;
}

BoardTake GenerateBoardTake(const Rig& rig, const BoardConfig& board,
                            const BoardTakeOptions& options, uint64_t seed) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "BoardTakeOptions: " + problem);
  const std::string board_problem = board.Check();
  CheckArgument(board_problem.empty(), "BoardConfig: " + board_problem);
  CheckArgument(!rig.cameras.empty(), "GenerateBoardTake: the rig has no cameras");
  Rng rng = Rng::Stream(seed, "board_take");
  Rng noise = Rng::Stream(seed, "board_noise");

  // Key poses, then smooth interpolation (smoothstep lerp of the centre, slerp of the rotation).
  const int num_keys = options.num_frames / options.frames_per_key + 2;
  std::vector<Rigid3d> keys;
  for (int k = 0; k < num_keys; ++k) {
    const double r = options.volume_radius_m * std::sqrt(rng.Uniform());
    const double phi = rng.Uniform(0.0, 2.0 * M_PI);
    const Eigen::Vector3d center(options.volume_center.x() + r * std::cos(phi),
                                 options.volume_center.y() + r * std::sin(phi),
                                 rng.Uniform(options.height_min_m, options.height_max_m));
    // Face a camera (cycling through the rig in a shuffled order), then jitter.
    const Camera& target = rig.cameras[(k * 3 + rng.UniformInt(2)) % rig.cameras.size()];
    const Eigen::Vector3d to_camera = target.CenterInWorld() - center;
    const double yaw = std::atan2(to_camera.y(), to_camera.x()) +
                       rng.Uniform(-1.0, 1.0) * options.yaw_jitter_deg * kDeg;
    const double tilt = rng.Uniform(-1.0, 1.0) * options.max_tilt_deg * kDeg;
    const Eigen::Vector3d normal(std::cos(tilt) * std::cos(yaw), std::cos(tilt) * std::sin(yaw),
                                 std::sin(tilt));
    const double roll = rng.Uniform(-1.0, 1.0) * options.max_roll_deg * kDeg;
    keys.push_back(BoardPose(board, center, normal, roll));
  }

  const Eigen::Vector3d center_in_board = BoardCenter(board);
  BoardTake take;
  take.corners.resize(rig.cameras.size());
  for (CameraCorners& c : take.corners) c.frames.resize(options.num_frames);
  for (int frame = 0; frame < options.num_frames; ++frame) {
    const int k = frame / options.frames_per_key;
    const double s =
        Smoothstep(static_cast<double>(frame % options.frames_per_key) / options.frames_per_key);
    const Rigid3d& a = keys[k];
    const Rigid3d& b = keys[k + 1];
    // Interpolate the board centre, not its corner origin, so the board does not swing wide.
    const Eigen::Quaterniond q = a.rotation.slerp(s, b.rotation).normalized();
    const Eigen::Vector3d center = (1.0 - s) * (a * center_in_board) + s * (b * center_in_board);
    const Rigid3d world_from_board(q, center - q * center_in_board);
    take.world_from_board.push_back(world_from_board);
    for (size_t c = 0; c < rig.cameras.size(); ++c)
      AddNoiseAndKeep(VisibleCorners(rig.cameras[c], board, world_from_board, options),
                      options.min_corners, options.noise_px, &noise,
                      &take.corners[c].frames[frame]);
  }
  return take;
}

BoardTake GenerateFloorView(const Rig& rig, const BoardConfig& board,
                            const BoardTakeOptions& options, uint64_t seed) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "BoardTakeOptions: " + problem);
  Rng noise = Rng::Stream(seed, "floor_noise");
  BoardTake take;
  take.world_from_board.push_back(WorldFromFloorBoard());
  take.corners.resize(rig.cameras.size());
  for (size_t c = 0; c < rig.cameras.size(); ++c) {
    const std::vector<CornerObservation> visible =
        VisibleCorners(rig.cameras[c], board, WorldFromFloorBoard(), options);
    take.corners[c].frames.resize(options.floor_frames);
    for (int f = 0; f < options.floor_frames; ++f)
      AddNoiseAndKeep(visible, options.min_corners, options.noise_px, &noise,
                      &take.corners[c].frames[f]);
  }
  return take;
}

}  // namespace hamilton
