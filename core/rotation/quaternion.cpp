#include "core/rotation/quaternion.h"

#include <cmath>
#include <stdexcept>

namespace hamilton {

double Norm(const Quaternion& q) {
  // hypot avoids overflow and underflow of the squares for extreme magnitudes.
  return std::hypot(std::hypot(q.w, q.x), std::hypot(q.y, q.z));
}

Quaternion Inverse(const Quaternion& q) {
  const double n2 = SquaredNorm(q);
  if (n2 == 0.0) throw std::domain_error("Inverse: the zero quaternion has no inverse");
  return (1.0 / n2) * Conjugate(q);
}

}  // namespace hamilton
