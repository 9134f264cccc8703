#pragma once
// The anatomical rules the synthetic humanoid is built to: its joint centres follow from its
// markers as its model (solve/models/humanoid.toml, docs/models.md) defines them, so that a
// subject calibration that knows the rules and the lab measurements (humanoid_measurements.h) can
// find them, as a real lab's model finds a real subject's. The rules are written here again, not
// shared with solve/: synthetic code never shares estimation code with the stages it feeds.
//
//   hips (thigh_*)      Harrington (2007): pelvis width and depth from LASI, RASI, LPSI, RPSI
//   pelvis (the root)   the mean of LASI, RASI, LPSI, RPSI
//   thorax              the mean of C7, T10, CLAV, STRN
//   spine_lower/upper   1/3 and 2/3 of the way from the pelvis origin to the thorax origin
//   neck                midway between C7 and CLAV
//   head                midway between the neck and the mean of the four head markers
//   clavicle_*          a tenth of the way from the neck to the shoulder marker
//   upperarm_* (shldr)  kShoulderDropM straight below the shoulder marker (LSHO), T-pose
//   forearm_* (elbow)   kElbowDropM straight below the elbow marker (LELB)
//   hand_* (wrist)      midway between LWRA and LWRB
//   shank_* (knee)      midway between LKNE and LKNM (the medial marker is placed by this rule)
//   foot_* (ankle)      midway between LANK and LMED (likewise)
//   toes_*              kToeDepthM straight below the toe marker (LTOE)
// Positions are world rest positions (T-pose, Z up), metres, keyed by segment name (a joint
// centre is its segment's origin) and by marker name.

#include <map>
#include <string>

#include <Eigen/Core>

namespace hamilton {

using NamedPoints = std::map<std::string, Eigen::Vector3d>;

// Nominal depths of the rules at scale 1 (the humanoid scales the first two with its size; the
// toe depth, skin and marker above the metatarsal heads, does not scale).
constexpr double kShoulderDropM = 0.07;
constexpr double kElbowDropM = 0.045;
constexpr double kToeDepthM = 0.04;

// Adds the medial markers (LKNM, RKNM, LMED, RMED) that mirror the lateral ones through the knee
// and ankle centres of `joints`.
void PlaceMedialMarkers(const NamedPoints& joints, NamedPoints* markers);

// Overwrites the joint centres of `joints` that the rules above give, from `markers` (which must
// hold the Plug-in Gait markers); `scale` scales the shoulder and elbow drops.
void PlaceJointsFromMarkers(const NamedPoints& markers, double scale, NamedPoints* joints);

}  // namespace hamilton
