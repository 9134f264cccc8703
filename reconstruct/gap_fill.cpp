#include "reconstruct/gap_fill.h"

#include <cmath>

#include "core/error.h"
#include "reconstruct/gap_fill_methods.h"

namespace hamilton {

const char* FillMethodName(FillMethod method) {
  switch (method) {
    case FillMethod::kSpline:
      return "spline";
    case FillMethod::kQuintic:
      return "quintic";
    case FillMethod::kPattern:
      return "pattern";
    case FillMethod::kRigid:
      return "rigid";
    case FillMethod::kModel:
      return "model";
  }
  return "unknown";
}

bool ParseFillMethod(const std::string& name, FillMethod* method) {
  for (int i = 0; i < kNumFillMethods; ++i)
    if (name == FillMethodName(static_cast<FillMethod>(i))) {
      *method = static_cast<FillMethod>(i);
      return true;
    }
  return false;
}

std::string GapFillOptions::Check() const {
  for (const FillStep& step : steps)
    if (step.max_gap_frames < 1) return "gap_fill: every step's max_gap_frames must be positive";
  if (context_frames < 1) return "gap_fill.context_frames must be at least 1";
  if (selection_frames < 2) return "gap_fill.selection_frames must be at least 2";
  if (!(rigid_auto_spread_m > 0.0)) return "gap_fill.rigid_auto_spread_m must be positive";
  for (const auto& [value, name] : {std::pair{rigid_rate_window_s, "rigid_rate_window_s"},
                                    std::pair{model_rate_window_s, "model_rate_window_s"},
                                    std::pair{rigid_weight_floor_m, "rigid_weight_floor_m"},
                                    std::pair{peer_window_s, "peer_window_s"}})
    if (!(value >= 0.0) || !std::isfinite(value))
      return std::string("gap_fill.") + name + " must be finite and not negative";
  if (!(peer_ridge > 0.0) || !std::isfinite(peer_ridge))
    return "gap_fill.peer_ridge must be positive and finite";
  for (const std::vector<std::string>& segment : segments)
    if (segment.size() < 3) return "gap_fill: a rigid segment needs at least three markers";
  return "";
}

namespace {

int FindLabel(const MarkerTrajectories& x, const std::string& label) {
  for (int m = 0; m < x.num_markers(); ++m)
    if (x.labels[m] == label) return m;
  return -1;
}

// For every marker, the other markers that share a rigid segment with it (the union of its groups).
std::vector<std::vector<int>> Bodies(const MarkerTrajectories& x,
                                     const std::vector<std::vector<std::string>>& segments) {
  std::vector<std::vector<int>> bodies(x.num_markers());
  for (const std::vector<std::string>& segment : segments) {
    std::vector<int> members;
    for (const std::string& label : segment)
      if (const int m = FindLabel(x, label); m >= 0) members.push_back(m);
    for (int m : members)
      for (int c : members)
        if (c != m) bodies[m].push_back(c);
  }
  return bodies;
}

// A window in seconds as frames at rate_hz; 0 without a rate.
int RateFrames(double window_s, double rate_hz) {
  return rate_hz > 0.0 ? static_cast<int>(std::lround(window_s * rate_hz)) : 0;
}

// The peer regression of the options at rate_hz.
gap_fill::PeerRegression Regression(const GapFillOptions& options, double rate_hz) {
  gap_fill::PeerRegression regression;
  regression.window = RateFrames(options.peer_window_s, rate_hz);
  regression.ridge = options.peer_ridge;
  return regression;
}

// Every marker of x but m.
std::vector<int> AllBut(const MarkerTrajectories& x, int m) {
  std::vector<int> out;
  for (int c = 0; c < x.num_markers(); ++c)
    if (c != m) out.push_back(c);
  return out;
}

// The positions step `method` gives the gap a+1 .. b-1 of marker m, empty when it cannot fill it.
std::vector<Eigen::Vector3d> FillOne(const MarkerTrajectories& x, int m, int a, int b,
                                     FillMethod method, const GapFillOptions& options, int donor,
                                     const std::vector<int>& body,
                                     const MarkerTrajectories* model) {
  switch (method) {
    case FillMethod::kSpline:
    case FillMethod::kQuintic:
      return gap_fill::FillHermite(x, m, a, b, method == FillMethod::kQuintic ? 5 : 3,
                                   options.context_frames);
    case FillMethod::kPattern:
      return gap_fill::FillPattern(x, m, a, b, donor, options.selection_frames);
    case FillMethod::kRigid:
      if (!options.segments.empty() && body.empty()) return {};  // on no listed segment
      return gap_fill::FillRigid(
          x, m, a, b, body,
          {options.selection_frames, options.rigid_auto_spread_m,
           RateFrames(options.rigid_rate_window_s, x.rate_hz), options.rigid_weight_floor_m,
           Regression(options, x.rate_hz), options.peer_all_markers});
    case FillMethod::kModel:
      if (model == nullptr) return {};
      return gap_fill::FollowModel(
          x, m, a, b, *model, options.peer_all_markers ? AllBut(x, m) : body,
          RateFrames(options.model_rate_window_s, x.rate_hz), Regression(options, x.rate_hz));
  }
  return {};
}

}  // namespace

GapFillSummary FillGaps(MarkerTrajectories* trajectories, const GapFillOptions& options,
                        const MarkerTrajectories* model) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  CheckArgument(model == nullptr || (model->labels == trajectories->labels &&
                                     model->num_frames == trajectories->num_frames),
                "gap_fill: the model positions must have the trajectories' labels and frames");
  GapFillSummary summary;
  if (options.steps.empty()) return summary;
  MarkerTrajectories& out = *trajectories;
  const MarkerTrajectories x = out;  // fills read the given trajectories only
  const int donor = options.donor.empty() ? -1 : FindLabel(x, options.donor);
  CheckArgument(options.donor.empty() || donor >= 0,
                "gap_fill: the donor '" + options.donor + "' is not a marker of the take");
  const std::vector<std::vector<int>> bodies = Bodies(x, options.segments);
  for (int m = 0; m < x.num_markers(); ++m) {
    int last_valid = -1;
    for (int f = 0; f < x.num_frames; ++f) {
      if (!x.Valid(f, m)) continue;
      const int a = last_valid, b = f, gap = b - a - 1;
      last_valid = f;
      if (a < 0 || gap == 0) continue;
      bool filled = false;
      for (const FillStep& step : options.steps) {
        if (gap > step.max_gap_frames) continue;
        const std::vector<Eigen::Vector3d> p =
            FillOne(x, m, a, b, step.method, options, donor, bodies[m], model);
        if (p.empty()) continue;
        for (int g = a + 1; g < b; ++g) out.Set(g, m, p[g - a - 1], 0.0f, 0);
        const int method = static_cast<int>(step.method);
        ++summary.gaps_filled;
        ++summary.gaps_by_method[method];
        summary.samples_filled += gap;
        summary.samples_by_method[method] += gap;
        summary.fills.push_back({x.labels[m], x.first_frame + a + 1, x.first_frame + b - 1,
                                 FillMethodName(step.method)});
        filled = true;
        break;
      }
      if (!filled) {
        ++summary.gaps_left;
        summary.left_frames.push_back(x.first_frame + a + 1);
      }
    }
  }
  return summary;
}

}  // namespace hamilton
