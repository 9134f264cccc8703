#pragma once
// One way to report bad input: an InputError names the file, the place in it (a line, a byte
// offset, a TOML key) and what is wrong. The `hamilton` program maps it to exit status 2; any other
// exception is an internal failure (exit status 1).

#include <sstream>
#include <stdexcept>
#include <string>

namespace hamilton {

class InputError : public std::runtime_error {
 public:
  // `file` may be empty for errors in command-line arguments; `place` is e.g. "line 12",
  // "byte 512", "[cam_01].matrix".
  InputError(std::string file, std::string place, const std::string& what)
      : std::runtime_error(Format(file, place, what)),
        file_(std::move(file)),
        place_(std::move(place)) {}

  const std::string& file() const { return file_; }
  const std::string& place() const { return place_; }

 private:
  static std::string Format(const std::string& file, const std::string& place,
                            const std::string& what) {
    std::ostringstream out;
    if (!file.empty()) out << file;
    if (!place.empty()) out << (file.empty() ? "" : ": ") << place;
    if (!file.empty() || !place.empty()) out << ": ";
    out << what;
    return out.str();
  }
  std::string file_;
  std::string place_;
};

// Throws InputError(file, place, what) unless `condition` holds.
inline void CheckInput(bool condition, const std::string& file, const std::string& place,
                       const std::string& what) {
  if (!condition) throw InputError(file, place, what);
}

// Throws std::invalid_argument for a programming error in an Options struct or an argument.
inline void CheckArgument(bool condition, const std::string& what) {
  if (!condition) throw std::invalid_argument(what);
}

}  // namespace hamilton
