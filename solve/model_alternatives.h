#pragma once
// A model as one trial's markers use it: where the trial has an alternative marker (a point's
// `or_marker`, docs/models.md; Plug-in Gait's single sacral marker SACR for LPSI and RPSI), that
// marker joins its segment, and the markers it stands in for leave the segment when the trial
// lacks all of them. What needs the model's marker list (the static check, the rigid skeleton,
// the labels a solve keeps) then asks for the markers this trial can give.

#include "solve/marker_frame.h"
#include "solve/model.h"

namespace hamilton {

// `model` with its alternatives resolved for the trial indexed by `trial`; `model` itself when
// the trial has none of its alternative markers.
Model ModelForTrial(const Model& model, const MarkerIndex& trial);

}  // namespace hamilton
