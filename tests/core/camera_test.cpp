// The camera model against OpenCV 4.6 itself (cv::projectPoints, cv::undistortPoints and their
// Jacobians), never against another copy of our own code.

#include <cmath>
#include <fstream>
#include <random>
#include <vector>

#include <ceres/jet.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>

#include "core/camera.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

constexpr double kPixelTolerance = 1e-9;  // pixels

// A measured difference for the test report (--gtest_output=xml).
std::string Sci(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3g", value);
  return buffer;
}

Eigen::Quaterniond QuaternionFromRvec(const cv::Vec3d& rvec) {
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = R(r, c);
  return Eigen::Quaterniond(m).normalized();
}

struct Lens {
  const char* name;
  std::vector<double> distortion;
};

// Realistic lenses with 4, 5 and 8 coefficients (the 8-coefficient one is OpenCV's rational model
// as calibrateCamera finds it for a wide lens), plus a strongly distorted webcam.
const std::vector<Lens>& Lenses() {
  static const std::vector<Lens> lenses = {
      {"k4", {-0.12, 0.04, 0.0008, -0.0005}},
      {"k5", {-0.08, 0.02, 0.0005, -0.0003, 0.003}},
      {"k8", {0.35, -0.12, 0.0004, 0.0006, 0.01, 0.62, -0.05, 0.02}},
      {"webcam",
       {-0.3320992998866297, 0.04641968621160267, -0.004295771569519648, 0.004113240100199701,
        0.0665682301495769}},
  };
  return lenses;
}

Camera LensCamera(const Lens& lens, const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  Eigen::Matrix3d K;
  K << 1150.0, 0.0, 641.3, 0.0, 1148.5, 510.7, 0.0, 0.0, 1.0;
  return MakeCamera(lens.name, 1280, 1024, K, lens.distortion,
                    Rigid3d(QuaternionFromRvec(rvec), Eigen::Vector3d(tvec[0], tvec[1], tvec[2])));
}

cv::Matx33d CvK(const Camera& camera) {
  return cv::Matx33d(camera.fx(), 0, camera.cx(), 0, camera.fy(), camera.cy(), 0, 0, 1);
}

std::vector<double> CvDistortion(const Camera& camera) {
  return std::vector<double>(camera.intrinsics.begin() + kK1,
                             camera.intrinsics.begin() + kK1 + camera.num_distortion);
}

// Random world points in front of the camera whose pixels fall inside the image.
std::vector<cv::Point3d> PointsInView(const Camera& camera, int count, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-0.5, 0.5), depth(1.0, 8.0);
  std::vector<cv::Point3d> points;
  const Rigid3d world_from_cam = camera.cam_from_world.Inverse();
  while (static_cast<int>(points.size()) < count) {
    // A direction through the image (up to 0.55 of the focal length off axis, the corners of a
    // 1280x1024 sensor), pushed out to a random depth.
    const double z = depth(*rng);
    const Eigen::Vector3d in_cam(1.1 * u(*rng) * z, 0.9 * u(*rng) * z, z);
    const Eigen::Vector3d p = world_from_cam * in_cam;
    const auto pixel = camera.Project(p);
    if (pixel && camera.InImage(*pixel)) points.emplace_back(p.x(), p.y(), p.z());
  }
  return points;
}

TEST(Camera, ProjectAgreesWithOpenCv) {
  std::mt19937 rng(20261212);
  const cv::Vec3d rvec(0.31, -2.1, 0.45), tvec(0.2, 1.1, 4.5);
  for (const Lens& lens : Lenses()) {
    const Camera camera = LensCamera(lens, rvec, tvec);
    const std::vector<cv::Point3d> points = PointsInView(camera, 500, &rng);
    std::vector<cv::Point2d> expected;
    cv::projectPoints(points, rvec, tvec, CvK(camera), CvDistortion(camera), expected);
    double max_error = 0.0;
    for (size_t i = 0; i < points.size(); ++i) {
      const auto pixel = camera.Project({points[i].x, points[i].y, points[i].z});
      ASSERT_TRUE(pixel.has_value());
      max_error = std::max(
          {max_error, std::abs(pixel->x() - expected[i].x), std::abs(pixel->y() - expected[i].y)});
    }
    EXPECT_LT(max_error, kPixelTolerance) << lens.name;
    RecordProperty(std::string("project_max_abs_diff_px_") + lens.name, Sci(max_error));
  }
}

