#include "synthetic/render/capture_render.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <stdexcept>

#include <opencv2/videoio.hpp>

#include "core/camera.h"
#include "core/error.h"
#include "synthetic/humanoid.h"
#include "synthetic/random.h"
#include "synthetic/render/raster.h"
#include "synthetic/render/render_util.h"
#include "synthetic/rig_generator.h"

namespace hamilton {

namespace {

// The body's capsules in the world frame at `frame` (synthetic/humanoid.h), empty without
// self-occlusion.
std::vector<WorldCapsule> BodyAt(const SyntheticSession& session, int frame,
                                 const CaptureRenderOptions& options) {
  if (!options.self_occlusion) return {};
  return CapsulesInWorld(session.humanoid,
                         ForwardKinematics(session.humanoid.skeleton, session.poses[frame]));
}

// The body of every frame, so that the cameras of one frame share one forward kinematics.
std::vector<std::vector<WorldCapsule>> BodyPerFrame(const SyntheticSession& session,
                                                    const CaptureRenderOptions& options) {
  std::vector<std::vector<WorldCapsule>> body(session.markers.num_frames);
  // Frames without a pose are left empty: RenderFrame rejects them.
  const int num_posed =
      std::min(session.markers.num_frames, static_cast<int>(session.poses.size()));
  for (int frame = 0; frame < num_posed; ++frame) body[frame] = BodyAt(session, frame, options);
  return body;
}

// The static reflections of camera `c`: elongated glints at fixed random places.
std::vector<PixelEllipse> Reflections(const Camera& camera, int c,
                                      const CaptureRenderOptions& options, uint64_t seed) {
  Rng rng = Rng::Stream(seed, "render_reflections_" + std::to_string(c));
  std::vector<PixelEllipse> glints;
  for (int i = 0; i < options.reflections_per_camera; ++i) {
    PixelEllipse e;
    e.center = Eigen::Vector2d(rng.Uniform(20.0, camera.width - 20.0),
                               rng.Uniform(20.0, camera.height - 20.0));
    const double a = 0.5 * rng.Uniform(6.0, 16.0);
    const double b = std::max(0.6, a / rng.Uniform(3.0, 6.0));
    const double angle = rng.Uniform(0.0, M_PI);
    const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(angle).toRotationMatrix();
    e.shape = rotation * Eigen::Vector2d(a, b).asDiagonal();
    glints.push_back(e);
  }
  return glints;
}

// Visibility of every marker of one camera and frame: drawn (with their ellipses), occluded,
// dropped.
void VisibleMarkers(const SyntheticSession& session, int c, int frame,
                    const CaptureRenderOptions& options, const std::vector<WorldCapsule>& body,
                    RenderTruth* truth, std::vector<PixelEllipse>* ellipses) {
  const Camera& camera = session.rig.cameras[c];
  const Eigen::Vector3d eye = camera.CenterInWorld();
  const int num_markers = session.markers.num_markers();
  struct Candidate {
    int marker;
    Eigen::Vector3d in_cam;
    Eigen::Vector2d pixel;
  };
  std::vector<Candidate> seen;
  const double radius_m = 0.5 * options.marker_diameter_m;
  for (int m = 0; m < num_markers; ++m) {
    const Eigen::Vector3d& point = session.markers.At(frame, m);
    if (!point.allFinite()) continue;
    const Eigen::Vector3d in_cam = camera.cam_from_world * point;
    if (in_cam.z() <= 10.0 * radius_m) continue;
    // A marker partly inside the image is drawn (and clipped): grow the image by its radius.
    const double grow = camera.fx() * radius_m / in_cam.z() + 3.0 * options.blur_sigma_px + 1.0;
    Eigen::Vector2d pixel;
    if (!ProjectsSafely(camera, in_cam, &pixel, -grow)) continue;
    if (options.self_occlusion && Occluded(eye, point, body)) {
      truth->occluded.push_back(m);
      continue;
    }
    seen.push_back({m, in_cam, pixel});
  }
  // The capture take's random occluders: a marker in view but absent from its centroids was
  // hidden, unless it was merged with a neighbour there.
  std::vector<char> in_capture(num_markers, 0);
  const bool use_capture = options.capture_dropout &&
                           c < static_cast<int>(session.capture.source.size()) &&
                           frame < static_cast<int>(session.capture.source[c].size());
  if (use_capture)
    for (int source : session.capture.source[c][frame])
      if (source >= 0 && source < num_markers) in_capture[source] = 1;
  const double merge = session.options.capture.merge_distance_px;
  for (const Candidate& candidate : seen) {
    if (use_capture && !in_capture[candidate.marker]) {
      bool merged = false;
      for (const Candidate& other : seen)
        if (other.marker != candidate.marker &&
            (other.pixel - candidate.pixel).squaredNorm() < merge * merge)
          merged = true;
      if (!merged) {
        truth->dropped.push_back(candidate.marker);
        continue;
      }
    }
    const PixelEllipse ellipse = SphereEllipse(camera, candidate.in_cam, candidate.pixel, radius_m);
    const cv::Rect box = EllipseBox(ellipse, 3.0 * options.blur_sigma_px);
    const bool clipped = box.x < 0 || box.y < 0 || box.x + box.width > camera.width ||
                         box.y + box.height > camera.height;
    truth->markers.push_back({candidate.marker, candidate.pixel, ellipse.MeanRadius(), clipped});
    ellipses->push_back(ellipse);
  }
}

}  // namespace

std::string CaptureRenderOptions::Check() const {
  if (!(marker_diameter_m > 0.0)) return "marker_diameter_m must be positive";
  if (!(marker_level >= 0.0 && marker_level <= 255.0)) return "marker_level must be in [0, 255]";
  if (!(background_level >= 0.0 && background_level <= 255.0))
    return "background_level must be in [0, 255]";
  if (!(blur_sigma_px >= 0.0 && blur_sigma_px <= 10.0)) return "blur_sigma_px must be in [0, 10]";
  if (!(read_noise >= 0.0)) return "read_noise must not be negative";
  if (!(shot_noise_gain >= 0.0)) return "shot_noise_gain must not be negative";
  if (reflections_per_camera < 0) return "reflections_per_camera must not be negative";
  if (!(reflection_level >= 0.0 && reflection_level <= 255.0))
    return "reflection_level must be in [0, 255]";
  if (supersample < 1 || supersample > 64) return "supersample must be in [1, 64]";
  if (png_compression < 0 || png_compression > 9) return "png_compression must be in [0, 9]";
  if (num_threads < 0) return "num_threads must not be negative";
  return "";
}

namespace {

// RenderCaptureFrame, with the body of the frame (BodyAt) given when `body` is not null.
cv::Mat RenderFrame(const SyntheticSession& session, int camera, int frame,
                    const CaptureRenderOptions& options, const std::vector<WorldCapsule>* body,
                    RenderTruth* truth) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "CaptureRenderOptions: " + problem);
  CheckArgument(camera >= 0 && camera < static_cast<int>(session.rig.cameras.size()),
                "RenderCaptureFrame: no such camera");
  CheckArgument(frame >= 0 && frame < session.markers.num_frames &&
                    frame < static_cast<int>(session.poses.size()),
                "RenderCaptureFrame: no such frame");
  const Camera& cam = session.rig.cameras[camera];
  const uint64_t seed = Mix64(options.seed ^ Mix64(session.options.seed));
  RenderTruth local;
  RenderTruth* t = truth ? truth : &local;
  *t = RenderTruth{};

