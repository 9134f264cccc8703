#pragma once
// results/calibration.toml: the figures of the last `hamilton calibrate` per camera (points used,
// RMS reprojection error, for a wand the mean ray error), the coverage picture of each camera, and
// for a wand the triangulated wand length (mean, sd and a histogram of the samples). rig.toml
// holds the cameras; this file holds how well they were fitted. Format: docs/formats.md.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hamilton {

struct CameraCalibrationFigures {
  std::string name;
  int points_used = 0;  // board corners or wand centroids in the final adjustment
  double rms_px = 0.0;  // RMS reprojection error per residual component, pixels
  std::optional<double> mean_ray_error_mm;  // wand only
  std::string coverage_png;  // relative to the session folder; empty when none was written
};

// A histogram: counts[i] samples in [edges[i], edges[i + 1]) (the last bin closed).
struct Histogram {
  std::vector<double> edges;
  std::vector<int> counts;
};

struct CalibrationFigures {
  std::string method;   // "board" or "wand"
  double rms_px = 0.0;  // of the whole rig
  std::vector<CameraCalibrationFigures> cameras;
  // Wand only: the wand's length triangulated frame by frame, mm; frames = samples.
  std::optional<double> wand_length_mean_mm, wand_length_sd_mm;
  int wand_length_frames = 0;
  Histogram wand_length_histogram;  // empty for a board
};

// `bins` equal bins from the smallest to the largest sample (one bin of width 1 when they are all
// equal); empty for no samples. Throws std::invalid_argument for bins < 1.
Histogram MakeHistogram(const std::vector<double>& samples, int bins);

// Written atomically (core/io/atomic_file.h). Throws std::invalid_argument for a method other
// than "board" or "wand" or a histogram whose edges are not counts + 1 long.
void WriteCalibrationToml(const std::filesystem::path& path, const CalibrationFigures& figures);

// Throws InputError naming the file and key for a malformed file.
CalibrationFigures ReadCalibrationToml(const std::filesystem::path& path);

}  // namespace hamilton
