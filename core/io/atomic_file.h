#pragma once
// Writers never leave a half-written or clobbered file behind: they write to a temporary file
// beside the target and rename it over the target only when everything was written.

#include <filesystem>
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

// Reads a whole file; throws InputError naming the file when it cannot be opened.
std::string ReadFileToString(const std::filesystem::path& path);

}  // namespace hamilton
