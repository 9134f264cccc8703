#pragma once
// A model's nominal marker template ([template], docs/models.md) as a skeleton that labels an
// unlabelled static take (reconstruct/labelling.h fits a skeleton's rest-pose markers to the
// static pose): one segment, every marker at its template position scaled by the subject's height
// over the template's, about the floor point at the origin. A generic body, as a lab's software
// labels a static trial with a generic template before the subject is calibrated.

#include "core/skeleton.h"
#include "solve/model.h"

namespace hamilton {

// InputError naming the model file when it has no [template]; std::invalid_argument for a height
// outside (0.5, 2.5) metres.
Skeleton TemplateSkeleton(const Model& model, double height_m);

}  // namespace hamilton
