#pragma once
// The pieces of the BVH writer (core/io/bvh.cpp) that the whole-motion writer and the streaming one
// (core/io/bvh_stream.h) share, so that both write the same bytes. Not for other callers.

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "core/io/bvh.h"

namespace hamilton::bvh_internal {

// Throws std::invalid_argument for a motion WriteBvh cannot write.
void CheckWritable(const BvhMotion& motion, int precision);
// The joints in depth-first order (children in index order), each with its depth.
std::vector<std::pair<int, int>> DepthFirst(const std::vector<BvhJoint>& joints);
// The HIERARCHY section.
void WriteHierarchy(const BvhMotion& motion, const std::vector<std::pair<int, int>>& order,
                    int precision, std::ostream& out);
// "MOTION", "Frames: N" and "Frame Time: T" lines.
std::string MotionHeader(long long num_frames, double frame_time_s);
// Appends the channel values of `frame` of `motion`, one line. `previous` (one per joint) holds the
// Euler angles of the frame before, for continuity, and is updated; `first`: the file's first
// frame (no frame before).
void AppendFrameLine(const BvhMotion& motion, const std::vector<std::pair<int, int>>& order,
                     int frame, bool first, int precision, std::vector<Eigen::Vector3d>& previous,
                     std::string& line);

}  // namespace hamilton::bvh_internal