  std::vector<PixelEllipse> markers;
  const std::vector<WorldCapsule> own =
      body ? std::vector<WorldCapsule>{} : BodyAt(session, frame, options);
  VisibleMarkers(session, camera, frame, options, body ? *body : own, t, &markers);
  const std::vector<PixelEllipse> glints = Reflections(cam, camera, options, seed);
  for (const PixelEllipse& glint : glints) t->reflections.push_back(glint.center);

  return ComposeFrame(cam.width, cam.height, markers, glints, options,
                      Mix64(seed ^ Mix64(1000003ull * camera + frame)));
}

}  // namespace

cv::Mat RenderCaptureFrame(const SyntheticSession& session, int camera, int frame,
                           const CaptureRenderOptions& options, RenderTruth* truth) {
  return RenderFrame(session, camera, frame, options, nullptr, truth);
}

std::string FrameFileName(int frame) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.png", frame);
  return name;
}

ImageWriteSummary WriteCaptureImages(const SyntheticSession& session,
                                     const std::filesystem::path& dir,
                                     const CaptureRenderOptions& options,
                                     const RenderProgress& progress) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "CaptureRenderOptions: " + problem);
  const auto start = std::chrono::steady_clock::now();
  const int num_cameras = static_cast<int>(session.rig.cameras.size());
  const int num_frames = session.markers.num_frames;
  for (const Camera& camera : session.rig.cameras)
    std::filesystem::create_directories(dir / "capture" / camera.name);
  const long jobs = static_cast<long>(num_cameras) * num_frames;
  const std::vector<std::vector<WorldCapsule>> body = BodyPerFrame(session, options);
  ImageWriteSummary summary;
  ParallelWrite(
      jobs, options.num_threads, progress,
      [&](long job) {
        const int c = static_cast<int>(job / num_frames);
        const int f = static_cast<int>(job % num_frames);
        const cv::Mat image = RenderFrame(session, c, f, options, &body[f], nullptr);
        const std::filesystem::path path =
            dir / "capture" / session.rig.cameras[c].name / FrameFileName(f);
        return WritePng(path, image, options.png_compression);
      },
      &summary);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

