#include "synthetic/segment_occlusion.h"

#include <charconv>
#include <cmath>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/csv.h"

namespace hamilton {

namespace {

// A number filling all of `text`, or NaN.
double NumberOrNaN(const std::string& text) {
  double value = std::nan("");
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  return error == std::errc() && ptr == end && !text.empty() ? value : std::nan("");
}

}  // namespace

std::string SegmentOcclusion::Check() const {
  if (segment.empty()) return "the segment name is empty";
  if (!(time_s >= 0.0)) return "TIME must be a number of seconds, at least 0";
  if (!(duration_s > 0.0 && duration_s <= 10.0)) return "SECONDS must be a number within (0, 10]";
  return "";
}

SegmentOcclusion ParseSegmentOcclusion(const std::string& text) {
  const std::string place = "--segment-occlusion " + text;
  const size_t first = text.find(':');
  const size_t second = first == std::string::npos ? first : text.find(':', first + 1);
  if (second == std::string::npos || text.find(':', second + 1) != std::string::npos)
    throw InputError("", place, "expected SEGMENT:TIME:SECONDS, e.g. foot_l:0.8:1.0");
  SegmentOcclusion occlusion;
  occlusion.segment = text.substr(0, first);
  occlusion.time_s = NumberOrNaN(text.substr(first + 1, second - first - 1));
  occlusion.duration_s = NumberOrNaN(text.substr(second + 1));
  const std::string problem = occlusion.Check();
  if (!problem.empty()) throw InputError("", place, problem);
  return occlusion;
}

std::vector<LongOcclusion> SegmentBlackouts(const Skeleton& skeleton,
                                            const std::vector<SegmentOcclusion>& occlusions,
                                            double rate_hz, int num_frames) {
  CheckArgument(rate_hz > 0.0, "SegmentBlackouts: the rate must be positive");
  std::vector<LongOcclusion> blackouts;
  for (const SegmentOcclusion& o : occlusions) {
    const std::string problem = o.Check();
    CheckArgument(problem.empty(), "segment occlusion: " + problem);
    const std::optional<int> segment = skeleton.FindSegment(o.segment);
    CheckArgument(segment.has_value(), "segment occlusion: no segment '" + o.segment + "'");
    const int first = static_cast<int>(std::ceil(o.time_s * rate_hz - 1e-9));
    const int end = static_cast<int>(std::ceil((o.time_s + o.duration_s) * rate_hz - 1e-9));
    CheckArgument(first < num_frames,
                  "segment occlusion of '" + o.segment + "': starts past the take's end");
    const size_t before = blackouts.size();
    for (int m = 0; m < static_cast<int>(skeleton.markers.size()); ++m)
      if (skeleton.markers[m].segment == *segment)
        blackouts.push_back({m, first, std::min(end, num_frames) - 1, -1});
    CheckArgument(blackouts.size() > before,
                  "segment occlusion: segment '" + o.segment + "' carries no marker");
  }
  return blackouts;
}

void WriteSegmentOcclusionsCsv(const std::filesystem::path& path, const Skeleton& skeleton,
                               const std::vector<LongOcclusion>& blackouts) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    std::string text = "segment,marker,first_frame,last_frame\n";
    for (const LongOcclusion& b : blackouts) {
      const MarkerAttachment& marker = skeleton.markers[b.marker];
      text += skeleton.segments[marker.segment].name + ',' + marker.name + ',';
      csv::AppendInt(text, b.first_frame);
      text += ',';
      csv::AppendInt(text, b.last_frame);
      text += '\n';
    }
    out << text;
  });
}

}  // namespace hamilton
