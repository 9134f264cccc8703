#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>

#include "core/error.h"
#include "core/io/text_io.h"
#include "tests/core/text_io_test_util.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

using testing::ExpectInputError;
using testing::ReadText;
using testing::Replace;
using testing::WriteText;

Rig RandomRig(int num_cameras, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Rig rig;
  rig.adjusted = true;
  rig.error_px = 0.123456789012345;
  const int counts[] = {4, 5, 8};
  for (int i = 0; i < num_cameras; ++i) {
    Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
    K(0, 0) = 1000 + 100 * u(rng);
    K(1, 1) = 1000 + 100 * u(rng);
    K(0, 2) = 640 + 10 * u(rng);
    K(1, 2) = 512 + 10 * u(rng);
    std::vector<double> d(counts[i % 3]);
    for (double& v : d) v = 0.1 * u(rng);
    const Eigen::Quaterniond q = Eigen::Quaterniond::UnitRandom();
    const Rigid3d cam_from_world(q, Eigen::Vector3d(u(rng), u(rng), 5 + u(rng)));
    rig.cameras.push_back(
        MakeCamera("cam_" + std::to_string(num_cameras - i), 1280, 1024, K, d, cam_from_world));
  }
  return rig;
}

TEST(RigToml, RoundTripIsExact) {
  const fs::path dir = testing::TempDir();
  const Rig rig = RandomRig(7, 1);
  WriteRigToml(dir / "rig.toml", rig);
  const Rig back = ReadRigToml(dir / "rig.toml");
  ASSERT_EQ(back.cameras.size(), rig.cameras.size());
  EXPECT_EQ(back.adjusted, rig.adjusted);
  EXPECT_EQ(back.error_px, rig.error_px);
  for (size_t i = 0; i < rig.cameras.size(); ++i) {
    const Camera& a = rig.cameras[i];
    const Camera& b = back.cameras[i];
    EXPECT_EQ(a.name, b.name);  // file order kept although the names sort the other way
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    EXPECT_EQ(a.num_distortion, b.num_distortion);
    EXPECT_EQ(a.intrinsics, b.intrinsics);
    EXPECT_EQ(a.cam_from_world.translation, b.cam_from_world.translation);
    EXPECT_LT(a.cam_from_world.rotation.angularDistance(b.cam_from_world.rotation), 1e-15);
  }
  // Writing what was read gives the same text, except that the Rodrigues vector may move by an ulp
  // (the rotation is held as a quaternion).
  WriteRigToml(dir / "again.toml", back);
  const auto without_rotations = [](const std::string& text) {
    std::string kept;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
      if (line.rfind("rotation", 0) != 0) kept += line + "\n";
    return kept;
  };
  EXPECT_EQ(without_rotations(ReadText(dir / "rig.toml")),
            without_rotations(ReadText(dir / "again.toml")));
}

TEST(RigToml, OrdersCamerasLikeTheSession) {
  HAMILTON_REQUIRE_SHARED(path, "sessions/ballet-8cam/rig.toml");
  const Rig rig = ReadRigToml(path, {"cam_03", "cam_01"});
  ASSERT_EQ(rig.cameras.size(), 2u);
  EXPECT_EQ(rig.cameras[0].name, "cam_03");
  EXPECT_EQ(rig.cameras[1].name, "cam_01");
  ExpectInputError([&] { ReadRigToml(path, {"cam_01", "cam_09"}); }, path, "cam_09");
}

