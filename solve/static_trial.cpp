#include "solve/static_trial.h"

#include <algorithm>

#include "core/error.h"

namespace hamilton {

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

PointSet StaticMeanPoints(const MarkerTrajectories& trial, const MarkerIndex& index, int first,
                          int last) {
  PointSet means;
  for (int m = 0; m < trial.num_markers(); ++m) {
    const std::string name(BareMarkerLabel(trial.labels[m]));
    if (index.Find(name) != m) continue;  // a duplicate label: the first one counts
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (int f = first; f <= last; ++f) {
      if (!trial.Valid(f, m)) continue;
      sum += trial.At(f, m);
      ++n;
    }
    if (n > 0) means.Set(name, sum / n);
  }
  return means;
}

namespace {

std::optional<double> Distance(const PointSet& p, const char* a, const char* b) {
  const std::optional<Eigen::Vector3d> pa = p.Find(a), pb = p.Find(b);
  if (!pa || !pb) return std::nullopt;
  return (*pa - *pb).norm();
}

std::optional<double> LegFromMarkers(const PointSet& p, bool is_left) {
  const std::string s = is_left ? "L" : "R";
  const std::optional<double> upper = Distance(p, (s + "ASI").c_str(), (s + "KNE").c_str());
  const std::optional<double> lower = Distance(p, (s + "KNE").c_str(), (s + "ANK").c_str());
  if (!upper || !lower) return std::nullopt;
  return *upper + *lower;
}

}  // namespace

void CheckStaticMarkers(const MarkerIndex& index, const std::vector<std::string>& needed,
                        const std::string& file) {
  const std::vector<std::string> missing = index.Missing(needed);
  if (!missing.empty())
    throw InputError(file, "POINT:LABELS",
                     "the static trial lacks markers the model needs: " + JoinNames(missing));
}

StaticGeometry MeasureStaticGeometry(const PointSet& means) {
  StaticGeometry geometry;
  geometry.inter_asis_m = Distance(means, "LASI", "RASI");
  geometry.left_leg_length_m = LegFromMarkers(means, true);
  geometry.right_leg_length_m = LegFromMarkers(means, false);
  return geometry;
}

int StaticLastFrame(const MarkerTrajectories& trial, const Cgm1CalibrationOptions& options,
                    const std::string& file) {
  const int last = options.last_frame < 0 ? trial.num_frames - 1
                                          : std::min(options.last_frame, trial.num_frames - 1);
  CheckInput(options.first_frame <= last, file, "frames", "no static frame to calibrate on");
  return last;
}

}  // namespace hamilton