TEST(Camera, UndistortAgreesWithOpenCvAndInvertsProject) {
  std::mt19937 rng(42);
  const cv::Vec3d rvec(0.0, 0.0, 0.0), tvec(0.0, 0.0, 0.0);
  for (const Lens& lens : Lenses()) {
    const Camera camera = LensCamera(lens, rvec, tvec);
    const std::vector<cv::Point3d> points = PointsInView(camera, 500, &rng);
    std::vector<cv::Point2d> pixels, undistorted;
    cv::projectPoints(points, rvec, tvec, CvK(camera), CvDistortion(camera), pixels);
    // OpenCV's default is 5 fixed-point iterations: ask for convergence.
    cv::undistortPoints(
        pixels, undistorted, CvK(camera), CvDistortion(camera), cv::noArray(), cv::noArray(),
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 1000, 1e-14));
    double max_vs_opencv = 0.0, max_vs_truth = 0.0;
    for (size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector2d n = camera.UndistortToNormalized({pixels[i].x, pixels[i].y});
      // Differences in pixels: normalised coordinates times the focal length.
      max_vs_opencv = std::max({max_vs_opencv, camera.fx() * std::abs(n.x() - undistorted[i].x),
                                camera.fy() * std::abs(n.y() - undistorted[i].y)});
      max_vs_truth =
          std::max({max_vs_truth, camera.fx() * std::abs(n.x() - points[i].x / points[i].z),
                    camera.fy() * std::abs(n.y() - points[i].y / points[i].z)});
    }
    EXPECT_LT(max_vs_opencv, kPixelTolerance) << lens.name;
    EXPECT_LT(max_vs_truth, kPixelTolerance) << lens.name;
    RecordProperty(std::string("undistort_max_abs_diff_px_") + lens.name, Sci(max_vs_opencv));
    RecordProperty(std::string("undistort_max_abs_error_px_") + lens.name, Sci(max_vs_truth));
  }
}

// Every pixel of a grid over the whole image, corners included: undistorting then distorting again
// gives the pixel back, and OpenCV (run to convergence) finds the same normalised point.
TEST(Camera, UndistortCoversTheWholeImage) {
  for (const Lens& lens : Lenses()) {
    const Camera camera = LensCamera(lens, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0));
    std::vector<cv::Point2d> pixels, undistorted;
    for (double y = -0.5; y <= camera.height - 0.5; y += 31.75)
      for (double x = -0.5; x <= camera.width - 0.5; x += 31.75) pixels.emplace_back(x, y);
    cv::undistortPoints(
        pixels, undistorted, CvK(camera), CvDistortion(camera), cv::noArray(), cv::noArray(),
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 1000, 1e-14));
    double max_reprojection = 0.0, max_vs_opencv = 0.0;
    for (size_t i = 0; i < pixels.size(); ++i) {
      const Eigen::Vector2d n = camera.UndistortToNormalized({pixels[i].x, pixels[i].y});
      Eigen::Vector2d back;
      ProjectPointInCamera(camera.intrinsics.data(), Eigen::Vector3d(n.x(), n.y(), 1.0).data(),
                           back.data());
      max_reprojection =
          std::max(max_reprojection,
                   (back - Eigen::Vector2d(pixels[i].x, pixels[i].y)).cwiseAbs().maxCoeff());
      max_vs_opencv = std::max({max_vs_opencv, camera.fx() * std::abs(n.x() - undistorted[i].x),
                                camera.fy() * std::abs(n.y() - undistorted[i].y)});
    }
    EXPECT_LT(max_reprojection, kPixelTolerance) << lens.name;
    EXPECT_LT(max_vs_opencv, kPixelTolerance) << lens.name;
    RecordProperty(std::string("undistort_grid_max_abs_diff_px_") + lens.name, Sci(max_vs_opencv));
  }
}

