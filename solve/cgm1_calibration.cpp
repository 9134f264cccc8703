#include "solve/cgm1_calibration.h"

#include <cmath>

#include "core/error.h"
#include "solve/cgm1_measurements.h"
#include "solve/cgm1_static_offsets.h"
#include "solve/marker_frame.h"

namespace hamilton {

namespace {

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// Each marker's mean over the valid samples of frames [first, last].
PointSet MeanPoints(const MarkerTrajectories& trial, const MarkerIndex& index, int first,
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

void CheckMarkers(const MarkerIndex& index, const std::vector<std::string>& needed,
                  const std::string& file) {
  const std::vector<std::string> missing = index.Missing(needed);
  if (!missing.empty())
    throw InputError(file, "POINT:LABELS",
                     "the static trial lacks markers the model needs: " + Join(missing));
}

void SetHipCentres(Cgm1Subject* subject) {
  const double mean_leg = (subject->left.leg_length_m + subject->right.leg_length_m) / 2.0;
  for (bool is_left : {true, false}) {
    Cgm1Side& side = subject->side(is_left);
    DavisHipInput in;
    in.mean_leg_length_m = mean_leg;
    in.asis_trochanter_distance_m = side.asis_trochanter_m;
    in.inter_asis_distance_m = subject->inter_asis_m;
    in.marker_radius_m = subject->marker_radius_m();
    side.hip_centre_in_pelvis = DavisHipCentreInPelvis(in, is_left);
  }
}

}  // namespace

std::string Cgm1CalibrationOptions::Check() const {
  if (first_frame < 0) return "first_frame must be >= 0";
  if (last_frame >= 0 && last_frame < first_frame) return "last_frame must be >= first_frame";
  if (!(default_marker_diameter_mm > 0.0)) return "default_marker_diameter_mm must be > 0";
  return "";
}

Cgm1Calibration CalibrateCgm1(const Model& model, const MarkerTrajectories& trial,
                              const std::string& file, const SubjectMeasurements& measurements,
                              const Cgm1CalibrationOptions& options) {
  const std::string problem = options.Check();
  if (!problem.empty()) throw std::invalid_argument("Cgm1CalibrationOptions: " + problem);
  const MarkerIndex index(trial);
  CheckMarkers(index, model.markers, file);
  const int last = options.last_frame < 0 ? trial.num_frames - 1
                                          : std::min(options.last_frame, trial.num_frames - 1);
  CheckInput(options.first_frame <= last, file, "frames", "no static frame to calibrate on");

  Cgm1Calibration out;
  out.summary.frames_used = last - options.first_frame + 1;
  const PointSet means = MeanPoints(trial, index, options.first_frame, last);
  StaticGeometry geometry;
  geometry.inter_asis_m = Distance(means, "LASI", "RASI");
  geometry.left_leg_length_m = LegFromMarkers(means, true);
  geometry.right_leg_length_m = LegFromMarkers(means, false);
  ResolveCgm1Measurements(measurements, geometry, options, &out.subject, &out.summary);
  SetHipCentres(&out.subject);
  ComputeCgm1StaticOffsets(model, means, file, &out.subject, &out.summary);
  out.rigid = BuildCgm1RigidSkeleton(model, out.subject, means, file);
  out.summary.residuals =
      Cgm1StaticResiduals(model, trial, index, out.subject, options.first_frame, last);
  return out;
}

}  // namespace hamilton
