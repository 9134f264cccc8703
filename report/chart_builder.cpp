#include "report/chart_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "report/charts.h"

namespace hamilton::report {

namespace {

float Seconds(double frame, double rate_hz) {
  return static_cast<float>(rate_hz > 0 ? frame / rate_hz : frame);
}

}  // namespace

int EnvelopeFramesPerSpan(int frames, int max_points) {
  if (max_points <= 0 || frames <= max_points) return 1;
  return FramesPerBin(frames, std::max(1, max_points / 2));
}

std::string EnvelopeNote(int frames, int max_points, double rate_hz) {
  const int step = EnvelopeFramesPerSpan(frames, max_points);
  if (step == 1) return "";
  char text[320];
  std::snprintf(text, sizeof(text),
                "Charts over time: the take's %d frames are more than a chart draws (%d points), "
                "so each span of %d frames (%.3g s) is drawn as its minimum and maximum; peaks "
                "are kept. Tables and figures use every frame.",
                frames, max_points, step, rate_hz > 0 ? step / rate_hz : step);
  return text;
}

ChartBuilder::ChartBuilder(std::string title, std::string unit, double rate_hz, int frames,
                           int max_points, std::vector<std::string> names)
    : frames_(std::max(0, frames)),
      step_(EnvelopeFramesPerSpan(frames_, max_points)),
      spans_((frames_ + step_ - 1) / step_),
      whole_(step_ == 1) {
  chart_.title = std::move(title);
  chart_.unit = std::move(unit);
  chart_.names = std::move(names);
  for (int b = 0; b < spans_; ++b) {
    const int begin = b * step_;
    const int last = std::min(frames_, begin + step_) - 1;
    chart_.time_s.push_back(Seconds(begin, rate_hz));
    if (!whole_) chart_.time_s.push_back(Seconds(last, rate_hz));
  }
  spans_of_.assign(chart_.names.size(), std::vector<Span>(spans_));
}

void ChartBuilder::Add(int s, int frame, float value) {
  if (!std::isfinite(value) || frame < 0 || frame >= frames_) return;
  Span& span = spans_of_[s][frame / step_];
  if (span.min_frame < 0 || value < span.min) span.min = value, span.min_frame = frame;
  if (span.max_frame < 0 || value > span.max) span.max = value, span.max_frame = frame;
}

Chart ChartBuilder::Finish() const {
  Chart chart = chart_;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const std::vector<Span>& spans : spans_of_) {
    std::vector<float> values;
    values.reserve(chart.time_s.size());
    for (const Span& span : spans) {
      if (whole_) {
        values.push_back(span.min_frame < 0 ? nan : span.min);
        continue;
      }
      if (span.min_frame < 0) {
        values.insert(values.end(), {nan, nan});
        continue;
      }
      const bool min_first = span.min_frame <= span.max_frame;
      values.push_back(min_first ? span.min : span.max);
      values.push_back(min_first ? span.max : span.min);
    }
    chart.series.push_back(std::move(values));
  }
  return chart;
}

}  // namespace hamilton::report
