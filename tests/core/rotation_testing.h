#pragma once
// Helpers for the rotation tests: the scipy test vectors (JSON, quaternions scalar-last [x, y, z,
// w]) and comparisons of rotations up to the sign of the quaternion.

#include <cmath>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace hamilton::testing {

inline nlohmann::json LoadJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// scipy's [x, y, z, w] to Eigen (normalised: scipy's literals need not be unit).
inline Eigen::Quaterniond QuatFromXyzw(const nlohmann::json& v) {
  return Eigen::Quaterniond(v[3].get<double>(), v[0].get<double>(), v[1].get<double>(),
                            v[2].get<double>())
      .normalized();
}

inline Eigen::Vector3d Vec3(const nlohmann::json& v) {
  return Eigen::Vector3d(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
}

inline Eigen::Matrix3d Mat3(const nlohmann::json& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j].get<double>();
  return r;
}

// Distance between two unit quaternions up to sign: min(|a - b|, |a + b|) (about half the angle
// between the rotations, in radians, when small).
inline double QuatDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

// A uniformly distributed random unit quaternion (Shoemake's subgroup algorithm).
inline Eigen::Quaterniond RandomQuaternion(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double u1 = u(rng), u2 = 2.0 * M_PI * u(rng), u3 = 2.0 * M_PI * u(rng);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  return Eigen::Quaterniond(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3));
}

}  // namespace hamilton::testing
