#pragma once
// The subject measurements of the Conventional Gait Model: each value looked up under Vicon's
// name, checked against a plausible range (InputError naming the source and the key), or taken
// from the model's regression or the static trial when absent (or zero, as Vicon writes unset
// values), and recorded in the summary with its unit and source.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/subject.h"
#include "solve/cgm1_calibration.h"
#include "solve/cgm1_subject.h"

namespace hamilton {

// Static-trial geometry the regressions use, metres (nullopt when the markers are absent).
struct StaticGeometry {
  std::optional<double> inter_asis_m;
  std::optional<double> left_leg_length_m;  // ASIS -> knee marker -> ankle marker
  std::optional<double> right_leg_length_m;
};

// Fills the measurements of `subject` (everything but what calibration computes).
void ResolveCgm1Measurements(const SubjectMeasurements& measurements,
                             const StaticGeometry& geometry, const Cgm1CalibrationOptions& options,
                             Cgm1Subject* subject, Cgm1CalibrationSummary* summary);

// Names of inputs that calibration computes and therefore ignores.
const std::vector<std::string>& Cgm1ComputedParameterNames();

}  // namespace hamilton
