#pragma once
// The calibrated subject of a Conventional Gait Model in skeleton.toml (docs/models.md): a [model]
// table naming the model and the static trial, [subject] with the measurements calibration used
// (Vicon's names, millimetres and radians, as subject.toml) and [computed] with what it computed
// (static foot offsets, head offset in radians; hip centres in the pelvis frame in metres).
// Numbers are written so that they read back exactly.

#include <filesystem>
#include <optional>
#include <string>

#include "solve/cgm1_subject.h"

namespace hamilton {

struct Cgm1SkeletonFile {
  std::string model = "cgm1";  // a shipped model's name or a model file (solve/model_reader.h)
  std::string static_trial;    // the static trial it was calibrated on (informative)
  Cgm1Subject subject;
};

void WriteCgm1SkeletonToml(const std::filesystem::path& path, const Cgm1SkeletonFile& file);

// InputError naming the file and key on a missing or bad value.
Cgm1SkeletonFile ReadCgm1SkeletonToml(const std::filesystem::path& path);

// [model].name of a skeleton.toml, or nullopt when it has no [model] table (a plain skeleton).
std::optional<std::string> SkeletonModelName(const std::filesystem::path& path);

}  // namespace hamilton