std::string CaptureVideoOptions::Check() const {
  if (fourcc.size() != 4) return "fourcc must be four characters (e.g. FFV1)";
  if (extension.size() < 2 || extension[0] != '.') return "extension must start with a dot";
  if (!(rate_hz >= 0.0)) return "rate_hz must not be negative";
  return "";
}

namespace {

// Renders and encodes every frame of camera `c` in order into `path`.
void WriteCameraVideo(const SyntheticSession& session, int c, const std::filesystem::path& path,
                      const CaptureRenderOptions& options, const CaptureVideoOptions& video,
                      const std::vector<std::vector<WorldCapsule>>& body,
                      const std::function<void()>& frame_done) {
  const Camera& camera = session.rig.cameras[c];
  const double rate = video.rate_hz > 0.0            ? video.rate_hz
                      : session.config.rate_hz > 0.0 ? session.config.rate_hz
                                                     : 30.0;
  const std::string& f = video.fourcc;
  cv::VideoWriter writer(path.string(), cv::CAP_FFMPEG,
                         cv::VideoWriter::fourcc(f[0], f[1], f[2], f[3]), rate,
                         cv::Size(camera.width, camera.height), /*isColor=*/false);
  if (!writer.isOpened())
    throw std::runtime_error("cannot write " + path.string() + " with codec " + f +
                             " (OpenCV's FFmpeg backend)");
  for (int frame = 0; frame < session.markers.num_frames; ++frame) {
    writer.write(RenderFrame(session, c, frame, options, &body[frame], nullptr));
    frame_done();
  }
  writer.release();
}

}  // namespace

ImageWriteSummary WriteCaptureVideos(const SyntheticSession& session,
                                     const std::filesystem::path& dir,
                                     const CaptureRenderOptions& options,
                                     const CaptureVideoOptions& video,
                                     const RenderProgress& progress) {
  std::string problem = options.Check();
  CheckArgument(problem.empty(), "CaptureRenderOptions: " + problem);
  problem = video.Check();
  CheckArgument(problem.empty(), "CaptureVideoOptions: " + problem);
  const auto start = std::chrono::steady_clock::now();
  const int num_cameras = static_cast<int>(session.rig.cameras.size());
  const long total = static_cast<long>(num_cameras) * session.markers.num_frames;
  std::filesystem::create_directories(dir / "capture");
  const std::vector<std::vector<WorldCapsule>> body = BodyPerFrame(session, options);
  std::mutex mutex;
  long done = 0;
  const std::function<void()> frame_done = [&] {
    if (!progress) return;
    std::lock_guard<std::mutex> lock(mutex);
    progress(static_cast<double>(++done) / static_cast<double>(std::max(1L, total)));
  };
  ImageWriteSummary summary;
  ParallelWrite(
      num_cameras, options.num_threads, {},
      [&](long c) {
        const std::string& name = session.rig.cameras[c].name;
        // Hidden and with another stem, so that a half-written file is never taken for the take.
        const std::filesystem::path partial =
            dir / "capture" / ("." + name + ".partial" + video.extension);
        const std::filesystem::path path = dir / "capture" / (name + video.extension);
        try {
          WriteCameraVideo(session, static_cast<int>(c), partial, options, video, body, frame_done);
          std::filesystem::rename(partial, path);
        } catch (...) {
          std::error_code ignored;
          std::filesystem::remove(partial, ignored);
          throw;
        }
        return std::filesystem::file_size(path);
      },
      &summary);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace hamilton