TEST(Camera, AgreesWithOpenCv460Vectors) {
  HAMILTON_REQUIRE_SHARED(path, "vectors/opencv460_camera_vectors.json");
  std::ifstream in(path);
  const nlohmann::json all = nlohmann::json::parse(in);
  const nlohmann::json& v = all.at("project_undistort");
  Eigen::Matrix3d K;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) K(r, c) = v.at("K")[r][c].get<double>();
  const std::vector<double> dist = v.at("dist").get<std::vector<double>>();
  const std::vector<double> rvec = v.at("rvec").get<std::vector<double>>();
  const std::vector<double> tvec = v.at("tvec").get<std::vector<double>>();
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = v.at("R")[r][c].get<double>();
  const Camera camera = MakeCamera(
      "cam_0", 1280, 720, K, dist,
      Rigid3d(Eigen::Quaterniond(R).normalized(), Eigen::Vector3d(tvec[0], tvec[1], tvec[2])));
  // The rotation the vectors give agrees with cv::Rodrigues of their rvec.
  EXPECT_LT(camera.cam_from_world.rotation.angularDistance(
                QuaternionFromRvec(cv::Vec3d(rvec[0], rvec[1], rvec[2]))),
            1e-15);
  const nlohmann::json& X = v.at("X");
  ASSERT_EQ(X.size(), 30u);
  double max_project = 0.0, max_undistort = 0.0, max_undistort_px = 0.0;
  for (size_t i = 0; i < X.size(); ++i) {
    const Eigen::Vector3d point(X[i][0].get<double>(), X[i][1].get<double>(),
                                X[i][2].get<double>());
    const Eigen::Vector2d expected(v.at("projected_px")[i][0].get<double>(),
                                   v.at("projected_px")[i][1].get<double>());
    const auto pixel = camera.Project(point);
    ASSERT_TRUE(pixel.has_value());
    max_project = std::max(max_project, (*pixel - expected).cwiseAbs().maxCoeff());
    const Eigen::Vector2d n = camera.UndistortToNormalized(expected);
    const Eigen::Vector2d expected_n(v.at("undistorted_normalized")[i][0].get<double>(),
                                     v.at("undistorted_normalized")[i][1].get<double>());
    const Eigen::Vector2d expected_px(v.at("undistorted_px_P_eq_K")[i][0].get<double>(),
                                      v.at("undistorted_px_P_eq_K")[i][1].get<double>());
    max_undistort = std::max(max_undistort, (n - expected_n).cwiseAbs().maxCoeff());
    const Eigen::Vector2d px(camera.fx() * n.x() + camera.cx(), camera.fy() * n.y() + camera.cy());
    max_undistort_px = std::max(max_undistort_px, (px - expected_px).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(max_project, kPixelTolerance);
  EXPECT_LT(max_undistort * camera.fx(), kPixelTolerance);
  EXPECT_LT(max_undistort_px, kPixelTolerance);
  RecordProperty("vectors_project_max_abs_diff_px", Sci(max_project));
  RecordProperty("vectors_undistort_max_abs_diff_px", Sci(max_undistort_px));
}

// The projection and its 2 x 15 Jacobian (12 intrinsics, then the 3 coordinates of the point in the
// camera frame) by forward-mode automatic differentiation with ceres::Jet, as Ceres' AutoDiff
// evaluates the templated ProjectPointInCamera.
using Jet = ceres::Jet<double, kNumIntrinsics + 3>;
using ProjectionJacobian = Eigen::Matrix<double, 2, kNumIntrinsics + 3>;

ProjectionJacobian JetJacobian(const Camera& camera, const Eigen::Vector3d& point_in_cam,
                               Eigen::Vector2d* pixel) {
  Jet intrinsics[kNumIntrinsics], point[3], projected[2];
  for (int i = 0; i < kNumIntrinsics; ++i) intrinsics[i] = Jet(camera.intrinsics[i], i);
  for (int k = 0; k < 3; ++k) point[k] = Jet(point_in_cam[k], kNumIntrinsics + k);
  ProjectPointInCamera(intrinsics, point, projected);
  ProjectionJacobian J;
  for (int row = 0; row < 2; ++row) {
    (*pixel)[row] = projected[row].a;
    J.row(row) = projected[row].v.transpose();
  }
  return J;
}

// The same Jacobian by central differences with one Richardson extrapolation (error O(h^4)).
ProjectionJacobian NumericJacobian(const Camera& camera, const Eigen::Vector3d& point_in_cam) {
  Eigen::Matrix<double, kNumIntrinsics + 3, 1> x;
  for (int i = 0; i < kNumIntrinsics; ++i) x[i] = camera.intrinsics[i];
  x.tail<3>() = point_in_cam;
  const auto f = [](const Eigen::Matrix<double, kNumIntrinsics + 3, 1>& v) {
    Eigen::Vector2d pixel;
    ProjectPointInCamera(v.data(), v.data() + kNumIntrinsics, pixel.data());
    return pixel;
  };
  ProjectionJacobian J;
  for (int j = 0; j < kNumIntrinsics + 3; ++j) {
    const double h = 1e-3 * std::max(1.0, std::abs(x[j]));
    const auto central = [&](double step) {
      auto plus = x, minus = x;
      plus[j] += step;
      minus[j] -= step;
      return Eigen::Vector2d((f(plus) - f(minus)) / (2.0 * step));
    };
    J.col(j) = (4.0 * central(0.5 * h) - central(h)) / 3.0;
  }
  return J;
}

// Jacobians by ceres::Jet against OpenCV's analytic ones from projectPoints (d pixel / d t equals
// d pixel / d point_in_cam because point_in_cam = R X + t).
TEST(Camera, JetJacobiansAgreeWithOpenCv) {
  std::mt19937 rng(3);
  const cv::Vec3d rvec(0.2, -0.3, 0.1), tvec(0.05, -0.1, 3.0);
  for (const Lens& lens : Lenses()) {
    const Camera camera = LensCamera(lens, rvec, tvec);
    const std::vector<cv::Point3d> points = PointsInView(camera, 50, &rng);
    const std::vector<double> dist = CvDistortion(camera);
    std::vector<cv::Point2d> pixels;
    cv::Mat J;  // 2N x (3 + 3 + 2 + 2 + n): rvec, tvec, f, c, distortion
    cv::projectPoints(points, rvec, tvec, CvK(camera), dist, pixels, J);
    double max_relative = 0.0;
    for (size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3d p =
          camera.cam_from_world * Eigen::Vector3d(points[i].x, points[i].y, points[i].z);
      Eigen::Vector2d pixel;
      const ProjectionJacobian ours = JetJacobian(camera, p, &pixel);
      EXPECT_NEAR(pixel.x(), pixels[i].x, kPixelTolerance);
      EXPECT_NEAR(pixel.y(), pixels[i].y, kPixelTolerance);
      for (int row = 0; row < 2; ++row) {
        const double* cv_row = J.ptr<double>(2 * static_cast<int>(i) + row);
        std::vector<std::pair<double, double>> pairs;  // (ours, OpenCV's)
        for (int k = 0; k < 3; ++k)
          pairs.emplace_back(ours(row, kNumIntrinsics + k), cv_row[3 + k]);
        pairs.emplace_back(ours(row, kFx), cv_row[6]);
        pairs.emplace_back(ours(row, kFy), cv_row[7]);
        pairs.emplace_back(ours(row, kCx), cv_row[8]);
        pairs.emplace_back(ours(row, kCy), cv_row[9]);
        for (size_t k = 0; k < dist.size(); ++k)
          pairs.emplace_back(ours(row, kK1 + k), cv_row[10 + k]);
        for (const auto& [mine, theirs] : pairs)
          max_relative = std::max(max_relative, std::abs(mine - theirs) / (1.0 + std::abs(theirs)));
      }
    }
    EXPECT_LT(max_relative, 1e-9) << lens.name;
    RecordProperty(std::string("jacobian_vs_opencv_max_rel_diff_") + lens.name, Sci(max_relative));
  }
}

// The same Jacobians against numeric differentiation, for all twelve intrinsics.
TEST(Camera, JetJacobiansAgreeWithNumericDiff) {
  std::mt19937 rng(4);
  for (const Lens& lens : Lenses()) {
    Camera camera = LensCamera(lens, cv::Vec3d(0.1, 0.2, 0.3), cv::Vec3d(0.0, 0.0, 2.0));
    // Make every coefficient non-zero so that each column is exercised.
    for (int k = kK1; k < kNumIntrinsics; ++k)
      if (camera.intrinsics[k] == 0.0) camera.intrinsics[k] = 1e-3 * (k - kK1 + 1);
    double max_relative = 0.0;
    for (const cv::Point3d& point : PointsInView(camera, 20, &rng)) {
      const Eigen::Vector3d p = camera.cam_from_world * Eigen::Vector3d(point.x, point.y, point.z);
      Eigen::Vector2d pixel;
      const ProjectionJacobian jet = JetJacobian(camera, p, &pixel);
      const ProjectionJacobian numeric = NumericJacobian(camera, p);
      max_relative = std::max(
          max_relative, ((jet - numeric).array().abs() / (1.0 + numeric.array().abs())).maxCoeff());
    }
    EXPECT_LT(max_relative, 1e-7) << lens.name;
    RecordProperty(std::string("jacobian_vs_numeric_max_rel_diff_") + lens.name, Sci(max_relative));
  }
}

// The analytic distortion Jacobian (used by the undistortion and the triangulation) against
// ceres::Jet through the templated DistortNormalized, every coefficient non-zero.
TEST(Camera, AnalyticDistortionJacobianAgreesWithJets) {
  using Jet2 = ceres::Jet<double, 2>;
  std::mt19937 rng(5);
  for (const Lens& lens : Lenses()) {
    Camera camera = LensCamera(lens, cv::Vec3d(0.1, 0.2, 0.3), cv::Vec3d(0.0, 0.0, 2.0));
    for (int k = kK1; k < kNumIntrinsics; ++k)
      if (camera.intrinsics[k] == 0.0) camera.intrinsics[k] = 1e-3 * (k - kK1 + 1);
    Jet2 intrinsics[kNumIntrinsics];
    for (int i = 0; i < kNumIntrinsics; ++i) intrinsics[i] = Jet2(camera.intrinsics[i]);
    double max_relative = 0.0;
    for (const cv::Point3d& point : PointsInView(camera, 20, &rng)) {
      const Eigen::Vector3d p = camera.cam_from_world * Eigen::Vector3d(point.x, point.y, point.z);
      const Eigen::Vector2d x(p.x() / p.z(), p.y() / p.z());
      Jet2 xd, yd;
      DistortNormalized(intrinsics, Jet2(x.x(), 0), Jet2(x.y(), 1), &xd, &yd);
      Eigen::Matrix2d J;
      const Eigen::Vector2d distorted = DistortWithJacobian(camera.intrinsics.data(), x, &J);
      EXPECT_NEAR(distorted.x(), xd.a, 1e-14);
      EXPECT_NEAR(distorted.y(), yd.a, 1e-14);
      Eigen::Matrix2d jet;
      jet.row(0) = xd.v.transpose();
      jet.row(1) = yd.v.transpose();
      max_relative =
          std::max(max_relative, ((J - jet).array().abs() / (1.0 + jet.array().abs())).maxCoeff());
    }
    EXPECT_LT(max_relative, 1e-12) << lens.name;
    RecordProperty(std::string("distortion_jacobian_vs_jet_max_rel_diff_") + lens.name,
                   Sci(max_relative));
  }
}

TEST(Camera, RayInWorldPassesThroughThePoint) {
  std::mt19937 rng(5);
  const Camera camera =
      LensCamera(Lenses()[1], cv::Vec3d(0.31, -2.1, 0.45), cv::Vec3d(0.2, 1.1, 4.5));
  for (const cv::Point3d& point : PointsInView(camera, 100, &rng)) {
    const Eigen::Vector3d p(point.x, point.y, point.z);
    const Eigen::Vector3d ray = camera.RayInWorld(*camera.Project(p));
    EXPECT_NEAR(ray.norm(), 1.0, 1e-15);
    const Eigen::Vector3d to_point = p - camera.CenterInWorld();
    // Distance of the point from the ray, metres.
    EXPECT_LT((to_point - to_point.dot(ray) * ray).norm(), 1e-11);
    EXPECT_GT(to_point.dot(ray), 0.0);
  }
}

TEST(Camera, BasicGeometry) {
  const Camera camera = LensCamera(Lenses()[0], cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 1));
  EXPECT_EQ(camera.K()(0, 0), 1150.0);
  EXPECT_EQ(camera.K()(1, 2), 510.7);
  EXPECT_EQ(camera.K()(2, 2), 1.0);
  EXPECT_EQ(camera.num_distortion, 4);
  EXPECT_MATRIX_NEAR(camera.CenterInWorld(), Eigen::Vector3d(0, 0, -1), 0.0);
  // Behind the camera (z_cam <= 0) there is no pixel.
  EXPECT_FALSE(camera.Project(Eigen::Vector3d(0, 0, -1)).has_value());
  EXPECT_FALSE(camera.Project(Eigen::Vector3d(0.1, 0, -2)).has_value());
  // The principal point sees the optical axis.
  const auto centre = camera.Project(Eigen::Vector3d(0, 0, 3));
  ASSERT_TRUE(centre.has_value());
  EXPECT_MATRIX_NEAR(*centre, Eigen::Vector2d(641.3, 510.7), 1e-12);
  // Pixel-centre convention: the image covers [-0.5, width - 0.5) x [-0.5, height - 0.5).
  EXPECT_TRUE(camera.InImage({-0.5, -0.5}));
  EXPECT_FALSE(camera.InImage({-0.51, 0.0}));
  EXPECT_TRUE(camera.InImage({1279.49, 1023.49}));
  EXPECT_FALSE(camera.InImage({1279.5, 0.0}));
  EXPECT_FALSE(camera.InImage({0.0, 0.0}, 1.0));
  EXPECT_THROW(MakeCamera("bad", 10, 10, Eigen::Matrix3d::Identity(), {0.1, 0.2, 0.3}, {}),
               std::invalid_argument);
  EXPECT_THROW(MakeCamera("bad", 10, 10, Eigen::Matrix3d::Identity(),
                          {0, 0, 0, 0, 0, 0, 0, 0, 0.1, 0, 0, 0}, {}),
               std::invalid_argument);
  EXPECT_EQ(MakeCamera("ok", 10, 10, Eigen::Matrix3d::Identity(), {}, {}).num_distortion, 0);
}

}  // namespace
}  // namespace hamilton
