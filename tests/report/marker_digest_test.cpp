// MarkerDigest: the marker x time picture (with the fill methods of results/fills.csv), the table
// per marker and the residual and rays charts, fed a take in chunks of any size, against the
// whole-take computations the report made before it streamed (written out here as the
// reference) and the whole-take functions of report/charts.h.
#include "report/marker_digest.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "core/trajectory_chunks.h"
#include "report/charts.h"
#include "report/format.h"
#include "tests/report/report_testing.h"

namespace hamilton::report {
namespace {

MarkerTrajectories TestMarkers() {
  const Skeleton skeleton = testing::ReportSkeleton();
  return testing::ReportMarkers(skeleton, testing::ReportMotion(skeleton));
}

MarkerDigest Digest(const MarkerTrajectories& markers, int chunk, int chart_points, int status_bins,
                    const std::optional<std::vector<FillRecord>>& fills) {
  MarkerDigest digest(markers.labels, markers.rate_hz, markers.num_frames, chart_points,
                      status_bins, fills);
  MarkerTrajectories rest = markers;
  while (rest.num_frames > 0) digest.Add(TakeFirstFrames(std::min(chunk, rest.num_frames), &rest));
  return digest;
}

StatusGrid GridWithFills(const MarkerTrajectories& markers, const std::vector<FillRecord>& fills,
                         int status_bins = 1000) {
  return Digest(markers, markers.num_frames, 2000, status_bins, fills).Grid();
}

// The report's table per marker before it streamed.
Table ReferenceMarkerTable(const MarkerTrajectories& markers) {
  Table table{"Markers", {}, {}};
  for (int m = 0; m < markers.num_markers(); ++m) {
    int filled = 0, measured = 0;
    double residual_sum = 0.0;
    for (int f = 0; f < markers.num_frames; ++f) {
      const float r = markers.residuals[markers.Index(f, m)];
      filled += r == 0.0f;
      if (r > 0.0f) residual_sum += r, ++measured;
    }
    const MarkerGaps gaps = CountGaps(markers, m);
    const double n = std::max(1, markers.num_frames);
    table.rows.push_back({markers.labels[m], Format("%.1f", 100.0 * (n - gaps.missing) / n),
                          Format("%.1f", 100.0 * filled / n), std::to_string(gaps.runs),
                          std::to_string(gaps.longest_run),
                          measured ? Format("%.3f", 1000.0 * residual_sum / measured) : "-"});
  }
  return table;
}

// The fill methods of the picture before it streamed (report/fill_status.cpp): a method per
// sample, the last run of the file over it winning, then the method of most filled samples.
void ReferenceFillMethods(const MarkerTrajectories& markers, const std::vector<FillRecord>& fills,
                          StatusGrid* grid) {
  std::vector<int> method_of(static_cast<size_t>(markers.num_frames) * markers.num_markers(), -1);
  std::map<std::string, int> marker_index;
  for (int m = 0; m < markers.num_markers(); ++m) marker_index.emplace(markers.labels[m], m);
  for (const FillRecord& fill : fills) {
    const auto marker = marker_index.find(fill.marker);
    if (marker == marker_index.end()) continue;
    auto& methods = grid->fill_methods;
    auto method = std::find(methods.begin(), methods.end(), fill.method);
    if (method == methods.end()) method = methods.insert(methods.end(), fill.method);
    for (int f = std::max(0, fill.first_frame);
         f <= std::min(fill.last_frame, markers.num_frames - 1); ++f)
      method_of[markers.Index(f, marker->second)] = static_cast<int>(method - methods.begin());
  }
  std::vector<int> counts(grid->fill_methods.size());
  for (int m = 0; m < markers.num_markers(); ++m)
    for (int bin = 0; bin < grid->bins; ++bin) {
      uint8_t& code = grid->codes[static_cast<size_t>(m) * grid->bins + bin];
      if (code != kStatusFilled) continue;
      std::fill(counts.begin(), counts.end(), 0);
      const int begin = bin * grid->frames_per_bin;
      for (int f = begin; f < std::min(markers.num_frames, begin + grid->frames_per_bin); ++f) {
        const size_t i = markers.Index(f, m);
        if (markers.residuals[i] == 0.0f && method_of[i] >= 0) ++counts[method_of[i]];
      }
      const auto best = std::max_element(counts.begin(), counts.end());
      if (best != counts.end() && *best > 0)
        code = static_cast<uint8_t>(kStatusFilledBy + (best - counts.begin()));
    }
}

void ExpectSameChart(const Chart& a, const Chart& b) {
  EXPECT_EQ(a.title, b.title);
  EXPECT_EQ(a.unit, b.unit);
  EXPECT_EQ(a.names, b.names);
  ASSERT_EQ(a.time_s, b.time_s);
  ASSERT_EQ(a.series.size(), b.series.size());
  for (size_t s = 0; s < a.series.size(); ++s) {
    ASSERT_EQ(a.series[s].size(), b.series[s].size());
    EXPECT_EQ(std::memcmp(a.series[s].data(), b.series[s].data(), a.series[s].size() * 4), 0) << s;
  }
}

// The test take with random residuals, camera masks, gaps and filled runs over 300 frames.
MarkerTrajectories RandomTake(std::vector<FillRecord>* fills) {
  MarkerTrajectories markers = TestMarkers();
  AppendFrames(TestMarkers(), &markers);
  while (markers.num_frames < 300) AppendFrames(TestMarkers(), &markers);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> kind(0, 9), mask(0, 127);
  std::uniform_real_distribution<float> residual(1e-5f, 2e-3f);
  for (size_t i = 0; i < markers.residuals.size(); ++i) {
    const int k = kind(rng);
    markers.residuals[i] = k == 0 ? -1.0f : k == 1 ? 0.0f : residual(rng);
    markers.camera_masks[i] = static_cast<uint8_t>(mask(rng));
  }
  const char* methods[] = {"spline", "rigid", "pattern"};
  std::uniform_int_distribution<int> frame(-5, 310), length(0, 40), marker(0, 5), method(0, 2);
  for (int r = 0; r < 40; ++r) {
    const int first = frame(rng);
    fills->push_back({markers.labels[marker(rng) % markers.labels.size()], first,
                      first + length(rng), methods[method(rng)]});
  }
  fills->push_back({"NOPE", 0, 10, "model"});
  return markers;
}

TEST(MarkerDigest, ChunksGiveTheWholeTakesFigures) {
  std::vector<FillRecord> fills;
  const MarkerTrajectories markers = RandomTake(&fills);
  for (const int bins : {10, 37, 1000})
    for (const int points : {10, 99, 2000}) {
      StatusGrid plain = MakeStatusGrid(markers, bins);
      StatusGrid filled = plain;
      ReferenceFillMethods(markers, fills, &filled);
      for (const int chunk : {1, 7, 64, 300}) {
        SCOPED_TRACE(::testing::Message()
                     << bins << " bins, " << points << " points, chunks of " << chunk);
        const MarkerDigest digest = Digest(markers, chunk, points, bins, fills);
        const StatusGrid grid = digest.Grid();
        EXPECT_EQ(grid.codes, filled.codes);
        EXPECT_EQ(grid.fill_methods, filled.fill_methods);
        EXPECT_EQ(grid.bins, plain.bins);
        EXPECT_EQ(grid.frames_per_bin, plain.frames_per_bin);
        EXPECT_EQ(Digest(markers, chunk, points, bins, std::nullopt).Grid().codes, plain.codes);
        EXPECT_EQ(digest.MarkersTable().rows, ReferenceMarkerTable(markers).rows);
        ExpectSameChart(digest.ResidualChart(), ResidualChart(markers, points));
        ExpectSameChart(digest.RaysChart(), RaysChart(markers, points));
      }
    }
}

// The test session's SHA (marker 2) is filled at frames 30..34; one bin per frame.
TEST(MarkerDigest, ColoursTheFilledBinsByTheirMethod) {
  const MarkerTrajectories markers = TestMarkers();
  const StatusGrid grid = GridWithFills(
      markers, {{"SHA", 30, 32, "spline"}, {"SHA", 33, 34, "rigid"}, {"NOPE", 0, 49, "pattern"}});
  ASSERT_EQ(grid.frames_per_bin, 1);
  // NOPE is not in the take: its method is not listed.
  EXPECT_EQ(grid.fill_methods, (std::vector<std::string>{"spline", "rigid"}));
  const auto code = [&](int m, int f) { return grid.codes[m * grid.bins + f]; };
  for (int f = 30; f <= 32; ++f) EXPECT_EQ(code(2, f), kStatusFilledBy + 0) << f;
  for (int f = 33; f <= 34; ++f) EXPECT_EQ(code(2, f), kStatusFilledBy + 1) << f;
  EXPECT_EQ(code(2, 29), kStatusMeasured);
  EXPECT_EQ(code(1, 15), kStatusGap);  // THI's gap stays a gap
}

TEST(MarkerDigest, ABinTakesTheMethodOfMostOfItsFilledSamples) {
  const MarkerTrajectories markers = TestMarkers();
  // 5 frames a bin: frames 30..34 are bin 6.
  const StatusGrid grid =
      GridWithFills(markers, {{"SHA", 30, 30, "spline"}, {"SHA", 31, 34, "quintic"}}, 10);
  ASSERT_EQ(grid.frames_per_bin, 5);
  EXPECT_EQ(grid.codes[2 * grid.bins + 6], kStatusFilledBy + 1);
}

TEST(MarkerDigest, AFilledBinNoRunCoversStaysFilled) {
  const MarkerTrajectories markers = TestMarkers();
  const StatusGrid grid = GridWithFills(markers, {{"SHA", 40, 60, "spline"}});  // past the end
  EXPECT_EQ(grid.codes[2 * grid.bins + 31], kStatusFilled);
  EXPECT_EQ(grid.codes[2 * grid.bins + 45], kStatusMeasured);  // not filled in the C3D
}

TEST(MarkerDigest, TablesGapsFillsAndResiduals) {
  const MarkerTrajectories markers = TestMarkers();
  const Table table = Digest(markers, 7, 2000, 1500, std::nullopt).MarkersTable();
  // THI (marker 1) misses frames 10..19 of 50: one gap of 10, 80 % present.
  EXPECT_EQ(table.rows[1], (std::vector<std::string>{"THI", "80.0", "0.0", "1", "10", "0.500"}));
  EXPECT_EQ(table.rows[2][2], "10.0");  // SHA filled at 5 of 50 frames
}

}  // namespace
}  // namespace hamilton::report
