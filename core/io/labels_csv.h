#pragma once
// labels.csv (DESIGN.md): one row per labelled stretch of a trajectory,
// `marker,first_frame,last_frame,confidence,flags`: frames inclusive and counted from 0, confidence
// in [0, 1] (how much better the label fits than the next best; docs/labelling.md defines it), and
// flags separated by ';' (empty when none): `swap_repaired` (the stretch had another label and the
// swap detector gave it this one), `unverified` (no marker of the label's segment was seen with it,
// so nothing measured the fit: confidence 0), `model_labelled` (the stretch took its label from
// the solved skeleton's predicted path, reconstruct/model_labelling.h; the confidence is the
// model's). Written atomically.

#include <filesystem>
#include <string>
#include <vector>

namespace hamilton {

constexpr const char* kSwapRepairedFlag = "swap_repaired";
constexpr const char* kUnverifiedFlag = "unverified";
constexpr const char* kModelLabelledFlag = "model_labelled";

struct LabelRecord {
  std::string marker;
  int first_frame = 0;
  int last_frame = 0;  // inclusive
  double confidence = 0.0;
  std::vector<std::string> flags;
  bool HasFlag(const std::string& flag) const;
};

// Throws std::invalid_argument for a marker or flag holding a comma, ';', quote or line break, a
// confidence outside [0, 1] or frames out of order; std::runtime_error on I/O failure.
void WriteLabelsCsv(const std::filesystem::path& path, const std::vector<LabelRecord>& labels);

// Throws InputError naming the file and line for a malformed file.
std::vector<LabelRecord> ReadLabelsCsv(const std::filesystem::path& path);

}  // namespace hamilton
