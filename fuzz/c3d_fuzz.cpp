// libFuzzer target for the C3D reader (and the writer on what it reads). Only InputError, the
// documented answer to bad input, may escape the parser; anything else (a crash, a sanitizer
// report, another exception, a read -> write -> read that changes the data) is a finding.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <stdexcept>

#include "core/error.h"
#include "core/io/c3d.h"

namespace {

bool SamePoints(const hamilton::C3dFile& a, const hamilton::C3dFile& b) {
  if (a.points.size() != b.points.size() || a.analog.size() != b.analog.size()) return false;
  for (size_t i = 0; i < a.points.size(); ++i) {
    const hamilton::C3dPoint& p = a.points[i];
    const hamilton::C3dPoint& q = b.points[i];
    if (p.Valid() != q.Valid()) return false;
    if (p.Valid() && (p.x != q.x || p.y != q.y || p.z != q.z || p.residual != q.residual ||
                      p.camera_mask != q.camera_mask))
      return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  hamilton::C3dFile file;
  try {
    file = hamilton::ParseC3d(std::span<const uint8_t>(data, size), "fuzz.c3d");
  } catch (const hamilton::InputError&) {
    return 0;
  }
  // The accessors on whatever was read.
  file.PointLabels();
  file.AnalogLabels();
  file.PointRateHz();
  for (int c = 0; c < file.num_analog_channels && c < 4; ++c) file.AnalogChannelValues(c);
  for (const hamilton::C3dGroup& g : file.groups)
    for (const hamilton::C3dParameter& p : g.parameters) {
      p.Strings();
      if (p.NumElements() > 0) p.UnsignedNumber(p.NumElements() - 1);
    }
  try {
    hamilton::C3dToTrajectories(file);
  } catch (const hamilton::InputError&) {
    // Unsupported POINT:UNITS.
  }
  // What was read must be writable (unless a parameter cannot be stored, e.g. an empty name), and
  // the written bytes must read back to the same points.
  std::vector<uint8_t> written;
  try {
    written = hamilton::SerializeC3d(file);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  const hamilton::C3dFile again = hamilton::ParseC3d(written, "written.c3d");
  if (!SamePoints(file, again)) std::abort();
  return 0;
}
