#include "core/rotation/euler.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hamilton {
namespace {

constexpr double kPi = std::numbers::pi;

// Wraps an angle to (-pi, pi].
double WrapAngle(double angle) {
  double r = std::remainder(angle, 2.0 * kPi);  // [-pi, pi]
  if (r <= -kPi) r += 2.0 * kPi;
  return r;
}

// The angle + 2*pi*n closest to `target`.
double UnwrapNear(double angle, double target) { return target + WrapAngle(angle - target); }

Eigen::Quaterniond AxisQuaternion(int axis, double angle) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[axis] = std::sin(0.5 * angle);
  return Eigen::Quaterniond(std::cos(0.5 * angle), v.x(), v.y(), v.z());
}

// Sign of the permutation (i, j, k) of (0, 1, 2): +1 when cyclic (e_i e_j = +e_k), else -1.
double PermutationSign(int i, int j, int k) {
  return ((j - i + 3) % 3 == 1 && (k - j + 3) % 3 == 1) ? 1.0 : -1.0;
}

// The decomposition q = q_i(alpha) * q_j(beta) * q_k(gamma) (first factor leftmost), with
// i = axes[0], j = axes[1], k = axes[2] (k may equal i). Both sequences reduce to it: intrinsic
// (a0, a1, a2) is (alpha, beta, gamma) over the same axes; extrinsic (a0, a1, a2) is
// (gamma, beta, alpha) over the reversed axes.
//
// Derivation (Bernardes & Viollet 2022, redone for the leftmost-first product), with
// S = (alpha + gamma) / 2, D = (alpha - gamma) / 2, and eps the sign of the axis permutation:
//  proper Euler (k == i, m the third axis):
//    w = cos(b/2) cos S, q_i = cos(b/2) sin S, q_j = sin(b/2) cos D, eps q_m = sin(b/2) sin D;
//  Tait-Bryan, with b' = b + pi/2 and q_k replaced by eps q_k (which turns eps into +1):
//    w - q_j = sqrt2 cos(b'/2) cos D,  q_i - q_k = sqrt2 cos(b'/2) sin D,
//    w + q_j = sqrt2 sin(b'/2) cos S,  q_i + q_k = sqrt2 sin(b'/2) sin S.
// So (a, b) = r cos(b'/2) (cos, sin) of one half angle and (c, d) = r sin(b'/2) (cos, sin) of the
// other, with b' in [0, pi] (b' = b for proper Euler) and both radii non-negative.
struct Decomposition {
  double alpha = 0.0, beta = 0.0, gamma = 0.0;
  // At gimbal lock (b' at 0 or pi) only one of S or D is determined.
  bool locked = false;
  bool sum_determined = false;  // when locked: alpha + gamma is determined (else alpha - gamma)
  double determined = 0.0;      // when locked: the determined combination (alpha +- gamma), radians
};

Decomposition Decompose(const Eigen::Quaterniond& q_in, const std::array<int, 3>& axes) {
  const Eigen::Quaterniond q = q_in.normalized();
  const double qv[4] = {q.x(), q.y(), q.z(), q.w()};
  const int i = axes[0], j = axes[1];
  const bool proper = axes[0] == axes[2];
  const int k = proper ? 3 - i - j : axes[2];
  const double eps = PermutationSign(i, j, k);

  // (a, b) carries the half angle H1 with radius cos(b'/2); (c, d) carries H2 with sin(b'/2).
  double a, b, c, d;
  if (proper) {  // H1 = S, H2 = D
    a = q.w(), b = qv[i], c = qv[j], d = eps * qv[k];
  } else {  // H1 = D, H2 = S
    const double qk = eps * qv[k];
    a = q.w() - qv[j], b = qv[i] - qk, c = q.w() + qv[j], d = qv[i] + qk;
  }
  const double beta_prime = 2.0 * std::atan2(std::hypot(c, d), std::hypot(a, b));  // [0, pi]
  const double h1 = std::atan2(b, a), h2 = std::atan2(d, c);
  const double sum = 2.0 * (proper ? h1 : h2), diff = 2.0 * (proper ? h2 : h1);

  Decomposition out;
  out.beta = proper ? beta_prime : beta_prime - 0.5 * kPi;
  out.alpha = WrapAngle(0.5 * (sum + diff));
  out.gamma = WrapAngle(0.5 * (sum - diff));
  if (!proper) out.gamma *= eps;  // undo the flip of the third axis
  if (beta_prime <= kEulerGimbalLockTolerance) {
    // Proper Euler: b = 0, only S known. Tait-Bryan: b = -pi/2, only D known.
    out.locked = true;
    out.sum_determined = proper;
  } else if (beta_prime >= kPi - kEulerGimbalLockTolerance) {
    // Proper Euler: b = pi, only D known. Tait-Bryan: b = +pi/2, only S known.
    out.locked = true;
    out.sum_determined = !proper;
  }
  if (out.locked) {
    // In terms of the returned gamma (sign-corrected for Tait-Bryan), the determined combination.
    const double sign = proper ? 1.0 : eps;
    if (out.sum_determined) {
      out.determined = WrapAngle(sum);  // alpha + gamma_unflipped = alpha + sign * gamma
      out.sum_determined = sign > 0;    // alpha + gamma when sign = +1, alpha - gamma otherwise
    } else {
      out.determined = WrapAngle(diff);  // alpha - sign * gamma
      out.sum_determined = sign < 0;
    }
  }
  return out;
}

