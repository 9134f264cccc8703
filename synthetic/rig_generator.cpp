#include "synthetic/rig_generator.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "synthetic/random.h"

namespace hamilton {

namespace {
constexpr double kDeg = M_PI / 180.0;
}  // namespace

std::string SyntheticRigOptions::Check() const {
  if (num_cameras < 2 || num_cameras > 99) return "num_cameras must be in [2, 99]";
  if (width < 16 || height < 16) return "width and height must be at least 16 pixels";
  if (!(ring_radius_m > 0.5)) return "ring_radius_m must exceed 0.5 m";
  if (!(radius_jitter_m >= 0.0 && radius_jitter_m < 0.5 * ring_radius_m))
    return "radius_jitter_m must be in [0, ring_radius_m / 2)";
  if (!(height_low_m > 0.0 && height_high_m >= height_low_m))
    return "need 0 < height_low_m <= height_high_m";
  if (!(focal_min_px > 0.0 && focal_max_px >= focal_min_px))
    return "need 0 < focal_min_px <= focal_max_px";
  if (!(principal_jitter_px >= 0.0)) return "principal_jitter_px must not be negative";
  if (!(k1_min <= k1_max && k1_min > -0.5 && k1_max < 0.5))
    return "need -0.5 < k1_min <= k1_max < 0.5";
  if (!(k2_max >= 0.0 && k2_max < 0.5)) return "k2_max must be in [0, 0.5)";
  if (!(tangential_max >= 0.0 && tangential_max < 0.01))
    return "tangential_max must be in [0, 0.01)";
  if (!(aim_jitter_deg >= 0.0 && aim_jitter_deg < 20.0)) return "aim_jitter_deg must be in [0, 20)";
  if (!(roll_jitter_deg >= 0.0 && roll_jitter_deg < 45.0))
    return "roll_jitter_deg must be in [0, 45)";
  if (!(azimuth_jitter_deg >= 0.0 && azimuth_jitter_deg < 45.0))
    return "azimuth_jitter_deg must be in [0, 45)";
  if (!target_in_world.allFinite()) return "target_in_world must be finite";
  return "";
}

Rigid3d LookAt(const Eigen::Vector3d& center_in_world, const Eigen::Vector3d& target_in_world) {
  const Eigen::Vector3d z = (target_in_world - center_in_world).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();  // looking straight up or down
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d cam_from_world;
  cam_from_world.row(0) = x;
  cam_from_world.row(1) = y;
  cam_from_world.row(2) = z;
  const Eigen::Quaterniond q(cam_from_world);
  return Rigid3d(q.normalized(), -(q.normalized() * center_in_world));
}

bool ProjectsSafely(const Camera& camera, const Eigen::Vector3d& point_in_cam,
                    Eigen::Vector2d* pixel, double margin_px) {
  if (!(point_in_cam.z() > 1e-3)) return false;
  // The normalised radius of the image corner (undistorted, roughly), with a generous margin.
  const double corner_x = std::max(camera.cx(), camera.width - camera.cx()) / camera.fx();
  const double corner_y = std::max(camera.cy(), camera.height - camera.cy()) / camera.fy();
  const double max_r2 = 1.5 * 1.5 * (corner_x * corner_x + corner_y * corner_y);
  const double nx = point_in_cam.x() / point_in_cam.z(), ny = point_in_cam.y() / point_in_cam.z();
  if (nx * nx + ny * ny > max_r2) return false;
  ProjectPointInCamera(camera.intrinsics.data(), point_in_cam.data(), pixel->data());
  return camera.InImage(*pixel, margin_px);
}

Rig GenerateSyntheticRig(const SyntheticRigOptions& options, uint64_t seed) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "SyntheticRigOptions: " + problem);
  Rng rng = Rng::Stream(seed, "rig");
  Rig rig;
  for (int i = 0; i < options.num_cameras; ++i) {
    const double azimuth = (options.azimuth_offset_deg + 360.0 * i / options.num_cameras +
                            rng.Uniform(-1.0, 1.0) * options.azimuth_jitter_deg) *
                           kDeg;
    const double radius = options.ring_radius_m + rng.Uniform(-1.0, 1.0) * options.radius_jitter_m;
    const double height = (i % 2 == 0) ? options.height_high_m : options.height_low_m;
    const Eigen::Vector3d center(options.target_in_world.x() + radius * std::cos(azimuth),
                                 options.target_in_world.y() + radius * std::sin(azimuth), height);
    Rigid3d cam_from_world = LookAt(center, options.target_in_world);
    // Jitter in the camera frame: pitch about x, yaw about y, roll about z.
    const Eigen::Quaterniond jitter =
        Eigen::AngleAxisd(rng.Uniform(-1.0, 1.0) * options.roll_jitter_deg * kDeg,
                          Eigen::Vector3d::UnitZ()) *
        Eigen::AngleAxisd(rng.Uniform(-1.0, 1.0) * options.aim_jitter_deg * kDeg,
                          Eigen::Vector3d::UnitY()) *
        Eigen::AngleAxisd(rng.Uniform(-1.0, 1.0) * options.aim_jitter_deg * kDeg,
                          Eigen::Vector3d::UnitX());
    cam_from_world.rotation = (jitter * cam_from_world.rotation).normalized();
    cam_from_world.translation = -(cam_from_world.rotation * center);

    const double f = rng.Uniform(options.focal_min_px, options.focal_max_px);
    Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
    K(0, 0) = f;
    K(1, 1) = f;
    K(0, 2) = 0.5 * (options.width - 1) + rng.Uniform(-1.0, 1.0) * options.principal_jitter_px;
    K(1, 2) = 0.5 * (options.height - 1) + rng.Uniform(-1.0, 1.0) * options.principal_jitter_px;
    const double k1 = rng.Uniform(options.k1_min, options.k1_max);
    const double k2 = rng.Uniform(0.0, options.k2_max);
    const double p1 = rng.Uniform(-1.0, 1.0) * options.tangential_max;
    const double p2 = rng.Uniform(-1.0, 1.0) * options.tangential_max;
    char name[32];
    std::snprintf(name, sizeof(name), "%02d", i + 1);
    Camera camera = MakeCamera(options.name_prefix + name, options.width, options.height, K,
                               {k1, k2, p1, p2, 0.0}, cam_from_world);
    camera.num_distortion = 5;
    rig.cameras.push_back(camera);
  }
  return rig;
}

}  // namespace hamilton
