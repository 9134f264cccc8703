// The gap-filling bar of issue 10, measured: gaps cut at random into the truth trajectories of
// real motion (a walk, a Plug-in Gait trial, a ballet dance), 0.1 / 0.25 / 0.5 / 1 s long, filled
// by each method of reconstruct/gap_fill.h and by a baseline natural cubic spline through every
// valid sample of the marker; prints the RMSE of each method per gap length against the cut-out
// truth (docs/gap_filling.md holds the table):
//   build/bench/gap_fill_bench --data ../shared/data --trials 200
// Gaps are cut into markers of segments with four or more markers, so that rigid-body fill has
// three visible markers; every method fills the same gaps.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Dense>

#include "core/io/marker_file.h"
#include "reconstruct/gap_fill.h"

namespace hamilton {
namespace {

struct Take {
  std::string name, file;
  std::vector<std::vector<std::string>> segments;
  // The markers kept (empty: all); the Plug-in Gait trial also holds the model's virtual points
  // (joint centres, segment axes), computed from the very markers a gap is cut into.
  std::vector<std::string> markers = {};
};

int g_context = 5;

const std::vector<Take>& Takes() {
  static const std::vector<Take> takes = {
      {"walk (OpenSim Rajagopal, 100 Hz)",
       "trc/rajagopal_motion_capture_walk.trc",
       {{"R.ASIS", "L.ASIS", "R.PSIS", "S2", "L.PSIS"},
        {"R.SH1", "R.SH2", "R.SH3", "R.SH4"},
        {"L.TH1", "L.TH2", "L.TH3", "L.TH4"}}},
      {"gait (Vicon Plug-in Gait, btk-pig, 100 Hz)",
       "c3d/btk-pig/PiG_Motion-FlatFoot-Full.c3d",
       {{"LFHD", "RFHD", "LBHD", "RBHD"}, {"LASI", "RASI", "LPSI", "RPSI"}},
       {"LFHD", "RFHD", "LBHD", "RBHD", "C7",   "T10",  "CLAV", "STRN", "RBAK",
        "LSHO", "LELB", "LWRA", "LWRB", "LFIN", "RSHO", "RELB", "RWRA", "RWRB",
        "RFIN", "LASI", "RASI", "LPSI", "RPSI", "LTHI", "LKNE", "LTIB", "LANK",
        "LHEE", "LTOE", "RTHI", "RKNE", "RTIB", "RANK", "RHEE", "RTOE"}},
      {"dance (MOTEK ballet, 30 Hz)",
       "trc/MOTEK/ballet_reduced.trc",
       {{"RFHD", "LFHD", "RBHD", "LBHD"}, {"LFWT", "RFWT", "LBWT", "RBWT"}}},
  };
  return takes;
}

// Natural cubic spline through the valid samples of marker m (knots at their frames), evaluated
// at frames first..last: the baseline a user gets from a generic interpolation routine.
std::vector<Eigen::Vector3d> NaturalSpline(const MarkerTrajectories& x, int m, int first,
                                           int last) {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> y;
  for (int f = 0; f < x.num_frames; ++f)
    if (x.Valid(f, m)) t.push_back(f), y.push_back(x.At(f, m));
  const int n = static_cast<int>(t.size());
  // Second derivatives M: tridiagonal system, M_0 = M_{n-1} = 0 (Thomas algorithm).
  std::vector<Eigen::Vector3d> second(n, Eigen::Vector3d::Zero()), rhs(n, Eigen::Vector3d::Zero());
  std::vector<double> diag(n, 1.0), upper(n, 0.0), lower(n, 0.0);
  for (int i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    lower[i] = h0 / 6.0, diag[i] = (h0 + h1) / 3.0, upper[i] = h1 / 6.0;
    rhs[i] = (y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0;
  }
  for (int i = 1; i < n; ++i) {
    const double w = lower[i] / diag[i - 1];
    diag[i] -= w * upper[i - 1];
    rhs[i] -= w * rhs[i - 1];
  }
  for (int i = n - 1; i >= 0; --i) {
    const Eigen::Vector3d next =
        i + 1 < n ? Eigen::Vector3d(upper[i] * second[i + 1]) : Eigen::Vector3d::Zero();
    second[i] = (rhs[i] - next) / diag[i];
  }
  std::vector<Eigen::Vector3d> out;
  int k = 0;
  for (int f = first; f <= last; ++f) {
    while (k + 2 < n && t[k + 1] < f) ++k;
    const double h = t[k + 1] - t[k], a = (t[k + 1] - f) / h, b = (f - t[k]) / h;
    out.push_back(a * y[k] + b * y[k + 1] +
                  ((a * a * a - a) * second[k] + (b * b * b - b) * second[k + 1]) * h * h / 6.0);
  }
  return out;
}

struct Score {
  double sum = 0.0;
  long samples = 0;
  int failed = 0;
};

constexpr int kMethods = 1 + kNumFillMethods;  // the baseline, then FillMethod order

// One gap of marker m, frames first..last, filled every way into scores[kMethods].
void FillEveryWay(const MarkerTrajectories& truth, const Take& take, int m, int first, int last,
                  Score* scores) {
  MarkerTrajectories cut = truth;
  for (int f = first; f <= last; ++f) cut.Set(f, m, Eigen::Vector3d::Constant(NAN), -1.0f, 0);
  for (int method = 0; method < kMethods; ++method) {
    std::vector<Eigen::Vector3d> p;
    if (method == 0) {
      p = NaturalSpline(cut, m, first, last);
    } else {
      MarkerTrajectories x = cut;
      GapFillOptions options;
      options.steps = {{static_cast<FillMethod>(method - 1), last - first + 1}};
      options.segments = take.segments;
      options.context_frames = g_context;
      if (FillGaps(&x, options).samples_filled > 0)
        for (int f = first; f <= last; ++f) p.push_back(x.At(f, m));
    }
    if (p.empty()) {
      ++scores[method].failed;
      continue;
    }
    for (int f = first; f <= last; ++f, ++scores[method].samples)
      scores[method].sum += (p[f - first] - truth.At(f, m)).squaredNorm();
  }
}

// The take's markers (Take::markers) of `all`.
MarkerTrajectories Markers(const MarkerTrajectories& all, const Take& take) {
  if (take.markers.empty()) return all;
  MarkerTrajectories x;
  x.rate_hz = all.rate_hz;
  x.first_frame = all.first_frame;
  x.labels = take.markers;
  x.Resize(all.num_frames);
  for (int j = 0; j < x.num_markers(); ++j) {
    const int m = static_cast<int>(std::find(all.labels.begin(), all.labels.end(), x.labels[j]) -
                                   all.labels.begin());
    for (int f = 0; f < all.num_frames && m < all.num_markers(); ++f)
      x.Set(f, j, all.At(f, m), all.residuals[all.Index(f, m)], all.camera_masks[all.Index(f, m)]);
  }
  return x;
}

// True when marker m and its segment are valid over first-1 .. last+1.
bool Usable(const MarkerTrajectories& x, const std::vector<int>& segment, int first, int last) {
  for (int c : segment)
    for (int f = first - 1; f <= last + 1; ++f)
      if (!x.Valid(f, c)) return false;
  return true;
}

void BenchTake(const Take& take, const std::filesystem::path& data, int trials, unsigned seed) {
  const MarkerTrajectories truth = Markers(ReadMarkerFile(data / take.file).trajectories, take);
  std::vector<std::vector<int>> segments;
  for (const std::vector<std::string>& labels : take.segments) {
    segments.emplace_back();
    for (const std::string& label : labels)
      for (int m = 0; m < truth.num_markers(); ++m)
        if (truth.labels[m] == label) segments.back().push_back(m);
  }
  std::printf("\n%s: %s, %d frames, %d markers\n\n", take.name.c_str(), take.file.c_str(),
              truth.num_frames, truth.num_markers());
  std::printf(
      "| gap | frames | gaps | cubic spline baseline | spline | quintic | pattern | rigid |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  std::vector<std::string> rigid_lines;
  std::mt19937 rng(seed);
  const int rigid = 1 + static_cast<int>(FillMethod::kRigid);
  for (double seconds : {0.1, 0.25, 0.5, 1.0}) {
    const int length = static_cast<int>(std::lround(seconds * truth.rate_hz));
    Score scores[kMethods];
    std::vector<Score> rigid_by_segment(segments.size());
    int gaps = 0;
    for (int attempt = 0; gaps < trials && attempt < 100 * trials; ++attempt) {
      const size_t si = rng() % segments.size();
      const int m = segments[si][rng() % segments[si].size()];
      const int first = 1 + static_cast<int>(rng() % (truth.num_frames - length - 1));
      if (!Usable(truth, segments[si], first, first + length - 1)) continue;
      Score one[kMethods];
      FillEveryWay(truth, take, m, first, first + length - 1, one);
      for (int k = 0; k < kMethods; ++k) {
        scores[k].sum += one[k].sum, scores[k].samples += one[k].samples;
        scores[k].failed += one[k].failed;
      }
      rigid_by_segment[si].sum += one[rigid].sum,
          rigid_by_segment[si].samples += one[rigid].samples;
      ++gaps;
    }
    std::printf("| %.2f s | %d | %d |", seconds, length, gaps);
    for (const Score& s : scores) {
      if (s.samples == 0) {
        std::printf(" - |");
        continue;
      }
      std::printf(" %.2f mm", 1000.0 * std::sqrt(s.sum / s.samples));
      if (s.failed) std::printf(" (%d not filled)", s.failed);
      std::printf(" |");
    }
    std::printf("\n");
    std::string by_segment;
    for (size_t si = 0; si < segments.size(); ++si) {
      const Score& r = rigid_by_segment[si];
      char cell[96];
      std::snprintf(cell, sizeof(cell), "%s%s..: %.2f mm", si ? ", " : "",
                    take.segments[si][0].c_str(),
                    r.samples ? 1000.0 * std::sqrt(r.sum / r.samples) : NAN);
      by_segment += cell;
    }
    rigid_lines.push_back(by_segment);
  }
  std::printf("\nrigid per segment (first marker named), 0.1 / 0.25 / 0.5 / 1 s:\n");
  for (const std::string& line : rigid_lines) std::printf("  %s\n", line.c_str());
}

}  // namespace
}  // namespace hamilton

int main(int argc, char** argv) {
  CLI::App app("Gap-filling RMSE per method and gap length on real motion (docs/gap_filling.md)");
  std::string data = "../shared/data";
  int trials = 200;
  unsigned seed = 10;
  app.add_option("--data", data, "the shared data folder")->capture_default_str();
  app.add_option("--trials", trials, "gaps per length and take")->capture_default_str();
  app.add_option("--seed", seed, "random seed")->capture_default_str();
  app.add_option("--context", hamilton::g_context,
                 "spline, quintic: samples each side for the end derivatives")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  std::printf("RMSE of the filled samples against the cut-out truth (%d gaps per cell, seed %u)\n",
              trials, seed);
  for (const hamilton::Take& take : hamilton::Takes())
    hamilton::BenchTake(take, data, trials, seed);
  return 0;
}
