#pragma once
// General (not necessarily unit) quaternions q = w + x i + y j + z k with Hamilton's product:
// i^2 = j^2 = k^2 = ijk = -1, ij = k, ji = -k. The product is associative, distributes over the
// sum, and is not commutative. Rotations everywhere else in Hamilton are unit quaternions stored as
// Eigen::Quaterniond (same product); this type is the plain algebra, for derivations, tests and the
// sandwich q v q^-1, and converts to and from Eigen. Files and the command line order the
// components w, x, y, z (ToWxyz / FromWxyz), whereas Eigen's coeffs() is x, y, z, w.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hamilton {

struct Quaternion {
  double w = 0.0, x = 0.0, y = 0.0, z = 0.0;

  constexpr Quaternion() = default;
  constexpr Quaternion(double w_in, double x_in, double y_in, double z_in)
      : w(w_in), x(x_in), y(y_in), z(z_in) {}
  // The pure quaternion 0 + v (a 3-vector embedded in the quaternions).
  static Quaternion Pure(const Eigen::Vector3d& v) { return {0.0, v.x(), v.y(), v.z()}; }
  static Quaternion FromEigen(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
  // No normalisation: a non-unit quaternion stays non-unit.
  Eigen::Quaterniond ToEigen() const { return Eigen::Quaterniond(w, x, y, z); }

  Eigen::Vector3d Vec() const { return {x, y, z}; }
};

constexpr Quaternion operator+(const Quaternion& a, const Quaternion& b) {
  return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
constexpr Quaternion operator-(const Quaternion& a, const Quaternion& b) {
  return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
}
constexpr Quaternion operator-(const Quaternion& a) { return {-a.w, -a.x, -a.y, -a.z}; }
constexpr Quaternion operator*(double s, const Quaternion& a) {
  return {s * a.w, s * a.x, s * a.y, s * a.z};
}
constexpr Quaternion operator*(const Quaternion& a, double s) { return s * a; }

// Hamilton's product: (a0 + a)(b0 + b) = a0 b0 - a.b + a0 b + b0 a + a x b.
constexpr Quaternion operator*(const Quaternion& a, const Quaternion& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

constexpr bool operator==(const Quaternion& a, const Quaternion& b) {
  return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z;
}

// q* = w - x i - y j - z k. (ab)* = b* a*.
constexpr Quaternion Conjugate(const Quaternion& q) { return {q.w, -q.x, -q.y, -q.z}; }
// The 4D dot product w1 w2 + x1 x2 + y1 y2 + z1 z2 (for unit quaternions: cos of half the angle
// between the rotations, up to sign).
constexpr double Dot(const Quaternion& a, const Quaternion& b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}
// |q|^2 = q q* = w^2 + x^2 + y^2 + z^2. The norm is multiplicative: |ab| = |a| |b|.
constexpr double SquaredNorm(const Quaternion& q) { return Dot(q, q); }
double Norm(const Quaternion& q);
// q^-1 = q* / |q|^2, so q q^-1 = q^-1 q = 1. Throws std::domain_error for q = 0.
Quaternion Inverse(const Quaternion& q);

// Files and the command line: [w, x, y, z].
inline Eigen::Vector4d ToWxyz(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
// From [w, x, y, z]; no normalisation (call .normalized() for a rotation read from a file).
inline Eigen::Quaterniond FromWxyz(const Eigen::Vector4d& wxyz) {
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}

}  // namespace hamilton
