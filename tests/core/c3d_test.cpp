// C3D reader and writer against the real files of ../shared/data/c3d and their golden values.

#include "core/io/c3d.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/io/c3d_internal.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> AllC3dFiles(const fs::path& root) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (entry.is_regular_file() && ext == ".c3d") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The number after "key": inside the object "object": of a small flat JSON file (the golden values
// file has no nesting beyond one level), so that the test needs no JSON library.
double JsonNumber(const std::string& json, const std::string& object, const std::string& key) {
  const size_t begin = json.find("\"" + object + "\"");
  EXPECT_NE(begin, std::string::npos) << object;
  const size_t end = json.find('}', begin);
  const size_t at = json.find("\"" + key + "\"", begin);
  EXPECT_TRUE(at != std::string::npos && at < end) << object << "." << key;
  const size_t colon = json.find(':', at);
  return std::strtod(json.c_str() + colon + 1, nullptr);
}

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void ExpectSameParameters(const C3dFile& a, const C3dFile& b, const std::string& what) {
  ASSERT_EQ(a.groups.size(), b.groups.size()) << what;
  for (size_t g = 0; g < a.groups.size(); ++g) {
    const C3dGroup& ga = a.groups[g];
    const C3dGroup& gb = b.groups[g];
    EXPECT_EQ(ga.name, gb.name) << what;
    EXPECT_EQ(ga.id, gb.id) << what;
    EXPECT_EQ(ga.locked, gb.locked) << what;
    EXPECT_EQ(ga.description, gb.description) << what;
    ASSERT_EQ(ga.parameters.size(), gb.parameters.size()) << what << " " << ga.name;
    for (size_t i = 0; i < ga.parameters.size(); ++i) {
      const C3dParameter& pa = ga.parameters[i];
      const C3dParameter& pb = gb.parameters[i];
      const std::string where = what + " " + ga.name + ":" + pa.name;
      EXPECT_EQ(pa.name, pb.name) << where;
      // The writer sets DATA_START pointers from its own layout.
      if (pa.name == "DATA_START") continue;
      EXPECT_EQ(pa.name, pb.name) << where;
      EXPECT_EQ(pa.locked, pb.locked) << where;
      EXPECT_EQ(pa.type, pb.type) << where;
      EXPECT_EQ(pa.dimensions, pb.dimensions) << where;
      EXPECT_EQ(pa.bytes, pb.bytes) << where;
      EXPECT_EQ(pa.ints, pb.ints) << where;
      EXPECT_EQ(pa.description, pb.description) << where;
      ASSERT_EQ(pa.floats.size(), pb.floats.size()) << where;
      for (size_t k = 0; k < pa.floats.size(); ++k)
        EXPECT_TRUE(pa.floats[k] == pb.floats[k] ||
                    (std::isnan(pa.floats[k]) && std::isnan(pb.floats[k])))
            << where << "[" << k << "]";
    }
  }
}

bool SameFloat(float a, float b) { return a == b || (std::isnan(a) && std::isnan(b)); }

void ExpectSameData(const C3dFile& a, const C3dFile& b, const std::string& what) {
  EXPECT_EQ(a.processor, b.processor) << what;
  EXPECT_EQ(a.scale, b.scale) << what;
  EXPECT_EQ(a.frame_rate_hz, b.frame_rate_hz) << what;
  EXPECT_EQ(a.first_frame, b.first_frame) << what;
  EXPECT_EQ(a.max_interpolation_gap, b.max_interpolation_gap) << what;
  EXPECT_EQ(a.num_frames, b.num_frames) << what;
  EXPECT_EQ(a.num_points, b.num_points) << what;
  EXPECT_EQ(a.num_analog_channels, b.num_analog_channels) << what;
  EXPECT_EQ(a.analog_samples_per_frame, b.analog_samples_per_frame) << what;
  ASSERT_EQ(a.events.size(), b.events.size()) << what;
  for (size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].time_s, b.events[i].time_s) << what;
    EXPECT_EQ(a.events[i].label, b.events[i].label) << what;
    EXPECT_EQ(a.events[i].displayed, b.events[i].displayed) << what;
  }
  ASSERT_EQ(a.points.size(), b.points.size()) << what;
  size_t mismatches = 0;
  for (size_t i = 0; i < a.points.size(); ++i) {
    const C3dPoint& p = a.points[i];
    const C3dPoint& q = b.points[i];
    const bool same = p.Valid() == q.Valid() && p.residual == q.residual &&
                      p.camera_mask == q.camera_mask &&
                      (!p.Valid() || (p.x == q.x && p.y == q.y && p.z == q.z));
    if (!same && mismatches++ < 5) ADD_FAILURE() << what << ": point sample " << i << " differs";
  }
  ASSERT_EQ(a.analog.size(), b.analog.size()) << what;
  for (size_t i = 0; i < a.analog.size(); ++i)
    if (!SameFloat(a.analog[i], b.analog[i]) && mismatches++ < 5)
      ADD_FAILURE() << what << ": analog sample " << i << " differs";
  EXPECT_EQ(a.trailing_data, b.trailing_data) << what;
}

