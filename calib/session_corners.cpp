#include "calib/session_corners.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "core/error.h"
#include "core/io/text_io.h"
#include "core/session.h"

namespace hamilton {

namespace fs = std::filesystem;

namespace {

fs::path ImageFolder(const fs::path& dir, const std::string& camera) {
  return dir / "calibration" / camera;
}
fs::path VideoPath(const fs::path& dir, const std::string& camera) {
  return dir / "calibration" / (camera + ".mp4");
}
fs::path FloorImage(const fs::path& dir, const std::string& camera) {
  return dir / "calibration" / "floor" / (camera + ".png");
}

// NNNNNN.png files of a folder, by frame index; the frame index is the file name.
std::vector<std::pair<int, fs::path>> FrameImages(const fs::path& folder) {
  std::vector<std::pair<int, fs::path>> frames;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    const fs::path& p = entry.path();
    if (p.extension() != ".png") continue;
    const std::string stem = p.stem().string();
    if (stem.empty() || stem.find_first_not_of("0123456789") != std::string::npos) continue;
    frames.emplace_back(std::stoi(stem), p);
  }
  std::sort(frames.begin(), frames.end());
  return frames;
}

void AddFrame(CameraCorners* corners, int frame, const BoardDetection& detection) {
  if (static_cast<int>(corners->frames.size()) <= frame) corners->frames.resize(frame + 1);
  corners->frames[frame] = detection.ToCornerObservations();
}

cv::Mat ReadImage(const fs::path& path) {
  cv::Mat image = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  CheckInput(!image.empty(), path.string(), "", "cannot read the image");
  return image;
}

CameraCornerSummary DetectCamera(const fs::path& dir, const std::string& camera,
                                 const BoardConfig& board, const SessionCornerOptions& options,
                                 const std::function<void()>& frame_done) {
  CameraCornerSummary summary;
  summary.name = camera;
  const BoardDetector detector(board, options.detector);
  CameraCorners corners;
  auto record = [&](int frame, const cv::Mat& image) {
    const BoardDetection detection = detector.Detect(image);
    AddFrame(&corners, frame, detection);
    ++summary.frames;
    summary.frames_with_board += detection.empty() ? 0 : 1;
    summary.corners += detection.size();
    if (frame_done) frame_done();
  };
  if (fs::is_directory(ImageFolder(dir, camera))) {
    for (const auto& [frame, path] : FrameImages(ImageFolder(dir, camera)))
      record(frame, ReadImage(path));
  } else {
    const fs::path video = VideoPath(dir, camera);
    cv::VideoCapture capture(video.string());
    CheckInput(capture.isOpened(), video.string(), "", "cannot open the video");
    cv::Mat image;
    for (int frame = 0; capture.read(image); ++frame) record(frame, image);
    CheckInput(summary.frames > 0, video.string(), "", "the video has no frames");
  }
  WriteCornersCsv(SessionPaths(dir).calibration_corners(camera), corners);
  if (fs::exists(FloorImage(dir, camera))) {
    const BoardDetection detection = detector.Detect(ReadImage(FloorImage(dir, camera)));
    if (!detection.empty()) {
      CameraCorners floor;
      AddFrame(&floor, 0, detection);
      WriteCornersCsv(SessionPaths(dir).floor_corners(camera), floor);
      summary.floor = true;
    }
  }
  return summary;
}

}  // namespace

bool HasCalibrationImages(const fs::path& dir, const std::string& camera) {
  return fs::is_directory(ImageFolder(dir, camera)) || fs::exists(VideoPath(dir, camera));
}

std::optional<std::array<int, 2>> CalibrationImageSize(const fs::path& dir,
                                                       const std::string& camera) {
  if (fs::is_directory(ImageFolder(dir, camera))) {
    const auto frames = FrameImages(ImageFolder(dir, camera));
    if (frames.empty()) return std::nullopt;
    const cv::Mat image = ReadImage(frames.front().second);
    return std::array<int, 2>{image.cols, image.rows};
  }
  if (fs::exists(VideoPath(dir, camera))) {
    cv::VideoCapture capture(VideoPath(dir, camera).string());
    CheckInput(capture.isOpened(), VideoPath(dir, camera).string(), "", "cannot open the video");
    return std::array<int, 2>{static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH)),
                              static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT))};
  }
  return std::nullopt;
}

SessionCornerSummary DetectSessionCorners(const fs::path& dir, const SessionCornerOptions& options,
                                          const std::function<void(double)>& progress) {
  CheckArgument(options.Check().empty(), options.Check());
  const auto start = std::chrono::steady_clock::now();
  const SessionPaths paths(dir);
  const SessionConfig session = ReadSessionToml(paths.session_toml());
  std::vector<std::string> todo;
  SessionCornerSummary summary;
  for (const std::string& camera : session.cameras) {
    if (!HasCalibrationImages(dir, camera)) continue;
    if (!options.overwrite && fs::exists(paths.calibration_corners(camera))) {
      summary.cameras.push_back({camera, 0, 0, 0, false, true});
      continue;
    }
    todo.push_back(camera);
  }
  // Cameras run in parallel, one detector each; frames of one camera in order.
  const int expected_frames =
      std::max(1, static_cast<int>(todo.size()) * std::max(1, session.frames));
  std::atomic<int> done{0};
  std::mutex mutex;
  std::vector<CameraCornerSummary> results(todo.size());
  std::exception_ptr failure;
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i; (i = next++) < todo.size();) {
      try {
        results[i] = DetectCamera(dir, todo[i], session.board, options, [&] {
          const int n = ++done;
          if (progress) {
            std::lock_guard<std::mutex> lock(mutex);
            progress(std::min(1.0, static_cast<double>(n) / expected_frames));
          }
        });
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  const int threads =
      std::max(1, std::min<int>(options.num_threads > 0
                                    ? options.num_threads
                                    : static_cast<int>(std::thread::hardware_concurrency()),
                                static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  summary.cameras.insert(summary.cameras.end(), results.begin(), results.end());
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace hamilton
