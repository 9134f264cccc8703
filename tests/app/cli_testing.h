#pragma once
// Running the real `hamilton` program from a test (HAMILTON_PROGRAM, set by tests/app/CMake).
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace hamilton::testing {

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr
};

inline Result Hamilton(const std::string& arguments) {
  const std::string command = std::string(HAMILTON_PROGRAM) + " " + arguments + " 2>&1";
  Result result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

inline void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace hamilton::testing
