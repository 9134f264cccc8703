#pragma once
// Reading model files (TOML, docs/models.md) and finding the shipped ones by name.

#include <filesystem>
#include <string>

#include "solve/model.h"

namespace hamilton {

// Parses and checks a model file: unknown markers, points or segments, a cycle among the points
// and segments (or in the segment tree), a segment without a frame definition, unknown methods or
// measurements are InputErrors naming the file, the table and the line.
Model ReadModel(const std::filesystem::path& path);

// The checks ReadModel runs, and the evaluation order they set (Model::order); InputError naming
// model->file on the first problem.
void CheckModel(Model* model);

// A shipped model by name ("cgm1", "cgm1-lower"), looked up in the installed models folder and
// in the source tree's solve/models; or a path to a model file (anything with a '/' or ending in
// .toml). InputError naming the name when there is no such model.
Model LoadModel(const std::string& name_or_path);

// The folders searched for shipped models, in order.
std::vector<std::filesystem::path> ModelSearchPath();

}  // namespace hamilton
