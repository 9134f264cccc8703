#pragma once
// Marker trajectories read a chunk of frames at a time from a file whose kind comes from its
// extension (any letter case): .c3d through C3dStreamReader, .trc through TrcStreamReader
// (docs/streaming.md). The chunks, one after the other, hold what ReadMarkerTrajectories (or, with
// markers_only, ReadMarkersOnly) reads of the whole file: core/io/markers_io.h.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/trajectories.h"

namespace hamilton {

class C3dStreamReader;
class TrcStreamReader;

class MarkerStreamReader {
 public:
  // markers_only: a C3D's model outputs (Plug-in Gait's angles, forces, ...; core/io/
  // c3d_point_kinds.h) left out, as ReadMarkersOnly leaves them. Throws InputError naming the file
  // for another extension, and whatever the reader throws.
  explicit MarkerStreamReader(const std::filesystem::path& path, bool markers_only = false);
  ~MarkerStreamReader();
  MarkerStreamReader(const MarkerStreamReader&) = delete;
  MarkerStreamReader& operator=(const MarkerStreamReader&) = delete;

  const std::vector<std::string>& labels() const { return labels_; }
  double rate_hz() const { return rate_hz_; }
  // The file's frame count, -1 when it is known only at the end (TRC: NumFrames is not trusted).
  int num_frames() const { return num_frames_; }
  // The next min(max_frames, frames left) frames, in metres, first_frame set to their 0-based
  // frame number; num_frames 0 at the end of the file.
  MarkerTrajectories Read(int max_frames);

 private:
  std::unique_ptr<C3dStreamReader> c3d_;
  std::unique_ptr<TrcStreamReader> trc_;
  std::vector<int> kept_;  // markers_only C3D: the marker points (SelectMarkers); else empty
  bool select_ = false;
  std::vector<std::string> labels_;
  double rate_hz_ = 0.0;
  int num_frames_ = -1;
};

}  // namespace hamilton
