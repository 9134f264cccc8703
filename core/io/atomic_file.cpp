#include "core/io/atomic_file.h"

#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "core/error.h"

namespace hamilton {

namespace fs = std::filesystem;

namespace {

fs::path TemporaryBeside(const fs::path& path) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  std::random_device device;
  return path.string() + ".tmp-" + std::to_string(device() % 1000000000u);
}

}  // namespace

void WriteFileAtomically(const fs::path& path, const std::function<void(std::ostream&)>& write,
                         bool binary) {
  AtomicFileStream file(path, binary);
  write(file.stream());
  file.Commit();
}

AtomicFileStream::AtomicFileStream(const fs::path& path, bool binary)
    : path_(path), temporary_(TemporaryBeside(path)) {
  const std::ios::openmode mode = std::ios::out | std::ios::trunc;
  out_.open(temporary_, binary ? mode | std::ios::binary : mode);
  if (!out_) throw std::runtime_error(path.string() + ": cannot open for writing");
}

AtomicFileStream::~AtomicFileStream() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;
  fs::remove(temporary_, ignored);
}

void AtomicFileStream::Commit() {
  out_.flush();
  if (!out_) throw std::runtime_error(path_.string() + ": write failed (disk full?)");
  out_.close();
  if (out_.fail()) throw std::runtime_error(path_.string() + ": write failed (disk full?)");
  fs::rename(temporary_, path_);
  committed_ = true;
}

std::string ReadFileToString(const fs::path& path) {
  // One fread into a buffer sized from the file: an ostringstream of rdbuf() was ~3x slower on the
  // 100 MB centroid files of long takes.
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                             &std::fclose);
  if (!file || fs::is_directory(path)) throw InputError(path.string(), "", "cannot open the file");
  std::string text;
  std::error_code error;
  const std::uintmax_t size = fs::file_size(path, error);
  if (!error) text.reserve(static_cast<size_t>(size));
  char buffer[1 << 16];
  size_t count;
  while ((count = std::fread(buffer, 1, sizeof(buffer), file.get())) > 0)
    text.append(buffer, count);
  if (std::ferror(file.get())) throw InputError(path.string(), "", "read error");
  return text;
}

}  // namespace hamilton
