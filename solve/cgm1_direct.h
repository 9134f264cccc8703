#pragma once
// Direct kinematics of the Conventional Gait Model 1.0 (Plug-in Gait), frame by frame: segment
// frames built from each frame's markers and the calibrated subject, no fitting; the joint centres
// and Plug-in Gait's clinical angles (degrees, its names, sequences and signs). This is what Vicon
// Nexus reports.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/trajectories.h"
#include "solve/cgm1_subject.h"
#include "solve/clinical_angles.h"
#include "solve/marker_frame.h"
#include "solve/model.h"
#include "solve/model_evaluate.h"
#include "solve/progression_frame.h"

namespace hamilton {

struct Cgm1DirectSummary {
  int frames = 0;
  int frames_with_pelvis = 0;
  std::vector<std::string> missing_markers;  // model markers the trial does not have
  std::vector<std::string> ignored_labels;   // markers the model does not use
  std::string Format() const;
};

struct Cgm1Kinematics {
  std::vector<std::string> angle_names;  // "LHipAngles", ...
  std::vector<Eigen::Vector3d> angles;   // [frame * angle_names.size() + a], degrees; NaN absent
  std::vector<std::string> point_names;  // joint centres: "LHJC", ...
  std::vector<Eigen::Vector3d> points;   // [frame * point_names.size() + p], metres; NaN absent
  ProgressionFrame progression;
  Cgm1DirectSummary summary;

  const Eigen::Vector3d& Angle(int frame, int a) const {
    return angles[static_cast<size_t>(frame) * angle_names.size() + a];
  }
  int FindAngle(const std::string& name) const;  // -1 when absent
};

// Frame `frame`'s angles from the model's segment frames into out->angles, each wrapped toward
// (*previous)[a] (Plug-in Gait's continuity, solve/clinical_angles.h), which it updates.
void StoreModelAngles(const Model& model, const SegmentFrames& segments, int frame,
                      std::vector<Eigen::Vector3d>* previous, Cgm1Kinematics* out);

// The model's markers the trial lacks, and the trial's labels the model does not use.
void ListModelMarkers(const Model& model, const MarkerTrajectories& trajectories,
                      const MarkerIndex& index, Cgm1DirectSummary* summary);

// An empty result sized for `frames` frames of the model's angles and joint centres (NaN).
Cgm1Kinematics EmptyKinematics(const Model& model, int frames);

// Direct kinematics of a take fed a chunk of frames at a time (docs/streaming.md): each frame
// depends on its own markers only, except the angles' wrapping toward the previous frame's, which
// is carried across chunks. Fed a take in any chunks, it gives SolveCgm1Direct's angles and
// points, bit for bit. The model, subject and index must outlive it.
class Cgm1DirectStream {
 public:
  // `index`: the take's columns (every chunk has them); `progression`: the take's
  // (ProgressionFinder over a first pass).
  Cgm1DirectStream(const Model& model, const Cgm1Subject& subject, const MarkerIndex& index,
                   const ProgressionFrame& progression);
  // The chunk's kinematics, its frames numbered from 0; summary.frames and frames_with_pelvis
  // count the chunk's frames (no marker lists).
  Cgm1Kinematics Solve(const MarkerTrajectories& chunk);

 private:
  const Model& model_;
  const Cgm1Subject& subject_;
  const MarkerIndex& index_;
  ProgressionFrame progression_;
  std::vector<Eigen::Vector3d> previous_;
};

// The model's points and frames on every frame, its angles and joint centres.
Cgm1Kinematics SolveCgm1Direct(const Model& model, const Cgm1Subject& subject,
                               const MarkerTrajectories& trajectories);

}  // namespace hamilton
