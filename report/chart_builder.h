#pragma once
// An overview chart built a frame at a time, so that a take of any length is charted in memory
// bounded by the chart's points (docs/report.md, "Long takes"). A take of at most `max_points`
// frames keeps every frame (one point per frame). A longer one is cut into spans of
// ceil(frames / (max_points / 2)) frames each (the last may be shorter: at most max_points / 2
// spans, fewer where the division rounds up, e.g. 667 for 2,001 frames and 2,000 points), and each
// span gives two points, its minimum and its maximum in the order they occur, at the span's first
// and last frame: a min/max envelope, so that no peak is lost, unlike a mean per span.

#include <string>
#include <vector>

#include "report/report_data.h"

namespace hamilton::report {

// Frames per span of a chart of `frames` frames and at most `max_points` points: 1 when every
// frame fits, else FramesPerBin(frames, max_points / 2) (report/charts.h).
int EnvelopeFramesPerSpan(int frames, int max_points);

// "" when a chart of `frames` frames keeps every frame, else a sentence saying that each span of
// k frames is drawn as its minimum and maximum.
std::string EnvelopeNote(int frames, int max_points, double rate_hz);

class ChartBuilder {
 public:
  // `frames`: the frames of the take charted (0 .. frames - 1); `rate_hz` sets time (seconds
  // from frame 0; frame numbers when <= 0).
  ChartBuilder(std::string title, std::string unit, double rate_hz, int frames, int max_points,
               std::vector<std::string> names);

  // Series `s`'s value at `frame` (NaN or frames outside the take: ignored).
  void Add(int s, int frame, float value);
  int frames() const { return frames_; }
  Chart Finish() const;

 private:
  struct Span {
    float min, max;
    int min_frame = -1, max_frame = -1;  // -1: no value yet
  };
  Chart chart_;
  int frames_;
  int step_;  // frames per span
  int spans_;
  bool whole_;                               // one point per frame
  std::vector<std::vector<Span>> spans_of_;  // [series][span]
};

}  // namespace hamilton::report