TEST(C3d, EveryRealFileReads) {
  HAMILTON_REQUIRE_SHARED(root, "c3d");
  const std::vector<fs::path> files = AllC3dFiles(root);
  ASSERT_GE(files.size(), 30u);
  for (const fs::path& path : files) {
    SCOPED_TRACE(path.string());
    C3dFile file;
    ASSERT_NO_THROW(file = ReadC3d(path));
    EXPECT_EQ(file.points.size(), static_cast<size_t>(file.num_frames) * file.num_points);
    EXPECT_GT(file.num_frames, 0);
    const MarkerTrajectories t = ReadC3dTrajectories(path);
    EXPECT_EQ(t.num_frames, file.num_frames);
    EXPECT_EQ(t.num_markers(), file.num_points);
    EXPECT_GT(t.rate_hz, 0.0);
  }
}

TEST(C3d, ViconGoldenValues) {
  HAMILTON_REQUIRE_SHARED(path, "c3d/ezc3d/Vicon.c3d");
  HAMILTON_REQUIRE_SHARED(json_path, "c3d/ezc3d/ezc3d_expected_values.json");
  const std::string json = ReadAll(json_path);
  const C3dFile file = ReadC3d(path);
  EXPECT_EQ(file.num_points, JsonNumber(json, "Vicon.c3d", "nb3dPoints"));
  EXPECT_FLOAT_EQ(file.scale, JsonNumber(json, "Vicon.c3d", "scaleFactor"));
  EXPECT_EQ(file.frame_rate_hz, JsonNumber(json, "Vicon.c3d", "frameRate"));
  EXPECT_EQ(file.num_frames, JsonNumber(json, "Vicon.c3d", "nbFrames"));
  EXPECT_EQ(file.first_frame - 1, JsonNumber(json, "Vicon.c3d", "firstFrame0"));
  EXPECT_EQ(file.num_analog_channels, JsonNumber(json, "Vicon.c3d", "nbAnalogs"));
  EXPECT_EQ(file.analog_samples_per_frame, JsonNumber(json, "Vicon.c3d", "nbAnalogByFrame"));
  EXPECT_EQ(file.num_analog_channels * file.analog_samples_per_frame,
            JsonNumber(json, "Vicon.c3d", "nbAnalogsMeasurement"));
  EXPECT_EQ(file.PointRateHz(), JsonNumber(json, "Vicon.c3d", "point_rate"));
  EXPECT_EQ(file.Find("ANALOG", "RATE")->Number(), JsonNumber(json, "Vicon.c3d", "analog_rate"));
  EXPECT_EQ(file.Find("MANUFACTURER", "COMPANY")->String(), "Vicon");
  EXPECT_EQ(file.Find("MANUFACTURER", "SOFTWARE")->String(), "Vicon Nexus");
  EXPECT_EQ(file.Find("MANUFACTURER", "VERSION_LABEL")->String(), "2.4.0.91647h");
  EXPECT_EQ(file.Point(0, 0).x, JsonNumber(json, "Vicon.c3d", "frame0_point0_x"));
  EXPECT_EQ(file.Point(file.num_frames - 1, 50).z,
            JsonNumber(json, "Vicon.c3d", "lastframe_point50_z"));
  double sum = 0.0;
  for (const C3dPoint& p : file.points)
    if (p.Valid()) sum += double{p.x} + double{p.y} + double{p.z};
  EXPECT_NEAR(sum, JsonNumber(json, "Vicon.c3d", "sum_xyz_valid_points"), 1e-6);
  EXPECT_NEAR(sum, 42506014.918278672, 1e-6);
  // And in metres through the conversion.
  const MarkerTrajectories t = C3dToTrajectories(file);
  EXPECT_NEAR(t.At(0, 0).x(), 44.16278839111328e-3, 1e-12);
  EXPECT_EQ(t.labels.size(), 51u);
}