TEST(RigToml, RotationIsOpenCvRodrigues) {
  HAMILTON_REQUIRE_SHARED(path, "sessions/ballet-8cam/rig.toml");
  const Rig rig = ReadRigToml(path);
  ASSERT_EQ(rig.cameras.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    char name[16];
    std::snprintf(name, sizeof(name), "cam_%02d", i + 1);
    EXPECT_EQ(rig.cameras[i].name, name);
    EXPECT_EQ(rig.cameras[i].width, 1280);
    EXPECT_EQ(rig.cameras[i].height, 1024);
    EXPECT_EQ(rig.cameras[i].num_distortion, 5);
  }
  const Camera& cam = rig.cameras[0];
  EXPECT_EQ(cam.fx(), 1150.0);
  EXPECT_EQ(cam.cy(), 512.0);
  EXPECT_EQ(cam.intrinsics[kK1], -0.08);
  EXPECT_EQ(cam.intrinsics[kP2], -0.0003);
  EXPECT_EQ(cam.cam_from_world.translation.z(), 5.194162927240079);
  cv::Mat rvec =
      (cv::Mat_<double>(3, 1) << 1.3299949547244059, 1.626648840379654, -1.1480459433852863);
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  const Eigen::Matrix3d ours = cam.cam_from_world.RotationMatrix();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(ours(r, c), R.at<double>(r, c), 1e-15);
}

// The reader's Rodrigues conversion against OpenCV 4.6's (the vectors of ../shared/data), and the
// writer's inverse against cv::Rodrigues of the rotation matrix.
TEST(RigToml, RodriguesAgreesWithOpenCv460Vectors) {
  HAMILTON_REQUIRE_SHARED(vectors, "vectors/opencv460_camera_vectors.json");
  std::ifstream in(vectors);
  const nlohmann::json cases = nlohmann::json::parse(in).at("rodrigues");
  ASSERT_GE(cases.size(), 10u);
  const fs::path dir = testing::TempDir();
  std::string text;
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::vector<double> r = cases[i].at("rvec").get<std::vector<double>>();
    char table[512];
    std::snprintf(table, sizeof(table),
                  "[c%zu]\nsize = [640, 480]\nmatrix = [[500, 0, 320], [0, 500, 240], [0, 0, 1]]\n"
                  "distortions = [0, 0, 0, 0]\nrotation = [%.17g, %.17g, %.17g]\n"
                  "translation = [0, 0, 0]\n\n",
                  i, r[0], r[1], r[2]);
    text += table;
  }
  WriteText(dir / "rig.toml", text);
  const Rig rig = ReadRigToml(dir / "rig.toml");
  ASSERT_EQ(rig.cameras.size(), cases.size());
  WriteRigToml(dir / "written.toml", rig);
  const std::string written = ReadText(dir / "written.toml");
  for (size_t i = 0; i < cases.size(); ++i) {
    const Eigen::Matrix3d R = rig.cameras[i].cam_from_world.RotationMatrix();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(R(r, c), cases[i].at("R")[r][c].get<double>(), 1e-15) << i;
  }
  // Read back what was written: the same vectors, to rounding.
  const Rig back = ReadRigToml(dir / "written.toml");
  for (size_t i = 0; i < cases.size(); ++i) {
    cv::Matx33d R;
    const Eigen::Matrix3d m = back.cameras[i].cam_from_world.RotationMatrix();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R(r, c) = m(r, c);
    cv::Vec3d rvec;
    cv::Rodrigues(R, rvec);
    const std::vector<double> expected = cases[i].at("rvec").get<std::vector<double>>();
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(rvec[k], expected[k], 1e-14) << i;
  }
}

TEST(RigToml, SmallAndLargeRotationsRoundTrip) {
  const fs::path dir = testing::TempDir();
  Rig rig = RandomRig(4, 2);
  rig.cameras[0].cam_from_world.rotation = Eigen::Quaterniond::Identity();
  rig.cameras[1].cam_from_world.rotation =
      Eigen::Quaterniond(Eigen::AngleAxisd(1e-12, Eigen::Vector3d(0.6, 0.0, 0.8)));
  rig.cameras[2].cam_from_world.rotation =
      Eigen::Quaterniond(Eigen::AngleAxisd(M_PI - 1e-9, Eigen::Vector3d(0.0, 0.6, 0.8)));
  rig.cameras[3].cam_from_world.rotation = Eigen::Quaterniond(-0.5, 0.5, 0.5, 0.5);  // w < 0
  WriteRigToml(dir / "rig.toml", rig);
  const Rig back = ReadRigToml(dir / "rig.toml");
  for (int i = 0; i < 4; ++i)
    EXPECT_LT(rig.cameras[i].cam_from_world.rotation.angularDistance(
                  back.cameras[i].cam_from_world.rotation),
              1e-15)
        << i;
}

