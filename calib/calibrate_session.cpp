// CalibrateSession: the session folder's files into CalibrateRig.

#include <filesystem>

#include "calib/calibrate_rig.h"
#include "core/error.h"
#include "core/io/text_io.h"
#include "core/session.h"

namespace hamilton {

Rig CalibrateSession(const std::filesystem::path& dir, const RigCalibrationOptions& options,
                     RigCalibrationSummary* summary) {
  const SessionPaths paths(dir);
  CheckInput(std::filesystem::exists(paths.session_toml()), paths.session_toml().string(), "",
             "no session.toml: is this a session folder?");
  const SessionConfig session = ReadSessionToml(paths.session_toml());
  const std::string session_file = paths.session_toml().string();
  CheckInput(session.cameras.size() >= 2, session_file, "[session].cameras",
             "rig calibration needs at least 2 cameras, the session lists " +
                 std::to_string(session.cameras.size()));
  CheckInput(session.image_size[0] > 0 && session.image_size[1] > 0, session_file,
             "[session].image_size",
             "calibration from corner files needs the cameras' image size: add "
             "image_size = [width, height] (pixels) to [session]");

  std::vector<RigCalibrationInput> cameras;
  for (const std::string& name : session.cameras) {
    RigCalibrationInput& camera = cameras.emplace_back();
    camera.name = name;
    camera.width = session.image_size[0];
    camera.height = session.image_size[1];
    const std::filesystem::path corners = paths.calibration_corners(name);
    camera.calibration_file = corners.string();
    CheckInput(std::filesystem::exists(corners), camera.calibration_file, "",
               "missing: camera " + name + " needs its board corners of the calibration take");
    camera.calibration = ReadCornersCsv(corners);
    const std::filesystem::path floor = paths.floor_corners(name);
    camera.floor_file = floor.string();
    if (std::filesystem::exists(floor)) camera.floor = ReadCornersCsv(floor);
  }
  return CalibrateRig(session.board, cameras, options, summary);
}

}  // namespace hamilton
