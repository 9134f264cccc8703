#include <cstdarg>
#include <cstdio>
#include <sstream>

#include "solve/cgm1_calibration.h"

namespace hamilton {

namespace {

std::string Line(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Line(const char* format, ...) {
  char buffer[256];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof(buffer), format, args);
  va_end(args);
  return std::string(buffer) + "\n";
}

void Measurements(const char* title, const std::vector<UsedMeasurement>& list,
                  std::ostringstream* out) {
  if (list.empty()) return;
  *out << title << ":\n";
  for (const UsedMeasurement& m : list)
    *out << Line("  %-28s %12.6g %-4s %s", m.name.c_str(), m.value, m.unit.c_str(),
                 m.source.c_str());
}

}  // namespace

std::string Cgm1CalibrationSummary::Format() const {
  std::ostringstream out;
  out << "static frames used: " << frames_used << "\n";
  Measurements("measurements", used, &out);
  Measurements("computed from the static trial", computed, &out);
  if (!ignored_inputs.empty()) {
    out << "ignored inputs (calibration computes them):";
    for (const std::string& n : ignored_inputs) out << " " << n;
    out << "\n";
  }
  if (!residuals.empty()) {
    out << "marker residuals (distance from the marker's mean position in its segment):\n";
    out << Line("  %-8s %-14s %9s %9s %7s", "marker", "segment", "rms mm", "max mm", "frames");
    for (const MarkerResidual& r : residuals)
      out << Line("  %-8s %-14s %9.3f %9.3f %7d", r.marker.c_str(), r.segment.c_str(), r.rms_mm,
                  r.max_mm, r.frames);
  }
  return out.str();
}

}  // namespace hamilton
