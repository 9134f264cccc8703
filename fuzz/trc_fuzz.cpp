// libFuzzer target for the TRC reader (and the writer on what it reads). Only InputError, the
// documented answer to bad input, may escape the parser; anything else (a crash, a sanitizer
// report, another exception) is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "core/io/trc.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  hamilton::MarkerTrajectories trajectories;
  try {
    trajectories = hamilton::ParseTrc(text, "fuzz.trc");
  } catch (const hamilton::InputError&) {
    return 0;
  }
  // What was read must be writable, and the written text readable.
  const std::string written = hamilton::FormatTrc(trajectories);
  try {
    hamilton::ParseTrc(written, "written.trc");
  } catch (const hamilton::InputError&) {
    // Possible only when metres overflow to infinity as millimetres.
  }
  return 0;
}
