#include "core/io/subject_io.h"

#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

fs::path Write(const std::string& name, const std::string& text) {
  const fs::path path = testing::TempDir() / name;
  std::ofstream(path) << text;
  return path;
}

std::string ErrorOf(const fs::path& path) {
  try {
    ReadSubjectFile(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SubjectIo, ReadsSubjectTomlNumbersAndBooleans) {
  const fs::path path = Write("subject.toml",
                              "[subject]\nMarkerDiameter = 14.0\nLeftLegLength = 920\n"
                              "FlatFoot = true\n");
  const SubjectMeasurements m = ReadSubjectFile(path);
  EXPECT_EQ(m.Get("MarkerDiameter"), 14.0);
  EXPECT_EQ(m.Get("LeftLegLength"), 920.0);
  EXPECT_EQ(m.Get("FlatFoot"), 1.0);
  EXPECT_EQ(m.Find("LeftLegLength")->source, path.string());
  EXPECT_FALSE(m.Get("RightLegLength").has_value());
}

TEST(SubjectIo, SubjectTomlValueThatIsNotANumberNamesKeyAndLine) {
  const std::string e =
      ErrorOf(Write("subject.toml", "[subject]\nHeight = 1780.0\nLeftLegLength = \"long\"\n"));
  EXPECT_NE(e.find("[subject].LeftLegLength (line 3)"), std::string::npos) << e;
  EXPECT_NE(ErrorOf(Write("no_table.toml", "Height = 1.0\n")).find("[subject]"), std::string::npos);
}

TEST(SubjectIo, ReadsVskParameters) {
  const fs::path path = Write("subject.vsk",
                              "<?xml version=\"1.0\"?>\n<KinematicModel>\n<Parameters>\n"
                              "  <Parameter NAME=\"LeftLegLength\" VALUE=\"905\" PRIOR=\"0\"/>\n"
                              "  <Parameter NAME=\"MarkerDiameter\" VALUE=\"14\"/>\n"
                              "  <Parameter NAME=\"RightStaticPlantFlex\"/>\n"
                              "</Parameters>\n</KinematicModel>\n");
  const SubjectMeasurements m = ReadSubjectFile(path);
  EXPECT_EQ(m.Get("LeftLegLength"), 905.0);
  EXPECT_EQ(m.Get("MarkerDiameter"), 14.0);
  EXPECT_FALSE(m.Get("RightStaticPlantFlex").has_value());  // no VALUE: left to the model
}

TEST(SubjectIo, VskValueThatIsNotANumberNamesTheLine) {
  const std::string e = ErrorOf(
      Write("bad.vsk",
            "<Parameters>\n\n<Parameter NAME=\"LeftKneeWidth\" VALUE=\"10x\"/>\n</Parameters>\n"));
  EXPECT_NE(e.find("bad.vsk: line 3"), std::string::npos) << e;
  EXPECT_NE(e.find("LeftKneeWidth"), std::string::npos) << e;
}

TEST(SubjectIo, ProcessingGroupUsesViconNamesAndTheFirstOfDuplicates) {
  C3dFile file;
  file.Set("PROCESSING", C3dParameter::Floats("LLegLength", {800.0f}));
  file.Set("PROCESSING", C3dParameter::Floats("InterAsisDistance", {199.5f}));
  file.Set("PROCESSING", C3dParameter::Floats("RAsisTrocanterDistance", {54.5f}));
  // Vicon files may list a parameter twice in PROCESSING; the first counts.
  file.FindGroup("PROCESSING")->parameters.push_back(C3dParameter::Floats("LLegLength", {0.0f}));
  const SubjectMeasurements m = SubjectFromC3dProcessing(file, "static.c3d");
  EXPECT_EQ(m.Get("LeftLegLength"), 800.0);
  EXPECT_EQ(m.Get("InterAsisDistance"), 199.5);
  EXPECT_EQ(m.Get("RightAsisTrocanterDistance"), 54.5);
  EXPECT_EQ(m.Find("LeftLegLength")->source, "PROCESSING of static.c3d");
  EXPECT_TRUE(SubjectFromC3dProcessing(C3dFile{}, "x").values.empty());
}

TEST(SubjectIo, WriteSubjectTomlReadsBackExactly) {
  SubjectMeasurements m;
  m.Set("Height", 1742.3, "lab");
  m.Set("MarkerDiameter", 14.0, "lab");
  m.Set("LeftKneeWidth", 0.1 + 0.2, "lab");  // not a short decimal
  const fs::path path = testing::TempDir() / "subject.toml";
  WriteSubjectToml(path, m, "measured");
  const SubjectMeasurements back = ReadSubjectToml(path);
  ASSERT_EQ(back.values.size(), 3u);
  for (const auto& [name, value] : m.values) EXPECT_EQ(*back.Get(name), value.value) << name;
}

TEST(SubjectIo, MergeFallbackKeepsTheFirstSource) {
  SubjectMeasurements a, b;
  a.Set("LeftLegLength", 900.0, "subject.toml");
  b.Set("LeftLegLength", 800.0, "PROCESSING");
  b.Set("RightLegLength", 801.0, "PROCESSING");
  a.MergeFallback(b);
  EXPECT_EQ(a.Get("LeftLegLength"), 900.0);
  EXPECT_EQ(a.Get("RightLegLength"), 801.0);
  EXPECT_EQ(ViconNameFromProcessing("LKneeWidth"), "LeftKneeWidth");
  EXPECT_EQ(ViconNameFromProcessing("Bodymass"), "Bodymass");
}

}  // namespace
}  // namespace hamilton