// The axes of the product form q = q_i(alpha) q_j(beta) q_k(gamma) for a sequence.
std::array<int, 3> ProductAxes(const EulerSequence& seq) {
  if (seq.intrinsic) return seq.axes;
  return {seq.axes[2], seq.axes[1], seq.axes[0]};
}

// Maps (alpha, beta, gamma) of the product form to the sequence's angle order.
Eigen::Vector3d ToSequenceOrder(double alpha, double beta, double gamma, const EulerSequence& seq) {
  if (seq.intrinsic) return Eigen::Vector3d(alpha, beta, gamma);
  return Eigen::Vector3d(gamma, beta, alpha);
}

}  // namespace

EulerSequence EulerSequence::Parse(const std::string& text) {
  if (text.size() != 3) {
    throw std::invalid_argument("Euler sequence '" + text + "': expected three letters of x, y, z");
  }
  const bool upper = std::isupper(static_cast<unsigned char>(text[0])) != 0;
  EulerSequence seq{{0, 0, 0}, upper};
  for (int n = 0; n < 3; ++n) {
    const char ch = text[n];
    const bool ch_upper = ch >= 'X' && ch <= 'Z';
    const bool ch_lower = ch >= 'x' && ch <= 'z';
    if (!ch_upper && !ch_lower) {
      throw std::invalid_argument("Euler sequence '" + text + "': '" + std::string(1, ch) +
                                  "' is not one of x, y, z (or X, Y, Z)");
    }
    if (ch_upper != upper) {
      throw std::invalid_argument("Euler sequence '" + text +
                                  "': mixes upper (intrinsic) and lower (extrinsic) case");
    }
    seq.axes[n] = ch_upper ? ch - 'X' : ch - 'x';
  }
  if (seq.axes[0] == seq.axes[1] || seq.axes[1] == seq.axes[2]) {
    throw std::invalid_argument("Euler sequence '" + text +
                                "': consecutive axes must differ (e.g. XYZ or ZXZ)");
  }
  return seq;
}

std::string EulerSequence::ToString() const {
  std::string s(3, ' ');
  for (int n = 0; n < 3; ++n) s[n] = static_cast<char>((intrinsic ? 'X' : 'x') + axes[n]);
  return s;
}

bool IsProperEuler(const EulerSequence& seq) { return seq.axes[0] == seq.axes[2]; }

Eigen::Quaterniond QuaternionFromEuler(const Eigen::Vector3d& angles, const EulerSequence& seq) {
  const Eigen::Quaterniond q0 = AxisQuaternion(seq.axes[0], angles[0]);
  const Eigen::Quaterniond q1 = AxisQuaternion(seq.axes[1], angles[1]);
  const Eigen::Quaterniond q2 = AxisQuaternion(seq.axes[2], angles[2]);
  // Intrinsic: first rotation leftmost. Extrinsic: first rotation rightmost (applied first).
  return (seq.intrinsic ? q0 * q1 * q2 : q2 * q1 * q0).normalized();
}

Eigen::Vector3d EulerFromQuaternion(const Eigen::Quaterniond& q, const EulerSequence& seq) {
  Decomposition d = Decompose(q, ProductAxes(seq));
  if (d.locked) {
    // The sequence's third angle is 0; the determined combination goes into the first angle.
    // Intrinsic: third = gamma, so alpha = determined. Extrinsic: third = alpha, so
    // gamma = determined (alpha + gamma) or -determined (alpha - gamma).
    if (seq.intrinsic) {
      d.alpha = d.determined, d.gamma = 0.0;
    } else {
      d.alpha = 0.0, d.gamma = d.sum_determined ? d.determined : WrapAngle(-d.determined);
    }
  }
  return ToSequenceOrder(d.alpha, d.beta, d.gamma, seq);
}

Eigen::Vector3d EulerFromQuaternionNear(const Eigen::Quaterniond& q, const EulerSequence& seq,
                                        const Eigen::Vector3d& previous) {
  const Decomposition d = Decompose(q, ProductAxes(seq));
  // previous in product order (alpha, beta, gamma)
  const double pa = seq.intrinsic ? previous[0] : previous[2];
  const double pb = previous[1];
  const double pg = seq.intrinsic ? previous[2] : previous[0];
  if (d.locked) {
    // alpha + s * gamma = determined (mod 2 pi). Least-squares split of the change from previous.
    const double s = d.sum_determined ? 1.0 : -1.0;
    const double r = WrapAngle(d.determined - (pa + s * pg));
    return ToSequenceOrder(pa + 0.5 * r, UnwrapNear(d.beta, pb), pg + 0.5 * s * r, seq);
  }
  const double alt_beta = IsProperEuler(seq) ? -d.beta : kPi - d.beta;
  const Eigen::Vector3d first(UnwrapNear(d.alpha, pa), UnwrapNear(d.beta, pb),
                              UnwrapNear(d.gamma, pg));
  const Eigen::Vector3d second(UnwrapNear(d.alpha + kPi, pa), UnwrapNear(alt_beta, pb),
                               UnwrapNear(d.gamma + kPi, pg));
  const Eigen::Vector3d p(pa, pb, pg);
  const Eigen::Vector3d& best =
      (first - p).squaredNorm() <= (second - p).squaredNorm() ? first : second;
  return ToSequenceOrder(best[0], best[1], best[2], seq);
}

}  // namespace hamilton
