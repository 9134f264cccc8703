#include "reconstruct/windowed_session.h"

#include <algorithm>
#include <limits>
#include <memory>

#include "core/error.h"
#include "core/io/c3d_stream.h"
#include "core/io/centroid_stream.h"
#include "core/io/text_io.h"
#include "core/io/trc_stream.h"
#include "core/session.h"
#include "reconstruct/session_records.h"

namespace hamilton {

namespace {

// [session].frames, or when it is 0 the longest centroid file's frames (one pass over each file).
int TakeFrames(const SessionPaths& paths, const SessionConfig& session) {
  if (session.frames > 0) return session.frames;
  int frames = 0;
  for (const std::string& name : session.cameras) {
    CentroidStreamReader reader(paths.capture_csv(name), 0);
    reader.ReadToEnd(std::numeric_limits<int>::max());
    frames = std::max(frames, reader.frames_seen());
  }
  return frames;
}

// The C3D and TRC writers, opened at the first chunk: the C3D's residual step comes from it.
class StreamingResults {
 public:
  explicit StreamingResults(const SessionPaths& paths) : paths_(paths) {}

  void Append(const MarkerTrajectories& chunk) {
    if (!c3d_) Open(chunk);
    c3d_->Append(chunk);
    trc_->Append(chunk);
  }
  void Finish() {
    if (!c3d_) return;
    c3d_->Finish();
    trc_->Finish();
  }

 private:
  // Twice the first window's largest residual in 255 steps (WriteC3dTrajectories takes the take's
  // largest, not known before its end); larger residuals saturate.
  void Open(const MarkerTrajectories& chunk) {
    float max_residual_m = 0.0f;
    for (float r : chunk.residuals) max_residual_m = std::max(max_residual_m, r);
    C3dStreamOptions options;
    options.residual_step_mm = std::max(0.01, 2.0 * 1000.0 * max_residual_m / 255.0);
    c3d_ = std::make_unique<C3dStreamWriter>(paths_.markers_c3d(), chunk.labels, chunk.rate_hz, 0,
                                             options);
    trc_ = std::make_unique<TrcStreamWriter>(paths_.markers_trc(), chunk.labels, chunk.rate_hz, 0);
  }

  SessionPaths paths_;
  std::unique_ptr<C3dStreamWriter> c3d_;
  std::unique_ptr<TrcStreamWriter> trc_;
};

// Why the take goes the whole-take way; "" when it can go window by window.
std::string WholeTakeReason(const SessionPaths& paths, const SessionConfig& session,
                            const ReconstructOptions& options) {
  for (const std::string& name : session.cameras)
    if (!std::filesystem::exists(paths.capture_csv(name)))
      return "capture/" + name + ".csv is still to be detected from images";
  if (!session.subjects.empty())
    return "several subjects ([[subject]]): their labels are not stitched across windows yet";
  if (!std::filesystem::exists(paths.skeleton_toml()))
    return "no skeleton.toml: unlabelled columns differ between windows";
  if (!options.drop_unlabelled)
    return "--keep-unlabelled: unlabelled columns differ between windows";
  return "";
}

ReconstructSummary ReconstructTakeWindowed(const SessionPaths& paths, const SessionConfig& session,
                                           int frames, const ReconstructOptions& options,
                                           const WindowOptions& window,
                                           const ReconstructProgress& progress) {
  const Rig rig = ReadRigToml(paths.rig_toml(), session.cameras);
  CheckInput(rig.cameras.size() >= 2, paths.session_toml().string(), "[session].cameras",
             "reconstruction needs at least two cameras");
  const Skeleton skeleton = ReadSkeletonToml(paths.skeleton_toml());
  CheckInput(!skeleton.markers.empty(), paths.skeleton_toml().string(), "",
             "a take reconstructed window by window needs the skeleton's marker set");
  // Each pass reads the files from their start with readers of its own.
  const OpenCentroids open = [&]() -> CentroidRange {
    auto readers = std::make_shared<std::vector<std::unique_ptr<CentroidStreamReader>>>();
    for (const std::string& name : session.cameras)
      readers->push_back(std::make_unique<CentroidStreamReader>(paths.capture_csv(name), frames));
    return [readers](int first, int count, int next_first) {
      std::vector<CameraCentroids> out;
      for (auto& reader : *readers) out.push_back(reader->Read(first, count, next_first));
      return out;
    };
  };
  std::filesystem::create_directories(paths.results());
  StreamingResults results(paths);
  ReconstructSummary summary = ReconstructWindowed(
      rig, frames, session.rate_hz, skeleton, open,
      [&](const MarkerTrajectories& chunk) { results.Append(chunk); }, options, window, progress);
  results.Finish();
  WriteReconstructionRecords(paths, session, rig, &summary);
  return summary;
}

}  // namespace

WindowedSessionSummary ReconstructSessionWindowed(const std::filesystem::path& dir,
                                                  const ReconstructOptions& options,
                                                  const WindowOptions& window,
                                                  const ReconstructProgress& progress) {
  const std::string problem = window.Check();
  CheckInput(problem.empty(), "", "--window", problem);
  const SessionPaths paths(dir);
  const SessionConfig session = ReadSessionToml(paths.session_toml());
  WindowedSessionSummary out;
  const bool rate_ok = session.rate_hz > 0.0;  // else ReconstructSession names the problem
  const int window_frames = rate_ok ? window.WindowFrames(session.rate_hz) : 0;
  const bool short_take = !rate_ok || (session.frames > 0 && session.frames <= window_frames);
  if (!short_take) out.whole_take_reason = WholeTakeReason(paths, session, options);
  const int frames = short_take || !out.whole_take_reason.empty() ? 0 : TakeFrames(paths, session);
  if (short_take || !out.whole_take_reason.empty() || frames <= window_frames) {
    out.reconstruct = ReconstructSession(dir, options, progress);
    return out;
  }
  out.reconstruct = ReconstructTakeWindowed(paths, session, frames, options, window, progress);
  out.windows = static_cast<int>(
      TakeWindows(frames, window_frames, window.OverlapFrames(session.rate_hz)).size());
  return out;
}

}  // namespace hamilton
