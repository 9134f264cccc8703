#include "solve/harrington_hip.h"

#include <Eigen/Geometry>

namespace hamilton {

Eigen::Vector3d HarringtonHipCentre(const PelvisMarkers& p, bool left) {
  const Eigen::Vector3d mid_asis = (p.lasi + p.rasi) / 2.0;
  const Eigen::Vector3d mid_psis = (p.lpsi + p.rpsi) / 2.0;
  const Eigen::Vector3d to_right = (p.rasi - p.lasi).normalized();
  const Eigen::Vector3d back_to_front = mid_asis - mid_psis;
  const Eigen::Vector3d anterior =
      (back_to_front - back_to_front.dot(to_right) * to_right).normalized();
  const Eigen::Vector3d superior = to_right.cross(anterior);
  const double width_mm = (p.rasi - p.lasi).norm() * 1e3;
  const double depth_mm = back_to_front.norm() * 1e3;
  const double lateral_mm = 0.33 * width_mm + 7.3;
  const double anterior_mm = -0.24 * depth_mm - 9.9;
  const double superior_mm = -0.30 * width_mm - 10.9;
  return mid_asis + 1e-3 * ((left ? -lateral_mm : lateral_mm) * to_right + anterior_mm * anterior +
                            superior_mm * superior);
}

}  // namespace hamilton
