#pragma once
// `hamilton reconstruct` for takes of any length (docs/streaming.md): a session's take read,
// reconstructed and written window by window.

#include <filesystem>
#include <string>

#include "reconstruct/reconstruct_session.h"
#include "reconstruct/windowed_reconstruct.h"

namespace hamilton {

struct WindowedSessionSummary {
  ReconstructSummary reconstruct;
  int windows = 1;  // 1: the whole take at once (ReconstructSession)
  // Why a take longer than the window went the whole-take way ("" when it did not): no
  // skeleton.toml (unlabelled columns differ between windows), --keep-unlabelled, or cameras still
  // to be detected from images.
  std::string whole_take_reason;
};

// ReconstructSession (reconstruct/reconstruct_session.h) for takes of any length: a take of at
// most window.window_s seconds goes to ReconstructSession unchanged (every output byte as
// before); a longer one is read from capture/<camera>.csv window by window
// (core/io/centroid_stream.h), reconstructed by ReconstructWindowed and written by the streaming
// C3D and TRC writers (core/io/c3d_stream.h, core/io/trc_stream.h) as it goes, with fills.csv,
// labels.csv and rig_changes.toml at the end. Window by window needs skeleton.toml's marker set
// (fixed columns) and centroid files; a long take without them goes the whole-take way, in memory
// (whole_take_reason says why). Throws InputError for bad input.
WindowedSessionSummary ReconstructSessionWindowed(const std::filesystem::path& dir,
                                                  const ReconstructOptions& options = {},
                                                  const WindowOptions& window = {},
                                                  const ReconstructProgress& progress = {});

}  // namespace hamilton
