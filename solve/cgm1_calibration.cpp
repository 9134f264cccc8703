#include "solve/cgm1_calibration.h"

#include <cmath>

#include "core/error.h"
#include "solve/cgm1_measurements.h"
#include "solve/cgm1_static_offsets.h"
#include "solve/marker_frame.h"
#include "solve/static_trial.h"

namespace hamilton {

namespace {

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
  CheckStaticMarkers(index, model.markers, file);
  const int last = StaticLastFrame(trial, options, file);

  Cgm1Calibration out;
  out.summary.frames_used = last - options.first_frame + 1;
  const PointSet means = StaticMeanPoints(trial, index, options.first_frame, last);
  ResolveCgm1Measurements(measurements, MeasureStaticGeometry(means), options, &out.subject,
                          &out.summary);
  SetHipCentres(&out.subject);
  out.subject.functional_centres = options.functional_centres;
  ComputeCgm1StaticOffsets(model, means, file, &out.subject, &out.summary);
  out.rigid = BuildCgm1RigidSkeleton(model, out.subject, means, file);
  out.summary.residuals =
      Cgm1StaticResiduals(model, trial, index, out.subject, options.first_frame, last);
  return out;
}

}  // namespace hamilton
