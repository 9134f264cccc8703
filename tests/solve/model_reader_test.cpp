#include "solve/model_reader.h"

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

// A two-segment model in the file format of docs/models.md; tests break one thing at a time.
constexpr const char* kValid = R"([model]
name = "tiny"
joint_centres = ["LKJC"]

[[segment]]
name = "Pelvis"
markers = ["LASI", "RASI", "SACR"]
frame = { method = "points", points = ["RASI", "LASI", "SACR"], axes = "YZX", origin = "mid" }

[[segment]]
name = "Thigh"
parent = "Pelvis"
markers = ["LKNE", "LTHI"]
frame = { method = "points", points = ["LKJC", "LHJC", "LKNE"], axes = "ZXiY", origin = "LHJC" }

[[point]]
name = "mid"
method = "midpoint"
of = ["LASI", "RASI"]

[[point]]
name = "LHJC"
method = "davis"
segment = "Pelvis"
side = "left"

[[point]]
name = "LKJC"
method = "chord"
marker = "LKNE"
proximal = "LHJC"
wand = "LTHI"
width = "LeftKneeWidth"

[[angle]]
name = "LHipAngles"
proximal = "Pelvis"
distal = "Thigh"
signs = [-1, -1, -1]
)";

fs::path Write(const std::string& text) {
  const fs::path path = testing::TempDir() / "model.toml";
  std::ofstream(path) << text;
  return path;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The InputError message of reading `text`, or "" when it reads.
std::string ErrorOf(const std::string& text) {
  try {
    ReadModel(Write(text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ModelReader, ReadsAValidModelInDependencyOrder) {
  const Model model = ReadModel(Write(kValid));
  EXPECT_EQ(model.name, "tiny");
  EXPECT_EQ(model.markers.size(), 5u);
  ASSERT_EQ(model.angles.size(), 1u);
  EXPECT_EQ(model.angles[0].sign[1], -1.0);
  // Every node comes after what it uses: the pelvis after "mid", LHJC after the pelvis, the
  // thigh after LKJC.
  auto position = [&model](int node) {
    return std::find(model.order.begin(), model.order.end(), node) - model.order.begin();
  };
  EXPECT_LT(position(model.FindPoint("mid")), position(-1 - model.FindSegment("Pelvis")));
  EXPECT_LT(position(-1 - model.FindSegment("Pelvis")), position(model.FindPoint("LHJC")));
  EXPECT_LT(position(model.FindPoint("LKJC")), position(-1 - model.FindSegment("Thigh")));
}

TEST(ModelReader, UnknownMarkerNamesFileTableAndLine) {
  const std::string e = ErrorOf(Replace(kValid, "wand = \"LTHI\"", "wand = \"LTHIGH\""));
  EXPECT_NE(e.find("model.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("[[point]] LKJC (line 27)"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown marker or point 'LTHIGH'"), std::string::npos) << e;
}

TEST(ModelReader, CycleAmongPointsIsAnError) {
  // LHJC from LKJC and LKJC from LHJC.
  const std::string text =
      Replace(kValid, "method = \"davis\"\nsegment = \"Pelvis\"\nside = \"left\"",
              "method = \"midpoint\"\nof = [\"LKJC\"]");
  const std::string e = ErrorOf(text);
  EXPECT_NE(e.find("cycle"), std::string::npos) << e;
  EXPECT_NE(e.find("LHJC"), std::string::npos) << e;
}

TEST(ModelReader, CycleInTheSegmentTreeIsAnError) {
  std::string text =
      Replace(kValid, "name = \"Pelvis\"\n", "name = \"Pelvis\"\nparent = \"Thigh\"\n");
  text += "\n[[segment]]\nname = \"Root\"\nframe = { method = \"like\", like = \"Pelvis\" }\n";
  const std::string e = ErrorOf(text);
  EXPECT_NE(e.find("cycle in the segment tree"), std::string::npos) << e;
}

TEST(ModelReader, MissingFrameDefinitionIsAnError) {
  const std::string e = ErrorOf(Replace(
      kValid,
      "frame = { method = \"points\", points = [\"LKJC\", \"LHJC\", \"LKNE\"], axes = \"ZXiY\", "
      "origin = \"LHJC\" }\n",
      ""));
  EXPECT_NE(e.find("[[segment]] 2.frame"), std::string::npos) << e;
  EXPECT_NE(e.find("missing frame definition"), std::string::npos) << e;
}

TEST(ModelReader, UnknownMethodAndMeasurementAreErrors) {
  EXPECT_NE(
      ErrorOf(Replace(kValid, "method = \"chord\"", "method = \"cord\"")).find("unknown method"),
      std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kValid, "LeftKneeWidth", "LeftKneeWidht")).find("unknown measurement"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(kValid, "axes = \"ZXiY\"", "axes = \"ZZY\"")).find("axes"),
            std::string::npos);
}

TEST(ModelReader, ReadsJointLimitsAndRejectsBadOnes) {
  const std::string thigh_frame = "origin = \"LHJC\" }\n";
  const auto with = [&](const std::string& limits) {
    return Replace(kValid, thigh_frame, thigh_frame + "limits = " + limits + "\n");
  };
  const Model model = ReadModel(
      Write(with("{ sequence = \"YXZ\", min_deg = [-20, -30, -40], max_deg = [120, 30, 40] }")));
  const ModelSegment& thigh = model.segments[model.FindSegment("Thigh")];
  ASSERT_TRUE(thigh.limits.has_value());
  EXPECT_EQ(thigh.limits->sequence, "YXZ");
  EXPECT_DOUBLE_EQ(thigh.limits->min_deg[0], -20.0);
  EXPECT_DOUBLE_EQ(thigh.limits->max_deg[2], 40.0);
  EXPECT_FALSE(model.segments[model.FindSegment("Pelvis")].limits.has_value());

  const std::string inverted = ErrorOf(with("{ min_deg = [10, 0, 0], max_deg = [0, 0, 0] }"));
  EXPECT_NE(inverted.find("model.toml"), std::string::npos) << inverted;
  EXPECT_NE(inverted.find("min_deg"), std::string::npos) << inverted;
  EXPECT_NE(ErrorOf(with("{ sequence = \"YXY\" }")).find("Tait-Bryan"), std::string::npos);
  EXPECT_NE(ErrorOf(with("{ max_deg = [190, 0, 0] }")).find("180"), std::string::npos);
  // The root has no joint to limit.
  const std::string root =
      ErrorOf(Replace(kValid, "origin = \"mid\" }\n", "origin = \"mid\" }\nlimits = { }\n"));
  EXPECT_NE(root.find("joint to limit"), std::string::npos) << root;
}

TEST(ModelReader, ReadsSwingTwistLimitsAndRejectsBadOnes) {
  const std::string thigh_frame = "origin = \"LHJC\" }\n";
  const auto with = [&](const std::string& limits) {
    return Replace(kValid, thigh_frame, thigh_frame + "limits = " + limits + "\n");
  };
  const Model model =
      ReadModel(Write(with("{ swing_deg = 70, twist_deg = [-40, 30], twist_axis = \"y\" }")));
  const ModelSegment& thigh = model.segments[model.FindSegment("Thigh")];
  ASSERT_TRUE(thigh.limits.has_value());
  EXPECT_TRUE(thigh.limits->swing_twist);
  EXPECT_DOUBLE_EQ(thigh.limits->swing_deg, 70.0);
  EXPECT_DOUBLE_EQ(thigh.limits->twist_deg[0], -40.0);
  EXPECT_DOUBLE_EQ(thigh.limits->twist_deg[1], 30.0);
  EXPECT_EQ(thigh.limits->twist_axis, 1);
  const Model cone_only = ReadModel(Write(with("{ swing_deg = 90 }")));
  const ModelJointLimit& cone = *cone_only.segments[cone_only.FindSegment("Thigh")].limits;
  EXPECT_EQ(cone.twist_axis, 2);  // z, the long axis of Plug-in Gait's segments, by default
  EXPECT_DOUBLE_EQ(cone.twist_deg[1], 180.0);

  const std::string mixed = ErrorOf(with("{ swing_deg = 70, min_deg = [0, 0, 0] }"));
  EXPECT_NE(mixed.find("model.toml"), std::string::npos) << mixed;
  EXPECT_NE(mixed.find("swing-twist"), std::string::npos) << mixed;
  EXPECT_NE(ErrorOf(with("{ swing_deg = 0 }")).find("swing_deg"), std::string::npos);
  EXPECT_NE(ErrorOf(with("{ swing_deg = 70, twist_deg = [30, -40] }")).find("twist_deg"),
            std::string::npos);
  EXPECT_NE(ErrorOf(with("{ swing_deg = 70, twist_deg = [-40] }")).find("twist_deg"),
            std::string::npos);
  EXPECT_NE(ErrorOf(with("{ swing_deg = 70, twist_axis = \"-z\" }")).find("twist_axis"),
            std::string::npos);
}

TEST(ModelReader, ReadsTheChordsRotationOffset) {
  const std::string chord = "width = \"LeftKneeWidth\"\n";
  const Model model = ReadModel(
      Write(Replace(kValid, chord, chord + "rotate = \"LeftThighRotation\"\nrotate_sign = -1\n")));
  const ModelPoint& kjc = model.points[model.FindPoint("LKJC")];
  EXPECT_EQ(kjc.rotate_parameter, "LeftThighRotation");
  EXPECT_EQ(kjc.rotate_sign, -1.0);
  EXPECT_NE(ErrorOf(Replace(kValid, chord, chord + "rotate = \"LeftThighRotashun\"\n"))
                .find("unknown measurement"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf(Replace(kValid, chord, chord + "rotate = \"LeftThighRotation\"\nrotate_sign = 2\n"))
          .find("rotate_sign"),
      std::string::npos);
}

TEST(ModelReader, ShippedModelsAreFoundByName) {
  const Model full = LoadModel("cgm1");
  const Model lower = LoadModel("cgm1-lower");
  EXPECT_EQ(full.name, "cgm1");
  EXPECT_EQ(lower.name, "cgm1-lower");
  EXPECT_EQ(lower.markers.size(), 16u);
  EXPECT_EQ(full.markers.size(), 34u);  // the 35 of Plug-in Gait's files but RBAK
  EXPECT_EQ(lower.angles.size(), 10u);
  EXPECT_EQ(full.angles.size(), 24u);
  EXPECT_THROW(LoadModel("no-such-model"), InputError);
  const Model humanoid = LoadModel("humanoid");
  EXPECT_EQ(humanoid.segments.size(), 22u);
  EXPECT_EQ(humanoid.markers.size(), 45u);
  EXPECT_EQ(humanoid.template_markers.size(), 45u);
  EXPECT_DOUBLE_EQ(humanoid.template_height_m, 1.765);
}

// A rest-pose model: world frames, the interpolate and harrington methods, a marker template.
constexpr const char* kRestPose = R"([model]
name = "rest"

[[segment]]
name = "pelvis"
markers = ["LASI", "RASI", "LPSI", "RPSI"]
frame = { method = "world", origin = "mid" }

[[segment]]
name = "thigh"
parent = "pelvis"
markers = ["LKNE"]
frame = { method = "world", origin = "LHJC" }

[[point]]
name = "LHJC"
method = "harrington"
pelvis = ["LASI", "RASI", "LPSI", "RPSI"]
side = "left"

[[point]]
name = "mid"
method = "interpolate"
from = "LHJC"
to = "LKNE"
fraction = 0.25

[template]
height_m = 1.7

[template.markers]
LASI = [-0.1, 0.1, 1.0]
RASI = [0.1, 0.1, 1.0]
LPSI = [-0.05, -0.1, 1.0]
RPSI = [0.05, -0.1, 1.0]
LKNE = [-0.1, 0.0, 0.5]
)";

TEST(ModelReader, ReadsRestPoseModelsAndTheirTemplate) {
  const Model model = ReadModel(Write(kRestPose));
  EXPECT_EQ(model.segments[1].frame.method, FrameMethod::kWorld);
  const ModelPoint& hip = model.points[model.FindPoint("LHJC")];
  EXPECT_EQ(hip.method, PointMethod::kHarrington);
  EXPECT_TRUE(hip.left);
  EXPECT_EQ(hip.inputs.size(), 4u);
  EXPECT_DOUBLE_EQ(model.points[model.FindPoint("mid")].fraction, 0.25);
  ASSERT_EQ(model.template_markers.size(), 5u);
  EXPECT_EQ(model.template_markers[4].first, "LKNE");
  EXPECT_DOUBLE_EQ(model.template_markers[4].second.z(), 0.5);
}

TEST(ModelReader, BadRestPoseEntriesAreErrors) {
  std::string e = ErrorOf(Replace(kRestPose, "fraction = 0.25", "fraction = 1.5"));
  EXPECT_NE(e.find("fraction"), std::string::npos) << e;
  e = ErrorOf(Replace(kRestPose, "LKNE = [-0.1, 0.0, 0.5]\n", ""));
  EXPECT_NE(e.find("LKNE"), std::string::npos) << e;
  EXPECT_NE(e.find("template"), std::string::npos) << e;
  e = ErrorOf(Replace(kRestPose, "pelvis = [\"LASI\", \"RASI\", \"LPSI\", \"RPSI\"]",
                      "pelvis = [\"LASI\", \"RASI\"]"));
  EXPECT_NE(e.find("want 4 names"), std::string::npos) << e;
}

}  // namespace
}  // namespace hamilton
