#pragma once
// A subject's measurements under the names of Vicon's subject parameters (LeftLegLength,
// InterAsisDistance, MarkerDiameter, ...; DESIGN.md "subject.toml"), in the units those files use:
// millimetres, kilograms, radians. Each value remembers where it came from, so that a summary can
// say which value a calibration used.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hamilton {

struct SubjectValue {
  double value = 0.0;
  std::string source;  // "subject.toml", "FILE.vsk", "PROCESSING of static.c3d", "estimated", ...
};

struct SubjectMeasurements {
  std::map<std::string, SubjectValue, std::less<>> values;

  std::optional<double> Get(std::string_view name) const;
  const SubjectValue* Find(std::string_view name) const;
  void Set(const std::string& name, double value, const std::string& source) {
    values[name] = SubjectValue{value, source};
  }
  // Adds every value of `fallback` this one does not have (this one wins).
  void MergeFallback(const SubjectMeasurements& fallback);
};

// The Vicon subject-parameter name of a C3D PROCESSING parameter: "LLegLength" ->
// "LeftLegLength", "RAsisTrocanterDistance" -> "RightAsisTrocanterDistance"; names without a
// side prefix (InterAsisDistance, Bodymass, ...) are kept.
std::string ViconNameFromProcessing(std::string_view processing_name);

}  // namespace hamilton
