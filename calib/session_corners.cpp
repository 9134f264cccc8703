#include "calib/session_corners.h"

#include <chrono>
#include <mutex>

#include "core/error.h"
#include "core/io/frame_source.h"
#include "core/io/text_io.h"
#include "core/parallel.h"
#include "core/session.h"

namespace hamilton {

namespace fs = std::filesystem;

namespace {

fs::path CalibrationFolder(const fs::path& dir) { return dir / "calibration"; }
fs::path FloorFolder(const fs::path& dir) { return dir / "calibration" / "floor"; }

void AddFrame(CameraCorners* corners, int frame, const BoardDetection& detection) {
  if (static_cast<int>(corners->frames.size()) <= frame) corners->frames.resize(frame + 1);
  corners->frames[frame] = detection.ToCornerObservations();
}

struct CameraJob {
  std::string camera;
  FrameSource take;
  std::optional<FrameSource> floor;
};

CameraCornerSummary DetectCamera(const fs::path& dir, const CameraJob& job,
                                 const BoardConfig& board, const SessionCornerOptions& options,
                                 const std::function<void()>& frame_done) {
  CameraCornerSummary summary;
  summary.name = job.camera;
  summary.source = job.take.path.string();
  const BoardDetector detector(board, options.detector);
  CameraCorners corners;
  summary.frames = ForEachFrame(
      job.take,
      [&](int frame, const cv::Mat& image) {
        const BoardDetection detection = detector.Detect(image);
        AddFrame(&corners, frame, detection);
        summary.frames_with_board += detection.empty() ? 0 : 1;
        summary.corners += detection.size();
        if (frame_done) frame_done();
        return true;
      },
      options.stride);
  WriteCornersCsv(SessionPaths(dir).calibration_corners(job.camera), corners);
  if (job.floor) {
    CameraCorners floor;
    ForEachFrame(*job.floor, [&](int frame, const cv::Mat& image) {
      const BoardDetection detection = detector.Detect(image);
      if (!detection.empty()) AddFrame(&floor, frame, detection);
      return true;
    });
    if (!floor.frames.empty()) {
      WriteCornersCsv(SessionPaths(dir).floor_corners(job.camera), floor);
      summary.floor = true;
    }
  }
  return summary;
}

}  // namespace

std::string SessionCornerOptions::Check() const {
  if (stride < 1) return "SessionCornerOptions: stride must be at least 1";
  if (num_threads < 0) return "SessionCornerOptions: num_threads must not be negative";
  return detector.Check();
}

bool HasCalibrationImages(const fs::path& dir, const std::string& camera) {
  return FindFrameSource(CalibrationFolder(dir), camera).has_value();
}

std::optional<std::array<int, 2>> CalibrationImageSize(const fs::path& dir,
                                                       const std::string& camera) {
  const std::optional<FrameSource> source = FindFrameSource(CalibrationFolder(dir), camera);
  if (!source) return std::nullopt;
  return FrameSize(*source);
}

SessionCornerSummary DetectSessionCorners(const fs::path& dir, const SessionCornerOptions& options,
                                          const std::function<void(double)>& progress) {
  CheckArgument(options.Check().empty(), options.Check());
  const auto start = std::chrono::steady_clock::now();
  const SessionPaths paths(dir);
  const SessionConfig session = ReadSessionToml(paths.session_toml());
  std::vector<CameraJob> todo;
  SessionCornerSummary summary;
  for (const std::string& camera : session.cameras) {
    std::optional<FrameSource> take = FindFrameSource(CalibrationFolder(dir), camera);
    if (!take) continue;
    if (!options.overwrite && fs::exists(paths.calibration_corners(camera))) {
      CameraCornerSummary skipped;
      skipped.name = camera;
      skipped.source = take->path.string();
      skipped.skipped = true;
      summary.cameras.push_back(skipped);
      continue;
    }
    todo.push_back({camera, std::move(*take), FindFrameSource(FloorFolder(dir), camera)});
  }
  if (!todo.empty()) {
    CheckInput(session.board.has_value(), paths.session_toml().string(), "[board]",
               "missing: detecting the board take needs the board's description");
    const std::string problem = BoardDetectorProblem(*session.board);
    CheckInput(problem.empty(), paths.session_toml().string(), "[board]", problem);
  }
  // Cameras run in parallel, one detector each; frames of one camera in order.
  int expected_frames = 0;
  for (const CameraJob& job : todo)
    expected_frames += ApproximateFrameCount(job.take, options.stride);
  expected_frames = std::max(1, expected_frames);
  std::mutex mutex;
  int done = 0;
  std::vector<CameraCornerSummary> results(todo.size());
  ParallelFor(static_cast<long>(todo.size()), options.num_threads, [&](long i, int) {
    results[i] = DetectCamera(dir, todo[i], *session.board, options, [&] {
      if (!progress) return;
      std::lock_guard<std::mutex> lock(mutex);
      progress(std::min(1.0, static_cast<double>(++done) / expected_frames));
    });
  });
  summary.cameras.insert(summary.cameras.end(), results.begin(), results.end());
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace hamilton
