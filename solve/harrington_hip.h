#pragma once
// The Harrington et al. (2007) hip joint centre regression from the four pelvis markers: pelvis
// width PW = |LASI - RASI| and depth PD = |mid-ASIS - mid-PSIS|, in the pelvis frame (origin
// mid-ASIS; medio-lateral axis along LASI -> RASI; anterior axis in the plane of the ASIS and the
// mid-PSIS; superior axis completing a right-handed frame), millimetres:
//   lateral = 0.33 PW + 7.3,  anterior = -0.24 PD - 9.9,  superior = -0.30 PW - 10.9
// (J Biomech 40:595-602, the regression on pelvis width and depth only). Metres in and out, world
// frame (or any frame the markers share).

#include <Eigen/Core>

namespace hamilton {

struct PelvisMarkers {
  Eigen::Vector3d lasi, rasi, lpsi, rpsi;
};

// The hip centre of the left (`left` true) or right side; NaN when the markers are degenerate.
Eigen::Vector3d HarringtonHipCentre(const PelvisMarkers& pelvis, bool left);

}  // namespace hamilton
