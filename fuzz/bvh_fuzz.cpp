// libFuzzer target for the BVH reader, and for the writer, forward kinematics and the unit and axis
// conversions on what it reads. Only InputError, the documented answer to bad input, may escape the
// parser; anything else (a crash, a sanitizer report, another exception) is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "core/io/bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  hamilton::BvhMotion motion;
  try {
    motion = hamilton::ParseBvh(text, "fuzz.bvh");
  } catch (const hamilton::InputError&) {
    return 0;
  }
  if (motion.num_frames() > 0) {
    hamilton::BvhJointPositions(motion, 0);
    hamilton::BvhJointPositions(motion, motion.num_frames() - 1);
  }
  // What was read must be writable, and the written text readable.
  hamilton::ParseBvh(hamilton::FormatBvh(motion), "written.bvh");
  hamilton::BvhYUpToZUp(&motion);
  hamilton::ScaleBvh(&motion, 0.01);
  hamilton::FormatBvh(motion, 3);
  return 0;
}
