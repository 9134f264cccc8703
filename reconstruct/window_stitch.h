#pragma once
// Stitching the windows of a windowed reconstruction (reconstruct/windowed_reconstruct.h): each
// window is reconstructed over its core frames plus an overlap on each side, and only its core is
// kept. These helpers cut a window's results to its core, move them to the take's frame numbers
// and join the records that a window boundary cut in two.

#include <vector>

#include "core/io/fills_csv.h"
#include "core/io/labels_csv.h"
#include "core/trajectories.h"
#include "reconstruct/bump_check.h"

namespace hamilton {

// Where a window lies in the take (frames of the take, 0-based, ends exclusive).
struct WindowSpan {
  int read_first = 0;  // first frame reconstructed (core_first minus the overlap, at least 0)
  int read_end = 0;
  int core_first = 0;  // the frames the window contributes
  int core_end = 0;

  int core_frames() const { return core_end - core_first; }
};

// The windows of a take of num_frames frames: cores of window_frames frames (the last may be
// shorter) with overlap_frames read on each side. One window when num_frames <= window_frames.
std::vector<WindowSpan> TakeWindows(int num_frames, int window_frames, int overlap_frames);

// Frames [first, first + count) of `t`, its first_frame unchanged (the caller sets it).
MarkerTrajectories SliceFrames(const MarkerTrajectories& t, int first, int count);

// Appends a window's labelled stretches (frames counted from span.read_first) to `take`, cut to
// the window's core and in take frames. A stretch the boundary cut (it ran past the previous
// window's core end and this one starts before this core) continues the take's stretch of the
// same marker that ends just before: they become one, with the lower confidence and both flags.
void AppendWindowLabels(const std::vector<LabelRecord>& window, const WindowSpan& span,
                        std::vector<LabelRecord>* take);

// The same for filled runs: a run cut by the boundary joins the same marker's run of the same
// method that ends just before.
void AppendWindowFills(const std::vector<FillRecord>& window, const WindowSpan& span,
                       std::vector<FillRecord>* take);

// A window's camera changes (frames from span.read_first) in take frames, those that start in the
// window's core (a change in an overlap belongs to the neighbour whose core holds it).
std::vector<CameraChange> WindowChangesInCore(const std::vector<CameraChange>& window,
                                              const WindowSpan& span);

}  // namespace hamilton
