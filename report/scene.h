#pragma once
// The 3D scene of a report from the objects Hamilton reads: markers, a skeleton posed by
// joints.csv (forward kinematics here, so the page only draws), the cameras of a rig.

#include <string>

#include "core/io/text_io.h"
#include "core/rig.h"
#include "core/skeleton.h"
#include "core/trajectories.h"
#include "report/capture_volume.h"
#include "report/report_data.h"

namespace hamilton::report {

// Every sample of every marker (metres, NaN when missing) and its residual in mm.
Scene SceneFromTrajectories(const MarkerTrajectories& markers);

// Frames of the take in the scene: every frame up to `max_frames`, else every k-th, k =
// ceil(frames / max_frames) (the page then says "shown at rate / k Hz").
int SceneFrameStep(int frames, int max_frames);

// Appends to the scene's marker samples the frames of `chunk` (frames first_frame, first_frame +
// 1, ... of the take) that are multiples of scene->frame_step. The scene's labels are the chunk's.
void AppendMarkerFrames(const MarkerTrajectories& chunk, int first_frame, Scene* scene);

// Tells each marker of `scene` the skeleton segment it is attached to (by label), -1 when the
// skeleton has no such marker; sets the scene's segment names and parents.
void AddSkeletonModel(const Skeleton& skeleton, Scene* scene);

// The segment origins of every frame of `joints` (AddSkeletonModel first). `joints_file` names the
// file in the InputError thrown when joints.csv holds a segment the skeleton does not have.
void AddSkeletonMotion(const Skeleton& skeleton, const JointsTake& joints,
                       const std::string& joints_file, Scene* scene);

// joints.csv's segments in skeleton order: order[i] is the column of `joints_segments` of
// skeleton segment i, -1 when joints.csv has none. Throws InputError naming `joints_file` when it
// holds a segment the skeleton does not have.
std::vector<int> SegmentOrder(const Skeleton& skeleton,
                              const std::vector<std::string>& joints_segments,
                              const std::string& joints_file);

// Appends the segment origins of the poses (frames first_frame, ... of the take, rotations in
// joints.csv's order; `order` from SegmentOrder) whose frames are multiples of
// scene->frame_step.
void AppendSkeletonFrames(const Skeleton& skeleton, const std::vector<int>& order,
                          const std::vector<SkeletonPose>& poses, int first_frame, Scene* scene);

// Each camera's centre and image-plane corners at `depth_m` in front of it.
void AddCameras(const Rig& rig, double depth_m, Scene* scene);

// The capture volume's box (none when it is empty).
void AddCaptureVolume(const CaptureVolume& volume, Scene* scene);

}  // namespace hamilton::report
