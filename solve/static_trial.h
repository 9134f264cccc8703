#pragma once
// What every model's subject calibration reads from a static trial: the frames it uses, the
// markers the model needs, their mean positions, and the geometry the measurement regressions use.

#include <string>
#include <vector>

#include "core/trajectories.h"
#include "solve/cgm1_calibration.h"
#include "solve/cgm1_measurements.h"
#include "solve/marker_frame.h"

namespace hamilton {

// The last static frame used (options.last_frame, or the trial's last); InputError naming `file`
// when no frame is left.
int StaticLastFrame(const MarkerTrajectories& trial, const Cgm1CalibrationOptions& options,
                    const std::string& file);

// "a, b, c": names for a message.
std::string JoinNames(const std::vector<std::string>& names);

// InputError(file, "POINT:LABELS") naming the markers of `needed` the trial lacks.
void CheckStaticMarkers(const MarkerIndex& index, const std::vector<std::string>& needed,
                        const std::string& file);

// Each marker's mean over the valid samples of frames [first, last], world, metres.
PointSet StaticMeanPoints(const MarkerTrajectories& trial, const MarkerIndex& index, int first,
                          int last);

// Inter-ASIS distance and leg lengths (ASIS -> KNE -> ANK) of the mean positions, where the
// markers exist.
StaticGeometry MeasureStaticGeometry(const PointSet& means);

}  // namespace hamilton
