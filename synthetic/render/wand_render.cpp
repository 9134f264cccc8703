#include "synthetic/render/wand_render.h"

#include <algorithm>
#include <chrono>

#include "core/error.h"
#include "synthetic/render/raster.h"
#include "synthetic/render/render_util.h"
#include "synthetic/rig_generator.h"

namespace hamilton {

namespace {

std::vector<PixelEllipse> PointEllipses(const Camera& camera,
                                        const std::vector<Eigen::Vector3d>& points_in_world,
                                        double radius_m) {
  std::vector<PixelEllipse> ellipses;
  for (const Eigen::Vector3d& p : points_in_world) {
    const Eigen::Vector3d in_cam = camera.cam_from_world * p;
    if (in_cam.z() <= 10.0 * radius_m) continue;  // behind the camera, or touching it
    // A marker partly inside the image is drawn (and clipped): grow the image by its reach.
    const double grow = 3.0 * camera.fx() * radius_m / in_cam.z() + 4.0;
    Eigen::Vector2d pixel;
    if (!ProjectsSafely(camera, in_cam, &pixel, -grow)) continue;
    ellipses.push_back(SphereEllipse(camera, in_cam, pixel, radius_m));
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
  return ComposeFrame(camera.width, camera.height,
                      PointEllipses(camera, points_in_world, marker_radius_m),
                      GlintEllipses(glints), options, seed);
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