TEST(RigToml, HonoursNameKeyAndMetadataIsOptional) {
  const fs::path dir = testing::TempDir();
  WriteText(dir / "rig.toml", R"([cam_1]
name = "left"
size = [ 1920.0, 1080.0 ]
matrix = [ [ 1000, 0, 960 ], [ 0, 1000, 540 ], [ 0, 0, 1 ] ]
distortions = [ 0.1, 0.0, 0.0, 0.0 ]
rotation = [ 0.0, 0.0, 0.0 ]
translation = [ 0.0, 0.0, 0.0 ]

[cam_0]
name = "right"
size = [ 1920, 1080 ]
matrix = [ [ 1000.0, 0.0, 960.0 ], [ 0.0, 1000.0, 540.0 ], [ 0.0, 0.0, 1.0 ] ]
distortions = [ 0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.01 ]
rotation = [ 0.0, 0.1, 0.0 ]
translation = [ -0.5, 0.0, 0.0 ]
)");
  const Rig rig = ReadRigToml(dir / "rig.toml");
  ASSERT_EQ(rig.cameras.size(), 2u);
  EXPECT_EQ(rig.cameras[0].name, "left");
  EXPECT_EQ(rig.cameras[1].name, "right");
  EXPECT_EQ(rig.cameras[0].width, 1920);
  EXPECT_EQ(rig.cameras[0].num_distortion, 4);
  EXPECT_EQ(rig.cameras[1].num_distortion, 8);
  EXPECT_EQ(rig.cameras[1].intrinsics[kK6], 0.01);
  EXPECT_FALSE(rig.adjusted);
  EXPECT_EQ(rig.Find("right"), 1);
}

// File order is kept whatever the keys, including tables defined by dotted headers and inline.
TEST(RigToml, KeepsFileOrder) {
  const fs::path dir = testing::TempDir();
  const std::string camera =
      "size = [64, 48]\nmatrix = [[50, 0, 32], [0, 50, 24], [0, 0, 1]]\n"
      "distortions = [0, 0, 0, 0]\nrotation = [0, 0, 0]\ntranslation = [0, 0, 0]\n";
  WriteText(dir / "rig.toml", "[metadata]\nadjusted = true\nerror = 1\n\n[zz]\n" + camera +
                                  "\n[\"b b\"]\n" + camera + "\n[aa]\n" + camera + "\n[m10]\n" +
                                  camera + "\n[m9]\n" + camera);
  const Rig rig = ReadRigToml(dir / "rig.toml");
  ASSERT_EQ(rig.cameras.size(), 5u);
  EXPECT_EQ(rig.cameras[0].name, "zz");
  EXPECT_EQ(rig.cameras[1].name, "b b");
  EXPECT_EQ(rig.cameras[2].name, "aa");
  EXPECT_EQ(rig.cameras[3].name, "m10");
  EXPECT_EQ(rig.cameras[4].name, "m9");
  EXPECT_TRUE(rig.adjusted);
  EXPECT_EQ(rig.error_px, 1.0);
  WriteRigToml(dir / "again.toml", rig);
  const Rig back = ReadRigToml(dir / "again.toml");
  for (size_t i = 0; i < rig.cameras.size(); ++i)
    EXPECT_EQ(back.cameras[i].name, rig.cameras[i].name);
}

const char* kGoodCamera = R"([cam_01]
size = [1280, 1024]
matrix = [[1100.0, 0.0, 640.0], [0.0, 1100.0, 512.0], [0.0, 0.0, 1.0]]
distortions = [-0.1, 0.05, 0.0, 0.0, 0.0]
rotation = [0.1, -2.0, 0.3]
translation = [0.2, 1.1, 4.5]
fisheye = false
)";

