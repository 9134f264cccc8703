// CalibrateWandSession: the session folder's files into CalibrateWand.

#include <filesystem>

#include "calib/wand/calibrate_wand.h"
#include "core/error.h"
#include "core/io/text_io.h"
#include "core/session.h"

namespace hamilton {

namespace {

namespace fs = std::filesystem;

// The first intrinsics of every camera of the session.
std::vector<Camera> FirstIntrinsics(const SessionPaths& paths, const SessionConfig& session,
                                    const Rig* given) {
  const std::string session_file = paths.session_toml().string();
  std::vector<Camera> cameras;
  if (given || fs::exists(paths.intrinsics_toml())) {
    const Rig rig = given ? *given : ReadRigToml(paths.intrinsics_toml(), session.cameras);
    for (const std::string& name : session.cameras) {
      const std::optional<int> index = rig.Find(name);
      CheckInput(index.has_value(), given ? session_file : paths.intrinsics_toml().string(), "",
                 "no intrinsics for camera " + name);
      cameras.push_back(rig.cameras[*index]);
    }
    return cameras;
  }
  CheckInput(session.focal_px.has_value(), session_file, "[intrinsics].focal_px",
             "missing: a wand calibration without calibration/intrinsics.toml (or a board take) "
             "needs a first focal length guess in pixels");
  CheckInput(session.image_size[0] > 0 && session.image_size[1] > 0, session_file,
             "[session].image_size",
             "missing: a wand calibration from centroids needs the cameras' image size: add "
             "image_size = [width, height] (pixels) to [session]");
  for (const std::string& name : session.cameras) {
    const int w = session.image_size[0], h = session.image_size[1];
    Eigen::Matrix3d K;
    K << *session.focal_px, 0.0, 0.5 * (w - 1), 0.0, *session.focal_px, 0.5 * (h - 1), 0.0, 0.0,
        1.0;
    cameras.push_back(MakeCamera(name, w, h, K, {}, Rigid3d()));
  }
  return cameras;
}

}  // namespace

Rig CalibrateWandSession(const fs::path& dir, const WandCalibrationOptions& options,
                         WandCalibrationSummary* summary, const Rig* first_intrinsics) {
  const SessionPaths paths(dir);
  CheckInput(fs::exists(paths.session_toml()), paths.session_toml().string(), "",
             "no session.toml: is this a session folder?");
  const SessionConfig session = ReadSessionToml(paths.session_toml());
  const std::string session_file = paths.session_toml().string();
  CheckInput(!session.wand_markers_m.empty(), session_file, "[wand].markers_m",
             "missing: the wand take (calibration/wand/) needs the wand's marker positions");
  const bool have_lframe = fs::is_directory(paths.lframe_dir());
  CheckInput(session.wand_markers_m.size() >= 2 || have_lframe, paths.lframe_dir().string(), "",
             "missing: a one-marker wand ([wand] markers_m has one entry) has no length, so its "
             "calibration takes the scale from the L-frame: add the L-frame take "
             "(calibration/lframe/<camera>.csv) and [lframe] markers_m");
  CheckInput(!have_lframe || !session.lframe_markers_m.empty(), session_file, "[lframe].markers_m",
             "missing: the L-frame take (calibration/lframe/) needs the L-frame's marker layout");
  const std::vector<Camera> first = FirstIntrinsics(paths, session, first_intrinsics);
  std::vector<WandCalibrationInput> inputs;
  for (size_t c = 0; c < session.cameras.size(); ++c) {
    const std::string& name = session.cameras[c];
    WandCalibrationInput& input = inputs.emplace_back();
    input.name = name;
    input.first = first[c];
    input.wand_file = paths.wand_csv(name).string();
    // A camera without a wand file never saw the wand: CalibrateWand leaves it out and says so.
    if (fs::exists(paths.wand_csv(name))) input.wand = ReadCentroidCsv(paths.wand_csv(name), 0);
    input.lframe_file = paths.lframe_csv(name).string();
    if (have_lframe && fs::exists(paths.lframe_csv(name)))
      input.lframe = ReadCentroidCsv(paths.lframe_csv(name), 0);
  }
  return CalibrateWand(session.wand_markers_m, session.lframe_markers_m, inputs, options, summary);
}

}  // namespace hamilton
