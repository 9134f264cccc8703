#include "reconstruct/window_stitch.h"

#include <algorithm>

#include "core/error.h"

namespace hamilton {

std::vector<WindowSpan> TakeWindows(int num_frames, int window_frames, int overlap_frames) {
  CheckArgument(num_frames >= 0 && window_frames > 0 && overlap_frames >= 0,
                "TakeWindows: need num_frames >= 0, window_frames > 0, overlap_frames >= 0");
  std::vector<WindowSpan> spans;
  for (int first = 0; first < num_frames; first += window_frames) {
    WindowSpan span;
    span.core_first = first;
    span.core_end = std::min(num_frames, first + window_frames);
    span.read_first = std::max(0, first - overlap_frames);
    span.read_end = std::min(num_frames, span.core_end + overlap_frames);
    spans.push_back(span);
  }
  return spans;
}

MarkerTrajectories SliceFrames(const MarkerTrajectories& t, int first, int count) {
  CheckArgument(first >= 0 && count >= 0 && first + count <= t.num_frames,
                "SliceFrames: the frames must lie in the trajectories");
  MarkerTrajectories out;
  out.rate_hz = t.rate_hz;
  out.first_frame = t.first_frame;
  out.labels = t.labels;
  out.num_frames = count;
  const size_t begin = t.Index(first, 0), end = t.Index(first + count, 0);
  out.positions.assign(t.positions.begin() + begin, t.positions.begin() + end);
  out.residuals.assign(t.residuals.begin() + begin, t.residuals.begin() + end);
  out.camera_masks.assign(t.camera_masks.begin() + begin, t.camera_masks.begin() + end);
  return out;
}

namespace {

// A record of frames [first, last] (window frames) cut to the core, in take frames; false when
// nothing of it lies in the core. cut_before: the core cut its start.
template <typename Record>
bool CutToCore(const Record& in, const WindowSpan& span, Record* out, bool* cut_before) {
  const int first = in.first_frame + span.read_first, last = in.last_frame + span.read_first;
  if (last < span.core_first || first >= span.core_end) return false;
  *out = in;
  out->first_frame = std::max(first, span.core_first);
  out->last_frame = std::min(last, span.core_end - 1);
  *cut_before = first < span.core_first;
  return true;
}

// The record of `take` that a record cut at span.core_first continues: same marker, ending at
// core_first - 1, and `same` (method for fills); nullptr when none.
template <typename Record, typename Same>
Record* Continued(std::vector<Record>* take, const Record& record, const WindowSpan& span,
                  const Same& same) {
  for (auto it = take->rbegin(); it != take->rend(); ++it)
    if (it->last_frame == span.core_first - 1 && it->marker == record.marker && same(*it, record))
      return &*it;
  return nullptr;
}

}  // namespace

void AppendWindowLabels(const std::vector<LabelRecord>& window, const WindowSpan& span,
                        std::vector<LabelRecord>* take) {
  for (const LabelRecord& in : window) {
    LabelRecord record;
    bool cut_before = false;
    if (!CutToCore(in, span, &record, &cut_before)) continue;
    LabelRecord* before =
        cut_before ? Continued(take, record, span, [](const auto&, const auto&) { return true; })
                   : nullptr;
    if (!before) {
      take->push_back(record);
      continue;
    }
    before->last_frame = record.last_frame;
    before->confidence = std::min(before->confidence, record.confidence);
    for (const std::string& flag : record.flags)
      if (!before->HasFlag(flag)) before->flags.push_back(flag);
  }
}

void AppendWindowFills(const std::vector<FillRecord>& window, const WindowSpan& span,
                       std::vector<FillRecord>* take) {
  for (const FillRecord& in : window) {
    FillRecord record;
    bool cut_before = false;
    if (!CutToCore(in, span, &record, &cut_before)) continue;
    FillRecord* before = cut_before ? Continued(take, record, span,
                                                [](const FillRecord& a, const FillRecord& b) {
                                                  return a.method == b.method;
                                                })
                                    : nullptr;
    if (before)
      before->last_frame = record.last_frame;
    else
      take->push_back(record);
  }
}

std::vector<CameraChange> WindowChangesInCore(const std::vector<CameraChange>& window,
                                              const WindowSpan& span) {
  std::vector<CameraChange> out;
  for (CameraChange change : window) {
    change.from_frame += span.read_first;
    if (change.from_frame >= span.core_first && change.from_frame < span.core_end)
      out.push_back(change);
  }
  return out;
}

}  // namespace hamilton