TEST(C3d, OtherEzc3dGoldenValues) {
  HAMILTON_REQUIRE_SHARED(json_path, "c3d/ezc3d/ezc3d_expected_values.json");
  const std::string json = ReadAll(json_path);
  for (const std::string name : {"Optotrak.c3d", "BTS.c3d", "C3DRotationExample.c3d"}) {
    SCOPED_TRACE(name);
    const C3dFile file = ReadC3d(testing::SharedData("c3d/ezc3d/" + name));
    EXPECT_EQ(file.num_points, JsonNumber(json, name, "nb3dPoints"));
    EXPECT_FLOAT_EQ(file.scale, JsonNumber(json, name, "scaleFactor"));
    EXPECT_EQ(file.frame_rate_hz, JsonNumber(json, name, "frameRate"));
    EXPECT_EQ(file.num_frames, JsonNumber(json, name, "nbFrames"));
  }
  const C3dFile bts = ReadC3d(testing::SharedData("c3d/ezc3d/BTS.c3d"));
  EXPECT_EQ(bts.num_analog_channels, JsonNumber(json, "BTS.c3d", "analog_channels"));
  const C3dFile rotation = ReadC3d(testing::SharedData("c3d/ezc3d/C3DRotationExample.c3d"));
  // ezc3d adds the mandatory FORCE_PLATFORM group when a file lacks it; we keep what the file has.
  EXPECT_EQ(rotation.groups.size() + (rotation.FindGroup("FORCE_PLATFORM") ? 0 : 1),
            JsonNumber(json, "C3DRotationExample.c3d", "nbGroups"));
  EXPECT_EQ(rotation.Find("ROTATION", "USED")->Number(),
            JsonNumber(json, "C3DRotationExample.c3d", "ROTATION_USED"));
  EXPECT_EQ(rotation.Find("ROTATION", "DATA_START")->Number(),
            JsonNumber(json, "C3DRotationExample.c3d", "ROTATION_DATA_START"));
  EXPECT_FALSE(rotation.trailing_data.empty());
  // The Optotrak file is shorter than its header says: the whole frames present are read.
  const C3dFile optotrak = ReadC3d(testing::SharedData("c3d/ezc3d/Optotrak.c3d"));
  EXPECT_FALSE(optotrak.warnings.empty());
}

// Theia3D's ROTATION group: 4x4 matrices (column-major) and a reliability per segment per frame,
// in blocks after the point data that the reader keeps and the writer moves.
double RotationSum(const C3dFile& file, double* frame5_rotation2_z) {
  const int used = static_cast<int>(file.Find("ROTATION", "USED")->Number());
  const int start = static_cast<int>(file.Find("ROTATION", "DATA_START")->Number());
  const size_t offset = static_cast<size_t>(start - file.trailing_block) * 512;
  const size_t count = static_cast<size_t>(file.num_frames) * used * 17;
  EXPECT_LE(offset + count * 4, file.trailing_data.size());
  const uint8_t* data = file.trailing_data.data() + offset;
  const auto element = [&](size_t i) {
    return c3d_internal::DecodeFloat(data + 4 * i, file.processor);
  };
  double sum = 0.0;
  for (size_t r = 0; r < count / 17; ++r) {
    if (element(r * 17 + 16) < 0.0f) continue;
    for (size_t k = 0; k < 16; ++k) sum += element(r * 17 + k);
  }
  *frame5_rotation2_z = element((5 * used + 2) * 17 + 3 * 4 + 2);
  return sum;
}

