#include "reconstruct/filter_file.h"

#include "core/error.h"
#include "core/io/marker_file.h"

namespace hamilton {

FilterFileSummary FilterMarkerFile(const std::filesystem::path& input,
                                   const std::filesystem::path& output,
                                   const TrajectoryFilterOptions& options) {
  const std::string problem = options.Check();
  CheckInput(problem.empty(), "", "options", problem);
  MarkerFile file = ReadMarkerFile(input);
  MarkerTrajectories& t = file.trajectories;
  const std::string in = input.string();
  CheckInput(t.rate_hz > 0.0, in, "rate", "the frame rate must be positive to filter");
  CheckInput(
      options.kind != TrajectoryFilterKind::kButterworth || options.cutoff_hz < 0.5 * t.rate_hz, in,
      "--butterworth",
      "the cutoff " + std::to_string(options.cutoff_hz) +
          " Hz must be below half the frame rate (" + std::to_string(t.rate_hz) + " Hz)");
  FilterFileSummary s;
  s.filter = FilterTrajectories(&t, options);
  s.markers = t.num_markers();
  s.frames = t.num_frames;
  s.rate_hz = t.rate_hz;
  s.other_points = file.other_points;
  WriteMarkerFile(output, file);
  return s;
}

}  // namespace hamilton
