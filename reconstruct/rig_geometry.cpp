#include "reconstruct/rig_geometry.h"

namespace hamilton {

RigGeometry ComputeRigGeometry(const Rig& rig) {
  const int n = static_cast<int>(rig.cameras.size());
  RigGeometry geometry;
  geometry.essential.assign(static_cast<size_t>(n) * n, Eigen::Matrix3d::Zero());
  for (const Camera& camera : rig.cameras) {
    geometry.centers_in_world.push_back(camera.CenterInWorld());
    geometry.rotations.push_back(camera.cam_from_world.RotationMatrix());
    geometry.translations.push_back(camera.cam_from_world.translation);
  }
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const Rigid3d b_from_a =
          rig.cameras[b].cam_from_world * rig.cameras[a].cam_from_world.Inverse();
      const Eigen::Vector3d& t = b_from_a.translation;
      Eigen::Matrix3d cross;
      cross << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
      geometry.essential[static_cast<size_t>(a) * n + b] = cross * b_from_a.RotationMatrix();
    }
  return geometry;
}

}  // namespace hamilton
