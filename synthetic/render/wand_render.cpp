#include "synthetic/render/wand_render.h"

#include <algorithm>
#include <chrono>
#include <optional>

#include "core/error.h"
#include "synthetic/render/raster.h"
#include "synthetic/render/render_util.h"

namespace hamilton {

namespace {

std::vector<PixelEllipse> PointEllipses(const Camera& camera,
                                        const std::vector<Eigen::Vector3d>& points_in_world,
                                        double radius_m) {
  std::vector<PixelEllipse> ellipses;
  for (const Eigen::Vector3d& p : points_in_world) {
    const Eigen::Vector3d in_cam = camera.cam_from_world * p;
    if (in_cam.z() <= radius_m) continue;  // behind the camera, or touching it
    // In the field of view by the pinhole projection too: far outside it, a lens polynomial can
    // fold points back into the image.
    const double reach = 3.0 * camera.fx() * radius_m / in_cam.z() + 4.0;
    const Eigen::Vector2d pinhole(camera.fx() * in_cam.x() / in_cam.z() + camera.cx(),
                                  camera.fy() * in_cam.y() / in_cam.z() + camera.cy());
    const std::optional<Eigen::Vector2d> pixel = camera.Project(p);
    if (!pixel || !camera.InImage(*pixel, -reach) || !camera.InImage(pinhole, -2.0 * reach))
      continue;
    ellipses.push_back(SphereEllipse(camera, in_cam, *pixel, radius_m));
  }
  return ellipses;
}

std::vector<PixelEllipse> GlintEllipses(const std::vector<Centroid>& glints) {
  std::vector<PixelEllipse> ellipses;
  for (const Centroid& g : glints) {
    PixelEllipse e;
    e.center = g.pixel;
    e.shape = Eigen::Matrix2d::Identity() * std::max(0.6, g.radius);
    ellipses.push_back(e);
  }
  return ellipses;
}

}  // namespace

std::string WandRenderOptions::Check() const {
  if (lframe_frames < 1) return "lframe_frames must be at least 1";
  return frame.Check();
}

cv::Mat RenderPointsFrame(const Camera& camera, const std::vector<Eigen::Vector3d>& points_in_world,
                          double marker_radius_m, const std::vector<Centroid>& glints,
                          const CaptureRenderOptions& options, uint64_t seed) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "CaptureRenderOptions: " + problem);
  CheckArgument(marker_radius_m > 0.0, "RenderPointsFrame: marker radius must be positive");
  thread_local cv::Mat signal;  // reused per thread, as in capture_render.cpp
  signal.create(camera.height, camera.width, CV_32F);
  signal.setTo(cv::Scalar(0));
  RenderDiscs(PointEllipses(camera, points_in_world, marker_radius_m), options.marker_level,
              options.blur_sigma_px, options.supersample, &signal);
  RenderDiscs(GlintEllipses(glints), options.reflection_level, options.blur_sigma_px,
              options.supersample, &signal);
  return AddNoiseAndQuantize(signal, options.background_level, options.read_noise,
                             options.shot_noise_gain, seed);
}

ImageWriteSummary WriteWandImages(const SyntheticSession& session, const std::filesystem::path& dir,
                                  const WandRenderOptions& options,
                                  const RenderProgress& progress) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "WandRenderOptions: " + problem);
  CheckArgument(session.options.wand_take, "WriteWandImages: the session has no wand take");
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Camera>& cameras = session.rig.cameras;
  const long num_cameras = static_cast<long>(cameras.size());
  const long wand_frames = static_cast<long>(session.wand.markers_in_world.size());
  const long lframe_frames = options.lframe_frames;
  const double radius_m = session.options.wand.blobs.marker_radius_m;
  const SessionPaths paths(dir);
  for (const Camera& camera : cameras) {
    std::filesystem::create_directories(paths.wand_dir() / camera.name);
    std::filesystem::create_directories(paths.lframe_dir() / camera.name);
  }
  const uint64_t seed = Mix64(options.frame.seed ^ Mix64(session.options.seed ^ 0x57414e44ull));
  const long per_camera = wand_frames + lframe_frames;
  ImageWriteSummary summary;
  ParallelWrite(
      num_cameras * per_camera, options.frame.num_threads, progress,
      [&](long job) {
        const int c = static_cast<int>(job / per_camera);
        const long f = job % per_camera;
        const bool wand = f < wand_frames;
        const std::vector<Eigen::Vector3d>& points =
            wand ? session.wand.markers_in_world[f] : session.options.lframe_markers_m;
        const cv::Mat image =
            RenderPointsFrame(cameras[c], points, radius_m, session.wand.reflections[c],
                              options.frame, Mix64(seed ^ Mix64(1000003ull * c + f)));
        const int index = static_cast<int>(wand ? f : f - wand_frames);
        const std::filesystem::path folder = wand ? paths.wand_dir() : paths.lframe_dir();
        return WritePng(folder / cameras[c].name / FrameFileName(index), image,
                        options.frame.png_compression);
      },
      &summary);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace hamilton
