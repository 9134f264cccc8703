#pragma once
// The calibrated subject of a Conventional Gait Model in skeleton.toml (docs/models.md): a [model]
// table naming the model and the static trial, [subject] with the measurements calibration used
// (Vicon's names, millimetres and radians, as subject.toml) and [computed] with what it computed
// (static foot offsets, head offset in radians; hip centres in the pelvis frame in metres).
// Numbers are written so that they read back exactly.

#include <filesystem>
#include <optional>
#include <string>

#include "solve/cgm1_rigid_skeleton.h"
#include "solve/cgm1_subject.h"

namespace hamilton {

struct Cgm1SkeletonFile {
  std::string model = "cgm1";  // a shipped model's name or a model file (solve/model_reader.h)
  std::string static_trial;    // the static trial it was calibrated on (informative)
  Cgm1Subject subject;
  // The static pose as a rigid skeleton ([skeleton], [[segment]], [[marker]] as any skeleton.toml)
  // and the anatomical frames in its segments ([[anatomical]]): IK mode. Absent (no segments) in
  // files written before IK mode; reading them then leaves it empty.
  Cgm1RigidSkeleton rigid;
};

void WriteCgm1SkeletonToml(const std::filesystem::path& path, const Cgm1SkeletonFile& file);

// InputError naming the file and key on a missing or bad value.
Cgm1SkeletonFile ReadCgm1SkeletonToml(const std::filesystem::path& path);

// [model].name of a skeleton.toml, or nullopt when it has no [model] table (a plain skeleton).
std::optional<std::string> SkeletonModelName(const std::filesystem::path& path);

}  // namespace hamilton