TEST(RigToml, BadInputNamesFileAndPlace) {
  const fs::path dir = testing::TempDir();
  const fs::path path = dir / "rig.toml";
  const auto read = [&] { ReadRigToml(path); };
  const std::string good = kGoodCamera;
  WriteText(path, good);
  EXPECT_NO_THROW(ReadRigToml(path));

  WriteText(path, good.substr(0, good.find("distortions") + 20));  // truncated inside an array
  ExpectInputError(read, path, "line 4");
  WriteText(path, Replace(good, "distortions = [-0.1, 0.05, 0.0, 0.0, 0.0]",
                          "distortions = [-0.1, 0.05, 0.0]"));
  ExpectInputError(read, path, "[cam_01].distortions");
  WriteText(path, Replace(good, "size = [1280, 1024]", "size = [-1280, 1024]"));
  ExpectInputError(read, path, "[cam_01].size");
  WriteText(path, Replace(good, "size = [1280, 1024]", "size = [1280.5, 1024]"));
  ExpectInputError(read, path, "[cam_01].size");
  WriteText(path, Replace(good, "translation = [0.2, 1.1, 4.5]\n", ""));
  ExpectInputError(read, path, "[cam_01].translation: missing key");
  WriteText(path, Replace(good, "rotation = [0.1, -2.0, 0.3]", "rotation = \"none\""));
  ExpectInputError(read, path, "[cam_01].rotation");
  WriteText(path, Replace(good, "rotation = [0.1, -2.0, 0.3]", "rotation = [0.1, nan, 0.3]"));
  ExpectInputError(read, path, "[cam_01].rotation");
  WriteText(path, Replace(good, "[0.0, 1100.0, 512.0]", "[0.0, 1100.0]"));
  ExpectInputError(read, path, "[cam_01].matrix");
  WriteText(path, Replace(good, "[[1100.0, 0.0, 640.0]", "[[1100.0, 2.0, 640.0]"));
  ExpectInputError(read, path, "[cam_01].matrix");
  WriteText(path, Replace(good, "fisheye = false", "fisheye = true"));
  ExpectInputError(read, path, "[cam_01].fisheye");
  WriteText(path, Replace(good, "fisheye = false", "fisheye = 0"));
  ExpectInputError(read, path, "[cam_01].fisheye");
  WriteText(path, good + "\n" + Replace(good, "[cam_01]", "[cam_02]\nname = \"cam_01\""));
  ExpectInputError(read, path, "used twice");
  WriteText(path, "[metadata]\nadjusted = false\n");
  ExpectInputError(read, path, "no camera");
  WriteText(path, "camera = 3\n" + good);
  ExpectInputError(read, path, "camera");
  ExpectInputError([&] { ReadRigToml(dir / "absent.toml"); }, dir / "absent.toml", "cannot open");
}

TEST(RigToml, FailedWriteLeavesOldFileUntouched) {
  const fs::path dir = testing::TempDir();
  const fs::path path = dir / "rig.toml";
  WriteRigToml(path, RandomRig(2, 3));
  const std::string before = ReadText(path);
  Rig bad = RandomRig(2, 4);
  bad.cameras[1].fisheye = true;  // the writer refuses it after having formatted the first camera
  EXPECT_THROW(WriteRigToml(path, bad), std::invalid_argument);
  EXPECT_EQ(ReadText(path), before);
  {
    const testing::FileSizeLimit limit(256);  // the disk fills up half-way through the new rig
    EXPECT_THROW(WriteRigToml(path, RandomRig(5, 5)), std::runtime_error);
  }
  EXPECT_EQ(ReadText(path), before);
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename(), "rig.toml") << "left behind: " << entry.path();
}

}  // namespace
}  // namespace hamilton
