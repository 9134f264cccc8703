#include "solve/model_template.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "solve/model_reader.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

TEST(ModelTemplate, ScalesTheTemplateByTheSubjectsHeight) {
  const Model model = LoadModel("humanoid");
  const Skeleton skeleton = TemplateSkeleton(model, 1.9);
  EXPECT_EQ(skeleton.Check(), "");
  ASSERT_EQ(skeleton.segments.size(), 1u);
  ASSERT_EQ(skeleton.markers.size(), model.markers.size());
  const double scale = 1.9 / model.template_height_m;
  for (size_t m = 0; m < skeleton.markers.size(); ++m) {
    EXPECT_EQ(skeleton.markers[m].name, model.template_markers[m].first);
    EXPECT_MATRIX_NEAR(skeleton.markers[m].offset_in_segment,
                       scale * model.template_markers[m].second, 1e-12);
  }
}

TEST(ModelTemplate, AModelWithoutTemplateNamesItsFile) {
  const Model model = LoadModel("cgm1-lower");
  try {
    TemplateSkeleton(model, 1.8);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cgm1-lower.toml"), std::string::npos) << e.what();
  }
  EXPECT_THROW(TemplateSkeleton(LoadModel("humanoid"), 3.0), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