TEST(C3d, RotationGroupSurvivesAWrite) {
  HAMILTON_REQUIRE_SHARED(path, "c3d/ezc3d/C3DRotationExample.c3d");
  HAMILTON_REQUIRE_SHARED(json_path, "c3d/ezc3d/ezc3d_expected_values.json");
  const std::string json = ReadAll(json_path);
  const std::string name = "C3DRotationExample.c3d";
  const C3dFile file = ReadC3d(path);
  double z = 0.0;
  EXPECT_NEAR(RotationSum(file, &z),
              JsonNumber(json, name, "sum_all_valid_rotation_matrix_elements"), 1e-6);
  EXPECT_NEAR(z, JsonNumber(json, name, "frame5_rotation2_element_2_3"), 1e-4);
  // Grow the parameter section by a block so that the data move, then read back.
  C3dFile bigger = file;
  bigger.Set("THEIA3D",
             C3dParameter::Strings(
                 "PADDING", {std::string(200, 'x'), std::string(200, 'y'), std::string(200, 'z')}));
  const C3dFile back = ParseC3d(SerializeC3d(bigger), "rewritten");
  EXPECT_NE(back.Find("ROTATION", "DATA_START")->Number(),
            file.Find("ROTATION", "DATA_START")->Number());
  double z2 = 0.0;
  EXPECT_EQ(RotationSum(back, &z2), RotationSum(file, &z));
  EXPECT_EQ(z2, z);
}

TEST(C3d, Eb015piFrame1Point0) {
  HAMILTON_REQUIRE_SHARED(path, "c3d/c3d.org/sample01/Eb015pi.c3d");
  const C3dFile file = ReadC3d(path);
  EXPECT_EQ(file.processor, C3dProcessor::kIntel);
  EXPECT_FALSE(file.float_storage());
  const C3dPoint& p = file.Point(0, 0);  // frame 1 of the file, 1-based
  EXPECT_NEAR(p.x, 248.58334, 1e-4);
  EXPECT_NEAR(p.y, 226.83334, 1e-4);
  EXPECT_NEAR(p.z, 37.41667, 1e-4);
}

// The six encodings of one trial decode to the same points: float ones identically, integer ones
// within one POINT:SCALE step of the float ones.
void ExpectSameTrial(const std::string& folder, const std::vector<std::string>& float_files,
                     const std::vector<std::string>& int_files) {
  HAMILTON_REQUIRE_SHARED(dir, folder);
  const C3dFile reference = ReadC3d(dir / float_files[0]);
  ASSERT_GT(reference.num_frames, 0);
  std::vector<std::string> all = float_files;
  all.insert(all.end(), int_files.begin(), int_files.end());
  for (const std::string& name : all) {
    SCOPED_TRACE(name);
    const C3dFile file = ReadC3d(dir / name);
    ASSERT_EQ(file.num_frames, reference.num_frames);
    ASSERT_EQ(file.num_points, reference.num_points);
    EXPECT_EQ(file.PointLabels(), reference.PointLabels());
    const bool is_float = file.float_storage();
    EXPECT_EQ(is_float,
              std::find(float_files.begin(), float_files.end(), name) != float_files.end());
    const float step = std::fabs(file.scale) * 1.0001f;
    for (size_t i = 0; i < file.points.size(); ++i) {
      const C3dPoint& p = file.points[i];
      const C3dPoint& q = reference.points[i];
      ASSERT_EQ(p.Valid(), q.Valid()) << "sample " << i;
      if (!p.Valid()) continue;
      if (is_float) {
        ASSERT_EQ(p.x, q.x) << "sample " << i;
        ASSERT_EQ(p.y, q.y) << "sample " << i;
        ASSERT_EQ(p.z, q.z) << "sample " << i;
        ASSERT_EQ(p.residual, q.residual) << "sample " << i;
        ASSERT_EQ(p.camera_mask, q.camera_mask) << "sample " << i;
      } else {
        ASSERT_NEAR(p.x, q.x, step) << "sample " << i;
        ASSERT_NEAR(p.y, q.y, step) << "sample " << i;
        ASSERT_NEAR(p.z, q.z, step) << "sample " << i;
        // Camera masks differ between the integer encodings of sample02 in the files themselves.
      }
    }
    ASSERT_EQ(file.analog.size(), reference.analog.size());
    for (size_t i = 0; i < file.analog.size(); ++i) {
      const int frame =
          static_cast<int>(i / (file.num_analog_channels * file.analog_samples_per_frame));
      const int rest =
          static_cast<int>(i % (file.num_analog_channels * file.analog_samples_per_frame));
      const int sample = rest / file.num_analog_channels;
      const int channel = rest % file.num_analog_channels;
      ASSERT_NEAR(file.AnalogValue(frame, sample, channel),
                  reference.AnalogValue(frame, sample, channel), 1e-3)
          << "analog " << i;
    }
  }
}

