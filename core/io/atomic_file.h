#pragma once
// Writers never leave a half-written or clobbered file behind: they write to a temporary file
// beside the target and rename it over the target only when everything was written.

#include <filesystem>
#include <fstream>
#include <functional>
#include <ostream>
#include <string>

namespace hamilton {

// Calls `write(stream)` on a temporary file in the target's folder (creating the folder), then
// renames it to `path`. On any failure (an exception from `write`, a stream error) the temporary
// file is removed, `path` is untouched and the exception propagates (stream errors as
// std::runtime_error naming the file).
void WriteFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write, bool binary = false);

// The same for writers that stream: the file is written piece by piece through stream() (which
// may seek back, to patch a header), and only Commit() renames it over `path`. Destroyed without a
// Commit() (an exception, an abandoned take), the temporary file is removed and `path` untouched.
class AtomicFileStream {
 public:
  explicit AtomicFileStream(const std::filesystem::path& path, bool binary = false);
  ~AtomicFileStream();
  AtomicFileStream(const AtomicFileStream&) = delete;
  AtomicFileStream& operator=(const AtomicFileStream&) = delete;

  std::fstream& stream() { return out_; }
  const std::filesystem::path& temporary_path() const { return temporary_; }
  // Flushes, checks the stream (std::runtime_error naming the file on a write error) and renames.
  void Commit();

 private:
  std::filesystem::path path_, temporary_;
  std::fstream out_;
  bool committed_ = false;
};

// Reads a whole file; throws InputError naming the file when it cannot be opened.
std::string ReadFileToString(const std::filesystem::path& path);

}  // namespace hamilton
