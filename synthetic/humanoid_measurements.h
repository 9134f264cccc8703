#pragma once
// What a lab measures on the synthetic humanoid before a session (subject.toml, DESIGN.md: Vicon's
// subject-parameter names, millimetres), taken from its true rest pose, rounded to 0.1 mm as a
// tape and calipers read them:
//   Height                               floor to the top of the head
//   MarkerDiameter                       the capture's markers
//   LeftLegLength, RightLegLength        ASIS -> knee centre -> medial malleolus
//   LeftKneeWidth, LeftAnkleWidth, ...   between the lateral and medial markers, less a marker
//   LeftShoulderOffset, ...              shoulder marker to the shoulder centre, less its radius
//   LeftElbowWidth, ...                  2 x (elbow marker to elbow centre) less a marker
// The widths and offsets are what the anatomical rules of synthetic/humanoid_anatomy.h need, as
// Plug-in Gait's chord constructions need their lab measurements.

#include "core/subject.h"
#include "synthetic/humanoid.h"

namespace hamilton {

// `humanoid` must carry the medial markers (HumanoidOptions::medial_markers).
SubjectMeasurements HumanoidMeasurements(const Humanoid& humanoid, double marker_diameter_m);

}  // namespace hamilton