TEST(C3d, Sample01SixEncodingsAgree) {
  ExpectSameTrial("c3d/c3d.org/sample01", {"Eb015pr.c3d", "Eb015sr.c3d", "Eb015vr.c3d"},
                  {"Eb015pi.c3d", "Eb015si.c3d", "Eb015vi.c3d"});
}

TEST(C3d, Sample02SixEncodingsAgree) {
  ExpectSameTrial("c3d/c3d.org/sample02", {"pc_real.c3d", "sgi_real.c3d", "Dec_real.c3d"},
                  {"pc_int.c3d", "sgi_int.c3d", "DEC_INT.C3D"});
}

TEST(C3d, Sample08LayoutsAgree) {
  HAMILTON_REQUIRE_SHARED(dir, "c3d/c3d.org/sample08");
  const C3dFile a = ReadC3d(dir / "TESTAPI.c3d");
  for (const std::string name : {"TESTBPI.c3d", "TESTCPI.c3d", "TESTDPI.c3d"}) {
    const C3dFile other = ReadC3d(dir / name);
    ExpectSameData(a, other, name);
    EXPECT_EQ(a.PointLabels(), other.PointLabels());
  }
  HAMILTON_REQUIRE_SHARED(eb, "c3d/c3d.org/sample01/Eb015pi.c3d");
  ExpectSameData(a, ReadC3d(eb), "Eb015pi");
}

TEST(C3d, MalformedRealFilesReadTolerantly) {
  HAMILTON_REQUIRE_SHARED(mocap36, "c3d/btk-others/mocap36.c3d");
  const C3dFile m = ReadC3d(mocap36);
  const std::vector<std::string> labels = m.PointLabels();
  ASSERT_EQ(labels.size(), 36u);
  EXPECT_EQ(labels[0], "Skeleton_Hip2");
  EXPECT_EQ(m.Find("POINT", "LABELS")->description, "");
  EXPECT_NE(m.Find("POINT", "DESCRIPTIONS"), nullptr);  // the entry after the broken one
  for (const std::string name : {"Dance.c3d", "golfswing.c3d"}) {
    HAMILTON_REQUIRE_SHARED(path, "c3d/c3d.org/sample13/" + name);
    const C3dFile file = ReadC3d(path);
    ASSERT_NE(file.Find("POINT", "DATA_START"), nullptr);
    ASSERT_NE(file.Find("POINT", "DESCRIPTIONS"), nullptr);
    ASSERT_NE(file.Find("ANALOG", "DESCRIPTIONS"), nullptr);
    EXPECT_EQ(file.Find("POINT", "DATA_START")->Number(), 0);
    EXPECT_FALSE(file.warnings.empty()) << name;
    EXPECT_GT(file.num_frames, 400);
    EXPECT_NE(file.PointRateHz(), std::round(file.PointRateHz()));
    EXPECT_EQ(file.Find("POINT", "DESCRIPTIONS")->dimensions[0], 0);
    const MarkerTrajectories t = C3dToTrajectories(file);
    EXPECT_EQ(t.labels.size(), static_cast<size_t>(file.num_points));
  }
}

TEST(C3d, ReadWriteReadIsTheIdentityForEveryRealFile) {
  HAMILTON_REQUIRE_SHARED(root, "c3d");
  const fs::path dir = testing::TempDir();
  for (const fs::path& path : AllC3dFiles(root)) {
    SCOPED_TRACE(path.string());
    const C3dFile first = ReadC3d(path);
    const fs::path copy = dir / path.filename();
    WriteC3d(copy, first);
    const C3dFile second = ReadC3d(copy);
    ExpectSameData(first, second, path.filename().string());
    ExpectSameParameters(first, second, path.filename().string());
    // Writing again gives the same bytes.
    EXPECT_EQ(SerializeC3d(second), SerializeC3d(first));
  }
}

TEST(C3d, EncodingsRewriteIntoEachOther) {
  HAMILTON_REQUIRE_SHARED(path, "c3d/c3d.org/sample01/Eb015pr.c3d");
  const C3dFile original = ReadC3d(path);
  for (const C3dProcessor processor :
       {C3dProcessor::kIntel, C3dProcessor::kDec, C3dProcessor::kMips}) {
    C3dFile converted = original;
    converted.processor = processor;
    const std::vector<uint8_t> bytes = SerializeC3d(converted);
    const C3dFile back = ParseC3d(bytes, "converted");
    EXPECT_EQ(back.processor, processor);
    ExpectSameData(converted, back, "processor " + std::to_string(int(processor)));
    ExpectSameParameters(converted, back, "processor " + std::to_string(int(processor)));
  }
}

