#pragma once
// Overview charts of a take: series binned to at most a few thousand points (the mean of the finite
// values of each bin), so that a 10-minute 240 Hz take stays light in the page. The 3D scene keeps
// every frame; only these charts are decimated.

#include <string>
#include <vector>

#include "core/io/text_io.h"
#include "core/trajectories.h"
#include "report/report_data.h"

namespace hamilton::report {

// Frames per bin so that `frames` frames give at most `max_points` bins (>= 1).
int FramesPerBin(int frames, int max_points);

// Means of the finite values of consecutive bins of `frames_per_bin` values (NaN for a bin with
// none); the last bin may be shorter.
std::vector<float> BinMeans(const std::vector<float>& values, int frames_per_bin);

// A chart of full-rate series (one value per frame, NaN where there is none) at `rate_hz`, binned
// to at most `max_points` points; time is the bin's centre in seconds from frame 0.
Chart MakeChart(std::string title, std::string unit, double rate_hz, int max_points,
                std::vector<std::string> names, const std::vector<std::vector<float>>& series);

// Measured / filled / missing per marker, in at most `max_bins` bins.
StatusGrid MakeStatusGrid(const MarkerTrajectories& markers, int max_bins);

// The reconstruction residual of every marker over time, in mm (measured samples only).
Chart ResidualChart(const MarkerTrajectories& markers, int max_points);

// The rays (cameras) behind every measured sample of every marker over time: the bits of its C3D
// camera mask, which holds cameras 1 to 7 only (the format's limit; the title says so).
Chart RaysChart(const MarkerTrajectories& markers, int max_points);

// Every joint's rotation (joints.csv, relative to its parent) as intrinsic "XYZ" Euler angles in
// degrees, kept continuous across frames: one chart per segment, series x, y, z.
std::vector<Chart> JointAngleCharts(const JointsTake& joints, double rate_hz, int max_points);

}  // namespace hamilton::report
