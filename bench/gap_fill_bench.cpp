// The gap-filling bar of issue 10, measured: gaps cut at random into the truth trajectories of
// real motion (a walk, a Plug-in Gait trial, a ballet dance) and of a synthetic walk, 0.1 / 0.25 /
// 0.5 / 1 s long, filled by each method of reconstruct/gap_fill.h and by a baseline natural cubic
// spline through every valid sample of the marker; prints the RMSE of each method per gap length
// against the cut-out truth (docs/gap_filling.md holds the table):
//   build/bench/gap_fill_bench --data ../shared/data --trials 200
// Gaps are cut into markers of segments with four or more markers, so that rigid-body fill has
// three visible markers (the synthetic walk's limbs too, where it has two); every method fills the
// same gaps. The model method (solve/model_fill.h: the take solved with the gap cut, every gap
// its own solve) needs a skeleton: the Plug-in Gait trial's is calibrated from its static trial
// (hamilton calibrate-subject, model cgm1), the synthetic walk's is its true skeleton; the other
// takes have none.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Dense>

#include "core/io/marker_file.h"
#include "reconstruct/gap_fill.h"
#include "solve/calibrate_subject.h"
#include "solve/model_fill.h"
#include "tests/solve/model_fill_testing.h"

namespace hamilton {
namespace {

struct Take {
  std::string name, file;
  std::vector<std::vector<std::string>> segments;
  // The markers kept (empty: all); the Plug-in Gait trial also holds the model's virtual points
  // (joint centres, segment axes), computed from the very markers a gap is cut into.
  std::vector<std::string> markers = {};
  // The model method's skeleton: a static trial to calibrate (cgm1) from, relative to the data
  // folder; "synthetic": the synthetic walk and its true skeleton; empty: none.
  std::string model = "";
};

// Each marker's model position given the cut trajectories (FillGaps's `model`).
using ModelFn = std::function<MarkerTrajectories(const MarkerTrajectories&)>;

int g_context = 5;
GapFillOptions g_defaults;  // the rigid and model fills' options (flags below)
bool g_no_model = false;
double g_refit_window_s = 0.0;  // ModelFillOptions::refit_window_s

// The Plug-in Gait trial's markers (not its virtual points).
const std::vector<std::string> kPigMarkers = {
    "LFHD", "RFHD", "LBHD", "RBHD", "C7",   "T10",  "CLAV", "STRN", "RBAK", "LSHO", "LELB", "LWRA",
    "LWRB", "LFIN", "RSHO", "RELB", "RWRA", "RWRB", "RFIN", "LASI", "RASI", "LPSI", "RPSI", "LTHI",
    "LKNE", "LTIB", "LANK", "LHEE", "LTOE", "RTHI", "RKNE", "RTIB", "RANK", "RHEE", "RTOE"};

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
       kPigMarkers,
       "c3d/btk-pig/PiG_Calibration-FlatFoot-Full.c3d"},
      {"gait, limbs (Vicon Plug-in Gait, btk-pig, 100 Hz; two other markers or fewer per segment)",
       "c3d/btk-pig/PiG_Motion-FlatFoot-Full.c3d",
       {{"LKNE", "LTIB", "LANK"},
        {"RKNE", "RTIB", "RANK"},
        {"LANK", "LHEE", "LTOE"},
        {"LELB", "LWRA", "LWRB"}},
       kPigMarkers,
       "c3d/btk-pig/PiG_Calibration-FlatFoot-Full.c3d"},
      {"dance (MOTEK ballet, 30 Hz)",
       "trc/MOTEK/ballet_reduced.trc",
       {{"RFHD", "LFHD", "RBHD", "LBHD"}, {"LFWT", "RFWT", "LBWT", "RBWT"}}},
      {"synthetic walk (the humanoid's procedural walk, 100 Hz, 0.5 mm noise per axis)",
       "",
       {{"LFHD", "RFHD", "LBHD", "RBHD"},
        {"LASI", "RASI", "LPSI", "RPSI"},
        {"LTIB", "LANK", "LMED"},
        {"LHEE", "LTOE", "LMT5"},
        {"RTHI", "RKNE", "RKNM"}},
       {},
       "synthetic"},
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

// One gap of marker m, frames first..last, filled every way into scores[kMethods], scored against
// `exact` (the truth, or the synthetic walk's noise-free positions).
void FillEveryWay(const MarkerTrajectories& truth, const MarkerTrajectories& exact,
                  const Take& take, const ModelFn& model, int m, int first, int last,
                  Score* scores) {
  MarkerTrajectories cut = truth;
  for (int f = first; f <= last; ++f) cut.Set(f, m, Eigen::Vector3d::Constant(NAN), -1.0f, 0);
  for (int method = 0; method < kMethods; ++method) {
    std::vector<Eigen::Vector3d> p;
    if (method == 0) {
      p = NaturalSpline(cut, m, first, last);
    } else {
      const FillMethod fill = static_cast<FillMethod>(method - 1);
      if (fill == FillMethod::kModel && (!model || g_no_model)) continue;  // no skeleton: "-"
      MarkerTrajectories x = cut;
      GapFillOptions options = g_defaults;
      options.steps = {{fill, last - first + 1}};
      options.segments = take.segments;
      options.context_frames = g_context;
      const MarkerTrajectories positions =
          fill == FillMethod::kModel ? model(cut) : MarkerTrajectories{};
      if (FillGaps(&x, options, fill == FillMethod::kModel ? &positions : nullptr).samples_filled >
          0)
        for (int f = first; f <= last; ++f) p.push_back(x.At(f, m));
    }
    if (p.empty()) {
      ++scores[method].failed;
      continue;
    }
    for (int f = first; f <= last; ++f, ++scores[method].samples)
      scores[method].sum += (p[f - first] - exact.At(f, m)).squaredNorm();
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

// The take's data, its exact positions (the data themselves but for the synthetic walk) and the
// model method's positions for cut data (none without a skeleton).
struct TakeData {
  MarkerTrajectories truth, exact;
  ModelFn model;
};

TakeData LoadTake(const Take& take, const std::filesystem::path& data) {
  TakeData out;
  if (take.model == "synthetic") {
    const testing::SyntheticWalk walk = testing::MakeSyntheticWalk(400, 100.0, 0.0005, 10);
    out.truth = walk.measured;
    out.exact = walk.truth;
    out.model = [skeleton = walk.humanoid.skeleton](const MarkerTrajectories& cut) {
      ModelFillOptions options;
      options.refit_window_s = g_refit_window_s;
      return SolveModelPositions(skeleton, cut, options).positions;
    };
    return out;
  }
  out.truth = Markers(ReadMarkerFile(data / take.file).trajectories, take);
  out.exact = out.truth;
  if (!take.model.empty()) {
    const std::filesystem::path skeleton =
        std::filesystem::temp_directory_path() / "gap_fill_bench_skeleton.toml";
    CalibrateSubject(data / take.model, std::nullopt, skeleton);
    out.model = [skeleton](const MarkerTrajectories& cut) {
      return SolveModelPositions(skeleton, cut, {}, g_refit_window_s).positions;
    };
  }
  return out;
}

// "name..: R mm" per segment of the take, for one method.
std::string BySegment(const Take& take, const std::vector<Score>& scores) {
  std::string line;
  for (size_t si = 0; si < scores.size(); ++si) {
    char cell[96];
    const Score& r = scores[si];
    std::snprintf(cell, sizeof(cell), "%s%s..: %.2f mm", si ? ", " : "",
                  take.segments[si][0].c_str(),
                  r.samples ? 1000.0 * std::sqrt(r.sum / r.samples) : NAN);
    line += cell;
  }
  return line;
}

void PrintRow(double seconds, int length, int gaps, const Score* scores) {
  std::printf("| %.2f s | %d | %d |", seconds, length, gaps);
  for (int k = 0; k < kMethods; ++k) {
    const Score& s = scores[k];
    if (s.samples == 0) {
      std::printf(" - |");
      continue;
    }
    std::printf(" %.2f mm", 1000.0 * std::sqrt(s.sum / s.samples));
    if (s.failed) std::printf(" (%d not filled)", s.failed);
    std::printf(" |");
  }
  std::printf("\n");
}

void BenchTake(const Take& take, const std::filesystem::path& data, int trials, unsigned seed) {
  const TakeData loaded = LoadTake(take, data);
  const MarkerTrajectories& truth = loaded.truth;
  std::vector<std::vector<int>> segments;
  for (const std::vector<std::string>& labels : take.segments) {
    segments.emplace_back();
    for (const std::string& label : labels)
      for (int m = 0; m < truth.num_markers(); ++m)
        if (truth.labels[m] == label) segments.back().push_back(m);
  }
  std::printf("\n%s: %s, %d frames, %d markers\n\n", take.name.c_str(),
              take.file.empty() ? "generated" : take.file.c_str(), truth.num_frames,
              truth.num_markers());
  std::printf(
      "| gap | frames | gaps | cubic spline baseline | spline | quintic | pattern | rigid | model "
      "|\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  std::vector<std::string> rigid_lines, model_lines;
  std::mt19937 rng(seed);
  const int rigid = 1 + static_cast<int>(FillMethod::kRigid);
  const int model = 1 + static_cast<int>(FillMethod::kModel);
  for (double seconds : {0.1, 0.25, 0.5, 1.0}) {
    const int length = static_cast<int>(std::lround(seconds * truth.rate_hz));
    Score scores[kMethods];
    std::vector<Score> rigid_by_segment(segments.size()), model_by_segment(segments.size());
    int gaps = 0;
    for (int attempt = 0; gaps < trials && attempt < 100 * trials; ++attempt) {
      const size_t si = rng() % segments.size();
      const int m = segments[si][rng() % segments[si].size()];
      const int first = 1 + static_cast<int>(rng() % (truth.num_frames - length - 1));
      if (!Usable(truth, segments[si], first, first + length - 1)) continue;
      Score one[kMethods];
      FillEveryWay(truth, loaded.exact, take, loaded.model, m, first, first + length - 1, one);
      for (int k = 0; k < kMethods; ++k) {
        scores[k].sum += one[k].sum, scores[k].samples += one[k].samples;
        scores[k].failed += one[k].failed;
      }
      rigid_by_segment[si].sum += one[rigid].sum;
      rigid_by_segment[si].samples += one[rigid].samples;
      model_by_segment[si].sum += one[model].sum;
      model_by_segment[si].samples += one[model].samples;
      ++gaps;
    }
    PrintRow(seconds, length, gaps, scores);
    rigid_lines.push_back(BySegment(take, rigid_by_segment));
    model_lines.push_back(BySegment(take, model_by_segment));
  }
  std::printf("\nrigid per segment (first marker named), 0.1 / 0.25 / 0.5 / 1 s:\n");
  for (const std::string& line : rigid_lines) std::printf("  %s\n", line.c_str());
  if (!loaded.model || g_no_model) return;
  std::printf("model per segment (first marker named), 0.1 / 0.25 / 0.5 / 1 s:\n");
  for (const std::string& line : model_lines) std::printf("  %s\n", line.c_str());
}

}  // namespace
}  // namespace hamilton

int main(int argc, char** argv) {
  CLI::App app("Gap-filling RMSE per method and gap length on real motion (docs/gap_filling.md)");
  std::string data = "../shared/data";
  int trials = 200;
  unsigned seed = 10;
  std::string only;
  app.add_option("--data", data, "the shared data folder")->capture_default_str();
  app.add_option("--take", only,
                 "only the takes whose name holds this (walk, gait, dance, synthetic)");
  app.add_option("--trials", trials, "gaps per length and take")->capture_default_str();
  app.add_option("--seed", seed, "random seed")->capture_default_str();
  app.add_option("--context", hamilton::g_context,
                 "spline, quintic: samples each side for the end derivatives")
      ->capture_default_str();
  app.add_option("--rigid-rate-window", hamilton::g_defaults.rigid_rate_window_s,
                 "rigid: seconds each side for the local rates (0: linear)")
      ->capture_default_str();
  app.add_option("--rigid-weight-floor", hamilton::g_defaults.rigid_weight_floor_m,
                 "rigid: weight floor of the body markers, metres (0: equal weights)")
      ->capture_default_str();
  app.add_option("--model-rate-window", hamilton::g_defaults.model_rate_window_s,
                 "model: seconds each side for the offset's rates (0: linear)")
      ->capture_default_str();
  app.add_option("--model-refit-window", hamilton::g_refit_window_s,
                 "model: seconds near a gap's ends solved again without the marker")
      ->capture_default_str();
  app.add_option(
         "--peer-window", hamilton::g_defaults.peer_window_s,
         "rigid, model: seconds each side over which the peer regression is fitted (0: off)")
      ->capture_default_str();
  app.add_option("--peer-ridge", hamilton::g_defaults.peer_ridge,
                 "rigid, model: the peer regression's ridge penalty")
      ->capture_default_str();
  std::string peers = "all";
  app.add_option("--peers", peers, "rigid, model: the peers of the regression, all or segment")
      ->check(CLI::IsMember({"all", "segment"}))
      ->capture_default_str();
  app.add_flag("--no-model", hamilton::g_no_model, "skip the model method (its solves are slow)");
  CLI11_PARSE(app, argc, argv);
  hamilton::g_defaults.peer_all_markers = peers == "all";
  std::printf("RMSE of the filled samples against the cut-out truth (%d gaps per cell, seed %u)\n",
              trials, seed);
  for (const hamilton::Take& take : hamilton::Takes())
    if (take.name.find(only) != std::string::npos) hamilton::BenchTake(take, data, trials, seed);
  return 0;
}
