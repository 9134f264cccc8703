#include "solve/cgm1_measurements.h"

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "solve/pig_geometry.h"

namespace hamilton {

namespace {

constexpr double kMm = 1e-3;

struct Range {
  const char* unit;
  double lo, hi;
};
constexpr Range kLength{"mm", 300.0, 1500.0};  // leg lengths
constexpr Range kInterAsis{"mm", 100.0, 500.0};
constexpr Range kAsisTrochanter{"mm", 10.0, 200.0};
constexpr Range kJointWidth{"mm", 10.0, 250.0};
constexpr Range kMarkerDiameter{"mm", 1.0, 60.0};
constexpr Range kSmallLength{"mm", 0.0, 200.0};  // shoulder offset, hand thickness
constexpr Range kSole{"mm", -50.0, 50.0};
constexpr Range kTorsion{"rad", -1.6, 1.6};
constexpr Range kRotation{"rad", -1.0, 1.0};  // the chord's rotation offsets, about 57 degrees

std::string Number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// Looks values up, checks them and records what was used.
class Resolver {
 public:
  Resolver(const SubjectMeasurements& m, Cgm1CalibrationSummary* s) : m_(m), s_(s) {}

  // The value in the file's unit, or nullopt when absent (or 0 with zero_is_unset: Vicon writes 0
  // for values it will compute).
  std::optional<double> Find(const std::string& name, const Range& range, bool zero_is_unset) {
    const SubjectValue* v = m_.Find(name);
    if (!v || (zero_is_unset && v->value == 0.0)) return std::nullopt;
    if (!(v->value >= range.lo && v->value <= range.hi))
      throw InputError(v->source, name,
                       "value " + Number(v->value) + " " + range.unit + " is out of range [" +
                           Number(range.lo) + ", " + Number(range.hi) + "]");
    Record(name, v->value, range.unit, v->source);
    return v->value;
  }
  double Or(const std::string& name, const Range& range, double fallback, const std::string& how,
            bool zero_is_unset = true) {
    if (const std::optional<double> v = Find(name, range, zero_is_unset)) return *v;
    Record(name, fallback, range.unit, how);
    return fallback;
  }
  double Required(const std::string& name, const Range& range) {
    if (const std::optional<double> v = Find(name, range, true)) return *v;
    throw InputError("", name,
                     "missing: the model needs it and has no regression for it (give it in "
                     "subject.toml or a .vsk)");
  }
  void Record(const std::string& name, double value, const char* unit, const std::string& source) {
    s_->used.push_back(UsedMeasurement{name, value, unit, source});
  }

 private:
  const SubjectMeasurements& m_;
  Cgm1CalibrationSummary* s_;
};

double LegLength(Resolver& r, const std::string& side, const std::optional<double>& from_static) {
  const std::string name = side + "LegLength";
  if (const std::optional<double> v = r.Find(name, kLength, true)) return *v * kMm;
  if (!from_static)
    throw InputError("", name, "missing, and the static trial lacks the markers to estimate it");
  r.Record(name, *from_static / kMm, "mm", "estimated: static trial, ASIS -> KNE -> ANK");
  return *from_static;
}

// A yes/no setting of this side (LeftFlatFoot) or of both (FlatFoot), recorded as 1 or 0.
bool Flag(Resolver& r, const SubjectMeasurements& m, const std::string& sided,
          const std::string& both) {
  for (const std::string& name : {sided, both})
    if (const SubjectValue* v = m.Find(name)) {
      r.Record(sided, v->value != 0.0 ? 1.0 : 0.0, "", v->source);
      return v->value != 0.0;
    }
  r.Record(sided, 0.0, "", "default");
  return false;
}

void ResolveSide(Resolver& r, const SubjectMeasurements& m, const std::string& side,
                 Cgm1Side* out) {
  out->asis_trochanter_m = r.Or(side + "AsisTrocanterDistance", kAsisTrochanter,
                                AsisTrochanterFromLegLength(out->leg_length_m) / kMm,
                                "estimated: 0.1288 LegLength - 48.56 mm") *
                           kMm;
  out->knee_width_m = r.Required(side + "KneeWidth", kJointWidth) * kMm;
  out->ankle_width_m = r.Required(side + "AnkleWidth", kJointWidth) * kMm;
  out->tibial_torsion_rad = r.Or(side + "TibialTorsion", kTorsion, 0.0, "default", false);
  out->thigh_rotation_rad = r.Or(side + "ThighRotation", kRotation, 0.0, "default", false);
  out->shank_rotation_rad = r.Or(side + "ShankRotation", kRotation, 0.0, "default", false);
  out->flat_foot = Flag(r, m, side + "FlatFoot", "FlatFoot");
  out->sole_delta_m = r.Or(side + "SoleDelta", kSole, 0.0, "default", false) * kMm;
  out->shoulder_offset_m = r.Or(side + "ShoulderOffset", kSmallLength, 0.0, "absent") * kMm;
  out->elbow_width_m = r.Or(side + "ElbowWidth", kJointWidth, 0.0, "absent") * kMm;
  out->wrist_width_m = r.Or(side + "WristWidth", kSmallLength, 0.0, "absent") * kMm;
  out->hand_thickness_m = r.Or(side + "HandThickness", kSmallLength, 0.0, "absent") * kMm;
}

}  // namespace

const std::vector<std::string>& Cgm1ComputedParameterNames() {
  static const std::vector<std::string> names = {
      "LeftStaticPlantFlex", "RightStaticPlantFlex", "LeftStaticRotOff", "RightStaticRotOff",
      "LeftAnkleAbAdd",      "RightAnkleAbAdd",      "HeadOffset",       "PelvisLength"};
  return names;
}

void ResolveCgm1Measurements(const SubjectMeasurements& m, const StaticGeometry& geometry,
                             const Cgm1CalibrationOptions& options, Cgm1Subject* subject,
                             Cgm1CalibrationSummary* summary) {
  Resolver r(m, summary);
  subject->marker_diameter_m =
      r.Or("MarkerDiameter", kMarkerDiameter, options.default_marker_diameter_mm, "default") * kMm;
  subject->left.leg_length_m = LegLength(r, "Left", geometry.left_leg_length_m);
  subject->right.leg_length_m = LegLength(r, "Right", geometry.right_leg_length_m);
  if (const std::optional<double> v = r.Find("InterAsisDistance", kInterAsis, true)) {
    subject->inter_asis_m = *v * kMm;
  } else {
    if (!geometry.inter_asis_m) throw InputError("", "InterAsisDistance", "missing, and no ASIS");
    subject->inter_asis_m = *geometry.inter_asis_m;
    r.Record("InterAsisDistance", *geometry.inter_asis_m / kMm, "mm",
             "estimated: static trial, |LASI - RASI|");
  }
  ResolveSide(r, m, "Left", &subject->left);
  ResolveSide(r, m, "Right", &subject->right);
  subject->head_flat = Flag(r, m, "HeadFlat", "HeadFlat");
  for (const std::string& name : Cgm1ComputedParameterNames())
    if (m.Find(name)) summary->ignored_inputs.push_back(name);
}

}  // namespace hamilton
