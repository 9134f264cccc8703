// libFuzzer target for the TOML readers (rig.toml, session.toml, skeleton.toml, board tables):
// any input must either parse or throw InputError; anything else (a crash, another exception, a
// sanitizer report) is a bug. Build with -DHAMILTON_BUILD_FUZZ=ON and clang.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "core/io/text_io.h"

namespace {

// One temporary file per fuzzing process, rewritten for every input.
const std::filesystem::path& InputPath() {
  static const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("hamilton_toml_fuzz_" + std::to_string(getpid()) + ".toml");
  return path;
}

template <typename Read>
void Try(Read&& read) {
  try {
    read();
  } catch (const hamilton::InputError&) {
    // Bad input, reported properly.
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path& path = InputPath();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  Try([&] { hamilton::ReadRigToml(path); });
  Try([&] { hamilton::ReadSessionToml(path); });
  Try([&] { hamilton::ReadSkeletonToml(path); });
  Try([&] { hamilton::ReadBoardToml(path); });
  return 0;
}
