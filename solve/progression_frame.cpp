#include "solve/progression_frame.h"

#include <cmath>
#include <optional>

#include <Eigen/Geometry>

namespace hamilton {

namespace {

constexpr double kMinDisplacementM = 0.8;

ProgressionFrame FrameAlong(int axis, bool forward, bool from_displacement) {
  ProgressionFrame out;
  out.axis = axis;
  out.forward = forward;
  out.from_displacement = from_displacement;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  x[axis] = forward ? 1.0 : -1.0;
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  out.axes.col(0) = x;
  out.axes.col(1) = z.cross(x);
  out.axes.col(2) = z;
  return out;
}

// LASI's displacement between its first and last valid samples.
std::optional<Eigen::Vector3d> Displacement(const MarkerTrajectories& t, int m) {
  int first = -1, last = -1;
  for (int f = 0; f < t.num_frames; ++f) {
    if (!t.Valid(f, m)) continue;
    if (first < 0) first = f;
    last = f;
  }
  if (first < 0) return std::nullopt;
  return t.At(last, m) - t.At(first, m);
}

std::optional<ProgressionFrame> FromPelvis(const MarkerTrajectories& t, const MarkerIndex& index) {
  const int lasi = index.Find("LASI"), rasi = index.Find("RASI");
  const int lpsi = index.Find("LPSI"), rpsi = index.Find("RPSI");
  if (lasi < 0 || rasi < 0 || lpsi < 0 || rpsi < 0) return std::nullopt;
  for (int f = 0; f < t.num_frames; ++f) {
    if (!t.Valid(f, lasi) || !t.Valid(f, rasi) || !t.Valid(f, lpsi) || !t.Valid(f, rpsi)) continue;
    Eigen::Vector3d front = (t.At(f, lasi) + t.At(f, rasi)) / 2.0;
    const Eigen::Vector3d back = (t.At(f, lpsi) + t.At(f, rpsi)) / 2.0;
    front.z() = back.z();
    const Eigen::Vector3d forward = (front - back).normalized();
    const int axis = std::abs(forward.x()) >= std::abs(forward.y()) ? 0 : 1;
    return FrameAlong(axis, forward[axis] > 0.0, false);
  }
  return std::nullopt;
}

}  // namespace

ProgressionFrame FindProgressionFrame(const MarkerTrajectories& t, const MarkerIndex& index) {
  const int lasi = index.Find("LASI");
  if (lasi >= 0) {
    if (const std::optional<Eigen::Vector3d> d = Displacement(t, lasi)) {
      const int axis = std::abs(d->x()) >= std::abs(d->y()) ? 0 : 1;
      if (std::abs((*d)[axis]) > kMinDisplacementM) return FrameAlong(axis, (*d)[axis] > 0.0, true);
    }
  }
  if (const std::optional<ProgressionFrame> p = FromPelvis(t, index)) return *p;
  return ProgressionFrame{};
}

}  // namespace hamilton
