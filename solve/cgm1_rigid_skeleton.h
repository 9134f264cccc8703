#pragma once
// The calibrated subject as a rigid skeleton for inverse kinematics (IK mode): one rigid segment
// per model segment that carries markers, jointed at the model's origins (hip, knee, ankle centres,
// ...) as they sit in the static pose, which is the skeleton's rest pose (core/skeleton.h: every
// segment frame parallel to the world at rest); each marker at its static mean position. Every
// model segment's anatomical frame is kept relative to the rigid segment that carries it, so that
// the model's angles follow from the IK's segment rotations.

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/skeleton.h"
#include "solve/cgm1_subject.h"
#include "solve/marker_frame.h"
#include "solve/model.h"
#include "solve/model_evaluate.h"

namespace hamilton {

// A model segment's anatomical axes in the frame of the rigid segment that carries it (its own, or
// its nearest ancestor with markers).
struct AnatomicalAttachment {
  std::string segment;  // the model segment
  std::string rigid;    // the skeleton segment
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};

struct Cgm1RigidSkeleton {
  Skeleton skeleton;
  std::vector<AnatomicalAttachment> anatomical;
};

// From the static trial's mean marker positions and the calibrated subject. Throws InputError
// naming `file` when the static pose lacks a segment's frame.
Cgm1RigidSkeleton BuildCgm1RigidSkeleton(const Model& model, const Cgm1Subject& subject,
                                         const PointSet& means, const std::string& file);

// The model's segment frames of one IK pose (world_from_segment of every rigid segment).
SegmentFrames AnatomicalFrames(const Cgm1RigidSkeleton& rigid,
                               const std::vector<Rigid3d>& world_from_segment);

}  // namespace hamilton