TEST(C3d, PointUnitsAreHonoured) {
  HAMILTON_REQUIRE_SHARED(path, "c3d/c3d.org/sample01/Eb015pr.c3d");
  C3dFile file = ReadC3d(path);
  const MarkerTrajectories mm = C3dToTrajectories(file);
  for (const auto& [units, factor] :
       std::vector<std::pair<std::string, double>>{{"cm", 10.0}, {"m", 1000.0}, {"MM", 1.0}}) {
    file.Set("POINT", C3dParameter::Strings("UNITS", {units}, true));
    const MarkerTrajectories t = C3dToTrajectories(file);
    EXPECT_NEAR(t.At(1, 0).x(), mm.At(1, 0).x() * factor, 1e-9) << units;
    const size_t i = mm.Index(1, 0);
    EXPECT_NEAR(t.residuals[i], mm.residuals[i] * factor, 1e-6) << units;
  }
  file.Set("POINT", C3dParameter::Strings("UNITS", {"furlong"}, true));
  EXPECT_THROW(C3dToTrajectories(file), InputError);
}

}  // namespace
}  // namespace hamilton

namespace hamilton {
namespace {

TEST(C3d, AnalogScalingWithContinuations) {
  C3dFile file;
  file.scale = -1.0f;
  file.frame_rate_hz = 100.0f;
  file.num_frames = 2;
  file.num_analog_channels = 300;
  file.analog_samples_per_frame = 2;
  file.analog.resize(2 * 2 * 300);
  for (size_t i = 0; i < file.analog.size(); ++i) file.analog[i] = static_cast<float>(i % 1000);
  std::vector<float> scale(255, 2.0f), scale2(45, 3.0f);
  std::vector<int16_t> offset(255, 1), offset2(45, 5);
  file.Set("ANALOG", C3dParameter::Floats("SCALE", scale));
  file.Set("ANALOG", C3dParameter::Floats("SCALE2", scale2));
  file.Set("ANALOG", C3dParameter::Int16s("OFFSET", offset));
  file.Set("ANALOG", C3dParameter::Int16s("OFFSET2", offset2));
  file.Set("ANALOG", C3dParameter::Floats("GEN_SCALE", {0.5f}));
  const C3dFile back = ParseC3d(SerializeC3d(file), "analog");
  EXPECT_EQ(back.num_analog_channels, 300);
  // Channel 10, frame 1, sample 1: stored (1 * 2 + 1) * 300 + 10 = 910.
  EXPECT_DOUBLE_EQ(back.AnalogValue(1, 1, 10), (910 - 1) * 2.0 * 0.5);
  // Channel 260 is in SCALE2 / OFFSET2: stored (0 * 2 + 1) * 300 + 260 = 560.
  EXPECT_DOUBLE_EQ(back.AnalogValue(0, 1, 260), (560 - 5) * 3.0 * 0.5);
  const std::vector<double> channel = back.AnalogChannelValues(260);
  ASSERT_EQ(channel.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(channel[k], back.AnalogValue(k / 2, k % 2, 260));
}

TEST(C3d, AnalogChannelsOfARealFile) {
  HAMILTON_REQUIRE_SHARED(path, "c3d/c3d.org/sample01/Eb015vi.c3d");
  const C3dFile file = ReadC3d(path);
  ASSERT_EQ(file.num_analog_channels, 16);
  for (int c = 0; c < file.num_analog_channels; ++c) {
    const std::vector<double> values = file.AnalogChannelValues(c);
    ASSERT_EQ(values.size(), static_cast<size_t>(file.num_frames * file.analog_samples_per_frame));
    for (size_t k = 0; k < values.size(); k += 37)
      EXPECT_DOUBLE_EQ(values[k],
                       file.AnalogValue(static_cast<int>(k) / file.analog_samples_per_frame,
                                        static_cast<int>(k) % file.analog_samples_per_frame, c));
  }
  EXPECT_EQ(file.AnalogLabels().size(), 16u);
}

}  // namespace
}  // namespace hamilton
