#pragma once
// What Plug-in Gait's subject calibration computes from the static trial besides the hip centres:
// the static offsets of the segments whose frame asks for one (static_offset = "foot" or "head"
// in the model file), and a per-marker check of how rigidly the markers moved with their segments
// over the static frames.

#include <string>
#include <vector>

#include "core/trajectories.h"
#include "solve/cgm1_calibration.h"
#include "solve/cgm1_subject.h"
#include "solve/marker_frame.h"
#include "solve/model.h"

namespace hamilton {

// From the static trial's mean marker positions. Foot: the rotation from the uncorrected foot
// (toe -> ankle centre, y along the shank's flexion axis) to the anatomical foot (toe -> heel; the
// heel moved to the toe's height plus the sole delta for a flat foot), kept as R_y(a) R_x(b) of
// its YXZ Euler angles (Cgm1Side::foot_offset; static_plantar_flexion_rad = -a and
// static_rotation_offset_rad = -b on the left, b on the right, Vicon's signs). Head: its pitch
// to a level head (applied when subject->head_flat). Records them in summary->computed.
void ComputeCgm1StaticOffsets(const Model& model, const PointSet& means, const std::string& file,
                              Cgm1Subject* subject, Cgm1CalibrationSummary* summary);

// The pitch (about the head's y axis) from `head_axes` to a level head with the same y axis.
double Cgm1HeadOffset(const Eigen::Matrix3d& head_axes);

// Per segment marker: the RMS and largest distance, over frames [first, last], between the
// marker and its mean position in its segment's frame.
std::vector<MarkerResidual> Cgm1StaticResiduals(const Model& model, const MarkerTrajectories& trial,
                                                const MarkerIndex& index,
                                                const Cgm1Subject& subject, int first, int last);

}  // namespace hamilton
