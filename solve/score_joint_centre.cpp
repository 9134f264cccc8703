#include "solve/score_joint_centre.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <Eigen/Dense>

#include "core/rotation/averaging.h"
#include "core/rotation/conversions.h"

namespace hamilton {

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

// The stacked system of the header: rows 3f..3f+2 are frame f.
void BuildSystem(const std::vector<Rigid3d>& parent, const std::vector<Rigid3d>& child,
                 Eigen::MatrixXd* a, Eigen::VectorXd* b) {
  const Eigen::Index n = static_cast<Eigen::Index>(parent.size());
  a->resize(3 * n, 6);
  b->resize(3 * n);
  for (Eigen::Index f = 0; f < n; ++f) {
    a->block<3, 3>(3 * f, 0) = parent[f].RotationMatrix();
    a->block<3, 3>(3 * f, 3) = -child[f].RotationMatrix();
    b->segment<3>(3 * f) = child[f].translation - parent[f].translation;
  }
}

double ResidualRmsMm(const std::vector<Rigid3d>& parent, const std::vector<Rigid3d>& child,
                     const Eigen::Vector3d& c_p, const Eigen::Vector3d& c_c) {
  double sum = 0.0;
  for (size_t f = 0; f < parent.size(); ++f)
    sum += (parent[f] * c_p - child[f] * c_c).squaredNorm();
  return std::sqrt(sum / static_cast<double>(parent.size())) * 1e3;
}

}  // namespace

std::string ScoreOptions::Check() const {
  if (!(min_second_range_deg >= 0.0 && min_second_range_deg < 180.0))
    return "min_second_range_deg must be in [0, 180)";
  if (min_frames < 3) return "min_frames must be >= 3";
  if (!(min_hinge_range_deg >= 0.0 && min_hinge_range_deg < 180.0))
    return "min_hinge_range_deg must be in [0, 180)";
  return "";
}

std::array<double, 3> PrincipalRotationRanges(const std::vector<Eigen::Quaterniond>& rotations) {
  if (rotations.empty()) return {0.0, 0.0, 0.0};
  const Eigen::Quaterniond mean = AverageRotations(rotations).mean;
  std::vector<Eigen::Vector3d> v;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Quaterniond& q : rotations) {
    v.push_back(
        QuaternionLog(InHemisphereOf(mean.conjugate() * q, Eigen::Quaterniond::Identity())));
    centroid += v.back();
  }
  centroid /= static_cast<double>(v.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& x : v) scatter += (x - centroid) * (x - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  std::array<double, 3> range{};
  for (int k = 0; k < 3; ++k) {  // eigenvalues ascending: axis 2 is the largest
    const Eigen::Vector3d axis = eigen.eigenvectors().col(2 - k);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Eigen::Vector3d& x : v) {
      lo = std::min(lo, x.dot(axis));
      hi = std::max(hi, x.dot(axis));
    }
    range[k] = (hi - lo) * kDeg;
  }
  return range;
}

namespace {

// Frames and principal ranges; a message when the frames are too few.
ScoreSummary MeasureMotion(const std::vector<Rigid3d>& parent, const std::vector<Rigid3d>& child,
                           const ScoreOptions& options) {
  if (const std::string problem = options.Check(); !problem.empty())
    throw std::invalid_argument("ScoreOptions: " + problem);
  if (parent.size() != child.size())
    throw std::invalid_argument("ScoreJointCentre: parent and child frame counts differ");
  ScoreSummary out;
  out.frames = static_cast<int>(parent.size());
  std::vector<Eigen::Quaterniond> relative;
  for (size_t f = 0; f < parent.size(); ++f)
    relative.push_back(parent[f].rotation.conjugate() * child[f].rotation);
  out.range_deg = PrincipalRotationRanges(relative);
  if (out.frames < options.min_frames)
    out.message = std::to_string(out.frames) + " frames with both segments (want at least " +
                  std::to_string(options.min_frames) + ")";
  return out;
}

// True, with the refusal in out->message, when `range_deg` is below `min_deg`; `need` says what
// is needed, with a %.0f for min_deg.
bool TooLittle(double range_deg, double min_deg, const char* need, ScoreSummary* out) {
  if (range_deg >= min_deg) return false;
  char what[200], text[320];
  std::snprintf(what, sizeof(what), need, min_deg);
  std::snprintf(text, sizeof(text),
                "too little motion: rotation ranges %.1f, %.1f, %.1f degrees; %s",
                out->range_deg[0], out->range_deg[1], out->range_deg[2], what);
  out->message = text;
  return true;
}

// The solution [c_p; c_c] and its residual into `out`, which becomes ok.
void Accept(const std::vector<Rigid3d>& parent, const std::vector<Rigid3d>& child,
            const Eigen::Matrix<double, 6, 1>& x, ScoreSummary* out) {
  out->centre_in_parent = x.head<3>();
  out->centre_in_child = x.tail<3>();
  out->residual_rms_mm = ResidualRmsMm(parent, child, out->centre_in_parent, out->centre_in_child);
  out->ok = true;
}

}  // namespace

ScoreSummary ScoreJointCentre(const std::vector<Rigid3d>& parent, const std::vector<Rigid3d>& child,
                              const ScoreOptions& options) {
  ScoreSummary out = MeasureMotion(parent, child, options);
  if (!out.message.empty()) return out;
  if (TooLittle(out.range_deg[1], options.min_second_range_deg,
                "the second must be at least %.0f degrees to fix the centre (move the joint about "
                "two axes, e.g. a star-arc or circumduction of the hip)",
                &out))
    return out;
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  BuildSystem(parent, child, &a, &b);
  Accept(parent, child, a.colPivHouseholderQr().solve(b), &out);
  return out;
}

ScoreSummary ScoreHingeCentre(const std::vector<Rigid3d>& parent, const std::vector<Rigid3d>& child,
                              const Eigen::Vector3d& near_in_parent, const ScoreOptions& options,
                              Eigen::Vector3d* axis_in_parent) {
  ScoreSummary out = MeasureMotion(parent, child, options);
  if (!out.message.empty()) return out;
  if (TooLittle(out.range_deg[0], options.min_hinge_range_deg,
                "a hinge's first must be at least %.0f degrees to fix its axis (flex and extend "
                "the joint)",
                &out))
    return out;
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  BuildSystem(parent, child, &a, &b);
  // Singular values come largest first: the last is the axis direction, left out of the solve.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  Eigen::Matrix<double, 6, 1> x = Eigen::Matrix<double, 6, 1>::Zero();
  for (int k = 0; k < 5; ++k)
    x += svd.matrixU().col(k).dot(b) / svd.singularValues()(k) * svd.matrixV().col(k);
  const Eigen::Matrix<double, 6, 1> v = svd.matrixV().col(5);
  // Slide along the axis (both segments' centres move together) to the point nearest the guess.
  const double t = v.head<3>().dot(near_in_parent - x.head<3>()) / v.head<3>().squaredNorm();
  Accept(parent, child, x + t * v, &out);
  if (axis_in_parent) *axis_in_parent = v.head<3>().normalized();
  return out;
}

}  // namespace hamilton
