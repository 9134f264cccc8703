#pragma once
// Test helpers for the Plug-in Gait files of ../shared/data/c3d/btk-pig: the subject calibrated
// from the static trial (its own PROCESSING values, the lab's 16 mm markers, the stored static
// offsets zeroed in our copy so that they cannot leak in), and the comparison of our angles with
// the ones Vicon stored in the motion trial.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/io/c3d.h"
#include "core/io/subject_io.h"
#include "solve/cgm1_calibration.h"
#include "solve/cgm1_direct.h"

namespace hamilton::testing {

inline constexpr const char* kPigStatic = "c3d/btk-pig/PiG_Calibration-FlatFoot-Full.c3d";
inline constexpr const char* kPigMotion = "c3d/btk-pig/PiG_Motion-FlatFoot-Full.c3d";

inline C3dFile WithoutStaticOffsets(C3dFile file) {
  for (const char* name :
       {"LStaticPlantFlex", "RStaticPlantFlex", "LStaticRotOff", "RStaticRotOff", "HeadOffset"})
    if (C3dGroup* g = file.FindGroup("PROCESSING"))
      for (C3dParameter& p : g->parameters)
        if (p.name == name) p = C3dParameter::Floats(name, {0.0f});
  return file;
}

inline SubjectMeasurements PigSubject(const C3dFile& static_c3d) {
  SubjectMeasurements m;
  m.Set("MarkerDiameter", 16.0, "test subject");
  m.Set("FlatFoot", 1.0, "test subject");
  // The lab used Plug-in Gait's "head level" option: Vicon's file holds a nonzero HeadOffset
  // (computed, so zeroed in our copy and computed again).
  m.Set("HeadFlat", 1.0, "test subject");
  m.MergeFallback(SubjectFromC3dProcessing(static_c3d, "static"));
  return m;
}

// The subject calibrated from the static trial at `static_path` as above.
inline Cgm1Calibration CalibratePig(const Model& model, const std::filesystem::path& static_path) {
  const C3dFile static_c3d = WithoutStaticOffsets(ReadC3d(static_path));
  return CalibrateCgm1(model, C3dToTrajectories(static_c3d), static_path.string(),
                       PigSubject(static_c3d));
}

// The rotated chord's plane angle at a centre j (solve/pig_geometry.h's definition), computed
// another way than pig_geometry.cpp does: the signed angle about the bone axis n = unit(top - j)
// between the normals of the planes (n, wand - j) and (n, marker - j).
inline double ChordPlaneAngle(const Eigen::Vector3d& j, const Eigen::Vector3d& marker,
                              const Eigen::Vector3d& top, const Eigen::Vector3d& wand) {
  const Eigen::Vector3d n = (top - j).normalized();
  const Eigen::Vector3d to_wand = n.cross(wand - j), to_marker = n.cross(marker - j);
  return std::atan2(n.dot(to_wand.cross(to_marker)), to_wand.dot(to_marker));
}

// RMS and largest absolute difference per component (degrees) over frames where both exist.
struct ComponentError {
  std::string name;  // "LHipAngles_x"
  double rms = 0.0, max = 0.0;
  int frames = 0;
};

inline std::vector<ComponentError> CompareWithVicon(const Cgm1Kinematics& result,
                                                    const C3dFile& vicon,
                                                    const std::vector<std::string>& angles) {
  const std::vector<std::string> labels = vicon.PointLabels();
  std::vector<ComponentError> out;
  for (const std::string& name : angles) {
    int column = -1;
    for (size_t i = 0; i < labels.size(); ++i)
      if (labels[i] == name) column = static_cast<int>(i);
    const int a = result.FindAngle(name);
    if (column < 0 || a < 0) continue;
    for (int c = 0; c < 3; ++c) {
      ComponentError e{name + "_" + "xyz"[c], 0.0, 0.0, 0};
      for (int f = 0; f < vicon.num_frames; ++f) {
        const C3dPoint& p = vicon.Point(f, column);
        const double ours = result.Angle(f, a)[c];
        if (!p.Valid() || !std::isfinite(ours)) continue;
        const double theirs = c == 0 ? p.x : c == 1 ? p.y : p.z;
        double d = std::remainder(ours - theirs, 360.0);
        e.rms += d * d;
        e.max = std::max(e.max, std::abs(d));
        ++e.frames;
      }
      if (e.frames > 0) e.rms = std::sqrt(e.rms / e.frames);
      out.push_back(e);
    }
  }
  return out;
}

// The lower-body angles the IK bars are about.
inline const std::vector<std::string> kIkBarAngles = {
    "LPelvisAngles", "RPelvisAngles", "LHipAngles",   "RHipAngles",
    "LKneeAngles",   "RKneeAngles",   "LAnkleAngles", "RAnkleAngles"};

// The bars for a rigid-segment IK against Vicon's per-frame Plug-in Gait on the walk (an
// independent rigid IK measured 0.7-4.4 sagittal, 0.3-5.6 frontal, 0.8-8.7 transverse, 4.25 mm):
// RMS degrees by component, the pelvis's tighter. Prints every component.
inline void ExpectWithinIkBars(const std::vector<ComponentError>& errors) {
  constexpr double kSagittalDeg = 5.0, kFrontalDeg = 6.5, kTransverseDeg = 10.0, kPelvisDeg = 2.0;
  for (const ComponentError& e : errors) {
    std::printf("  %-18s rms %.3f deg  max %.3f deg\n", e.name.c_str(), e.rms, e.max);
    const char axis = e.name.back();
    const double bar = e.name.find("Pelvis") != std::string::npos ? kPelvisDeg
                       : axis == 'x'                              ? kSagittalDeg
                       : axis == 'y'                              ? kFrontalDeg
                                                                  : kTransverseDeg;
    EXPECT_LT(e.rms, bar) << e.name;
  }
}

}  // namespace hamilton::testing
