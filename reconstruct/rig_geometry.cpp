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
      geometry.essential[static_cast<size_t>(a) * n + b] = EssentialMatrix(b_from_a);
    }
  return geometry;
}

}  // namespace hamilton
