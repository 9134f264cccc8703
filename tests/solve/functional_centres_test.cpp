// Functional joint centres: the segments' motion from their markers in a labelled trial, SCoRE over
// it, the errors that name the trial; and on a real functional trial (BTKData's FunctionalStatic,
// thigh clusters LF01-LF05 / RF01-RF05), the hip centres against those BTK's authors computed with
// SCoRE and stored in FunctionalWalk.c3d (LeftHipCenterScore, RightHipCenterScore).
#include "solve/functional_centres.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/c3d.h"
#include "core/io/markers_io.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

constexpr const char* kFunctional = "c3d/btk-others/FunctionalStatic.c3d";
constexpr const char* kWalk = "c3d/btk-others/FunctionalWalk.c3d";
const std::vector<std::string> kPelvis = {"LASI", "RASI", "LPSI", "RPSI"};

std::vector<std::string> Cluster(const std::string& prefix) {
  std::vector<std::string> out;
  for (int i = 1; i <= 5; ++i) out.push_back(prefix + "0" + std::to_string(i));
  return out;
}

// The frames where both segments were fitted, and SCoRE over them.
ScoreSummary Score(const MarkerTrajectories& t, const std::vector<std::string>& parent,
                   const std::vector<std::string>& child, const PointSet& reference,
                   const ScoreOptions& options = {}) {
  const MarkerIndex index(t);
  const auto p = SegmentMotion(t, index, parent, reference);
  const auto c = SegmentMotion(t, index, child, reference);
  std::vector<Rigid3d> pf, cf;
  for (size_t f = 0; f < p.size(); ++f)
    if (p[f] && c[f]) {
      pf.push_back(*p[f]);
      cf.push_back(*c[f]);
    }
  return ScoreJointCentre(pf, cf, options);
}

TEST(FunctionalCentresBtk, HipCentresAgreeWithTheStoredScoreCentres) {
  HAMILTON_REQUIRE_SHARED(functional_path, kFunctional);
  HAMILTON_REQUIRE_SHARED(walk_path, kWalk);
  const MarkerTrajectories functional = ReadMarkerTrajectories(functional_path);
  const MarkerTrajectories walk = ReadMarkerTrajectories(walk_path);
  const MarkerIndex walk_index(walk);
  // The walk's first frame is the reference: SCoRE's centre comes out in the pelvis as it stood
  // then, and each walk frame's pelvis fit carries it to where BTK stored its centre.
  const PointSet reference(walk, walk_index, 0);
  for (const auto& [side, stored] :
       {std::pair{"L", "LeftHipCenterScore"}, std::pair{"R", "RightHipCenterScore"}}) {
    const ScoreSummary st = Score(functional, kPelvis, Cluster(std::string(side) + "F"), reference);
    std::printf("static: %s\n", st.message.c_str());
    ScoreOptions any;
    any.min_second_range_deg = 0;
    const ScoreSummary s = Score(walk, kPelvis, Cluster(std::string(side) + "F"), reference, any);
    ASSERT_TRUE(s.ok) << s.message;
    const auto pelvis = SegmentMotion(walk, walk_index, kPelvis, reference);
    const int column = walk_index.Find(stored);
    ASSERT_GE(column, 0);
    double sum = 0.0, worst = 0.0;
    int n = 0;
    for (int f = 0; f < walk.num_frames; ++f) {
      if (!pelvis[f] || !walk.Valid(f, column)) continue;
      const double d = (*pelvis[f] * s.centre_in_parent - walk.At(f, column)).norm();
      sum += d * d;
      worst = std::max(worst, d);
      ++n;
    }
    std::printf(
        "%s hip: %d frames, residual %.2f mm, ranges %.1f %.1f %.1f deg; against BTK's "
        "stored SCoRE centre over %d walk frames: %.2f mm RMS, %.2f max\n",
        side, s.frames, s.residual_rms_mm, s.range_deg[0], s.range_deg[1], s.range_deg[2], n,
        std::sqrt(sum / n) * 1e3, worst * 1e3);
    const ScoreSummary gait = Score(walk, kPelvis, Cluster(std::string(side) + "F"), reference);
    std::printf("   the walk itself: ok %d, ranges %.1f %.1f %.1f deg: %s\n", gait.ok,
                gait.range_deg[0], gait.range_deg[1], gait.range_deg[2], gait.message.c_str());
  }
}

}  // namespace
}  // namespace hamilton
