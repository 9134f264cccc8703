#include "solve/model_template.h"

#include "core/error.h"

namespace hamilton {

Skeleton TemplateSkeleton(const Model& model, double height_m) {
  CheckInput(!model.template_markers.empty(), model.file, "[template]",
             "the model has no marker template to label an unlabelled static take with (give "
             "the static trial labelled, as a C3D or TRC file)");
  CheckArgument(height_m > 0.5 && height_m < 2.5,
                "TemplateSkeleton: height must be in (0.5, 2.5) m");
  Skeleton skeleton;
  skeleton.name = model.name + " template";
  skeleton.segments.push_back(Segment{"template", -1, Eigen::Vector3d::Zero()});
  const double scale = height_m / model.template_height_m;
  for (const auto& [name, position] : model.template_markers)
    skeleton.markers.push_back(MarkerAttachment{name, 0, scale * position});
  return skeleton;
}

}  // namespace hamilton
