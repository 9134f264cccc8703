#pragma once
// What each C3D point is: a marker, or one of the model outputs that Vicon Nexus (Plug-in Gait) and
// other tools store as POINT entries beside the markers. Angles, forces, moments, powers (and
// scalars, reactions) are listed by name in POINT:ANGLES, POINT:FORCES, ... (the parameters that
// POINT:TYPE_GROUPS names, or these six when it is absent); segment frames are the quadruples
// <prefix>O, <prefix>A, <prefix>L, <prefix>P (origin, anterior, lateral, proximal) that Plug-in
// Gait writes for every segment; the centre of mass is CentreOfMass / CentreOfMassFloor. Everything
// else is a marker. Labels are compared without a subject prefix ("Subject:LHipAngles").

#include <string>
#include <vector>

#include "core/io/c3d.h"

namespace hamilton {

enum class C3dPointKind {
  kMarker,
  kAngle,
  kForce,
  kMoment,
  kPower,
  kScalar,
  kReaction,
  kSegmentFrame,
  kCentreOfMass
};

// A plural, lower-case name for counts ("markers", "angles", "segment-frame points", ...).
const char* C3dPointKindName(C3dPointKind kind);

// One kind per entry of file.PointLabels(), in the same order.
std::vector<C3dPointKind> ClassifyC3dPoints(const C3dFile& file);

// The indices of the points that are markers (kind kMarker), in file order.
std::vector<int> C3dMarkerIndices(const C3dFile& file);

// The label without a "Subject:" prefix.
std::string WithoutSubjectPrefix(const std::string& label);

}  // namespace hamilton
