#include "reconstruct/fill_file.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"
#include "core/io/fills_csv.h"
#include "core/io/marker_file.h"
#include "core/io/text_io.h"

namespace hamilton {

std::string FillFileOptions::Check() const {
  if (methods.empty()) return "fill: at least one method";
  if (max_gap_s.size() != 1 && max_gap_s.size() != methods.size())
    return "fill: give one --max-gap for every method or one per method";
  for (double s : max_gap_s)
    if (!(s > 0.0)) return "fill: --max-gap must be positive (seconds)";
  GapFillOptions rest = gap_fill;
  rest.steps.clear();
  rest.segments = segments;
  return rest.Check();
}

std::filesystem::path FillsCsvPath(const std::filesystem::path& output) {
  std::filesystem::path path = output;
  return path.replace_extension(".fills.csv");
}

std::vector<std::string> ParseSegmentOption(const std::string& text, const std::string& option) {
  const size_t colon = text.find(':');
  CheckInput(colon != std::string::npos && colon > 0, "", option,
             "'" + text + "' is not NAME:MARKER1,MARKER2,MARKER3");
  std::vector<std::string> markers;
  size_t begin = colon + 1;
  while (begin <= text.size()) {
    const size_t end = std::min(text.find(',', begin), text.size());
    if (end > begin) markers.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  CheckInput(markers.size() >= 3, "", option,
             "segment '" + text.substr(0, colon) + "' needs at least three markers, got " +
                 std::to_string(markers.size()));
  return markers;
}

namespace {

int FindLabel(const MarkerTrajectories& t, const std::string& label) {
  for (int m = 0; m < t.num_markers(); ++m)
    if (t.labels[m] == label) return m;
  return -1;
}

// skeleton.toml's markers grouped by segment (groups of three or more).
std::vector<std::vector<std::string>> SkeletonSegments(const std::filesystem::path& path) {
  const Skeleton skeleton = ReadSkeletonToml(path);
  std::map<int, std::vector<std::string>> by_segment;
  for (const MarkerAttachment& marker : skeleton.markers)
    by_segment[marker.segment].push_back(marker.name);
  std::vector<std::vector<std::string>> groups;
  for (auto& [segment, names] : by_segment)
    if (names.size() >= 3) groups.push_back(std::move(names));
  return groups;
}

}  // namespace

FillFileSummary FillMarkerFile(const std::filesystem::path& input,
                               const std::filesystem::path& output,
                               const FillFileOptions& options) {
  const std::string problem = options.Check();
  CheckInput(problem.empty(), "", "options", problem);
  MarkerFile file = ReadMarkerFile(input);
  MarkerTrajectories& t = file.trajectories;
  const std::string in = input.string();
  CheckInput(t.rate_hz > 0.0, in, "rate", "the frame rate must be positive to fill by seconds");
  FillFileSummary s;
  GapFillOptions fill = options.gap_fill;
  fill.steps.clear();
  for (size_t i = 0; i < options.methods.size(); ++i) {
    const double seconds =
        options.max_gap_s.size() == 1 ? options.max_gap_s[0] : options.max_gap_s[i];
    const int frames = static_cast<int>(std::lround(seconds * t.rate_hz));
    CheckInput(frames >= 1, in, "--max-gap",
               std::to_string(seconds) + " s is shorter than one frame at " +
                   std::to_string(t.rate_hz) + " Hz");
    fill.steps.push_back({options.methods[i], frames});
    s.max_gap_frames.push_back(frames);
  }
  fill.donor = options.donor;
  CheckInput(options.donor.empty() || FindLabel(t, options.donor) >= 0, in, "--donor",
             "no marker '" + options.donor + "' in the file");
  fill.segments = options.segments;
  for (const std::vector<std::string>& segment : options.segments)
    for (const std::string& label : segment)
      CheckInput(FindLabel(t, label) >= 0, in, "--segment",
                 "no marker '" + label + "' in the file");
  if (!options.skeleton.empty())
    for (std::vector<std::string>& group : SkeletonSegments(options.skeleton))
      fill.segments.push_back(std::move(group));
  const bool model_step = std::find(options.methods.begin(), options.methods.end(),
                                    FillMethod::kModel) != options.methods.end();
  CheckInput(!model_step || options.model, in, "--method",
             "model needs the subject's skeleton: --skeleton skeleton.toml");
  const MarkerTrajectories model = model_step ? options.model(t) : MarkerTrajectories{};
  s.gap_fill = FillGaps(&t, fill, model_step ? &model : nullptr);
  s.markers = t.num_markers();
  s.frames = t.num_frames;
  s.rate_hz = t.rate_hz;
  s.other_points = file.other_points;
  s.output = output;
  s.fills_csv = FillsCsvPath(output);
  WriteMarkerFile(output, file);
  WriteFillsCsv(s.fills_csv, s.gap_fill.fills);
  return s;
}

}  // namespace hamilton
