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

// The progression frame from the pelvis's forward direction (PSIS to ASIS) in frame f of t, when
// the four markers are there.
std::optional<ProgressionFrame> FromPelvis(const MarkerTrajectories& t, int f, int lasi, int rasi,
                                           int lpsi, int rpsi) {
  if (!t.Valid(f, lasi) || !t.Valid(f, rasi) || !t.Valid(f, lpsi) || !t.Valid(f, rpsi))
    return std::nullopt;
  Eigen::Vector3d front = (t.At(f, lasi) + t.At(f, rasi)) / 2.0;
  const Eigen::Vector3d back = (t.At(f, lpsi) + t.At(f, rpsi)) / 2.0;
  front.z() = back.z();
  const Eigen::Vector3d forward = (front - back).normalized();
  const int axis = std::abs(forward.x()) >= std::abs(forward.y()) ? 0 : 1;
  return FrameAlong(axis, forward[axis] > 0.0, false);
}

}  // namespace

ProgressionFinder::ProgressionFinder(const MarkerIndex& index)
    : lasi_(index.Find("LASI")),
      rasi_(index.Find("RASI")),
      lpsi_(index.Find("LPSI")),
      rpsi_(index.Find("RPSI")) {}

void ProgressionFinder::Add(const MarkerTrajectories& t) {
  const bool pelvis = lasi_ >= 0 && rasi_ >= 0 && lpsi_ >= 0 && rpsi_ >= 0;
  for (int f = 0; f < t.num_frames; ++f) {
    if (lasi_ >= 0 && t.Valid(f, lasi_)) {
      if (!lasi_first_) lasi_first_ = t.At(f, lasi_);
      lasi_last_ = t.At(f, lasi_);
    }
    if (pelvis && !from_pelvis_) from_pelvis_ = FromPelvis(t, f, lasi_, rasi_, lpsi_, rpsi_);
  }
}

ProgressionFrame ProgressionFinder::Result() const {
  if (lasi_first_) {  // LASI's displacement between its first and last valid samples
    const Eigen::Vector3d d = *lasi_last_ - *lasi_first_;
    const int axis = std::abs(d.x()) >= std::abs(d.y()) ? 0 : 1;
    if (std::abs(d[axis]) > kMinDisplacementM) return FrameAlong(axis, d[axis] > 0.0, true);
  }
  if (from_pelvis_) return *from_pelvis_;
  return ProgressionFrame{};
}

ProgressionFrame FindProgressionFrame(const MarkerTrajectories& t, const MarkerIndex& index) {
  ProgressionFinder finder(index);
  finder.Add(t);
  return finder.Result();
}

}  // namespace hamilton
