// CalibrateSession: the session folder's files into CalibrateRig.

#include <filesystem>

#include "calib/calibrate_rig.h"
#include "calib/session_corners.h"
#include "core/error.h"
#include "core/io/text_io.h"
#include "core/session.h"

namespace hamilton {

Rig CalibrateSession(const std::filesystem::path& dir, const RigCalibrationOptions& options,
                     RigCalibrationSummary* summary, const SessionCornerOptions& corner_options,
                     SessionCornerSummary* corner_summary) {
  const SessionPaths paths(dir);
  CheckInput(std::filesystem::exists(paths.session_toml()), paths.session_toml().string(), "",
             "no session.toml: is this a session folder?");
  // The image front-end: cameras whose calibration take is images or a video (and that have no
  // corner file yet) get their board corners detected into calibration/<camera>.corners.csv.
  SessionCornerSummary detected =
      DetectSessionCorners(dir, corner_options, [&options](double fraction) {
        if (options.progress)
          options.progress("board corners", static_cast<int>(100 * fraction), 100);
      });
  if (corner_summary) *corner_summary = std::move(detected);
  const SessionConfig session = ReadSessionToml(paths.session_toml());
  const std::string session_file = paths.session_toml().string();
  CheckInput(session.cameras.size() >= 2, session_file, "[session].cameras",
             "rig calibration needs at least 2 cameras, the session lists " +
                 std::to_string(session.cameras.size()));
  // The image size: [session].image_size, else the size of each camera's calibration images.
  const bool have_size = session.image_size[0] > 0 && session.image_size[1] > 0;

  std::vector<RigCalibrationInput> cameras;
  for (const std::string& name : session.cameras) {
    RigCalibrationInput& camera = cameras.emplace_back();
    camera.name = name;
    std::array<int, 2> size = session.image_size;
    const std::optional<std::array<int, 2>> from_images = CalibrationImageSize(dir, name);
    if (!have_size) {
      CheckInput(from_images.has_value(), session_file, "[session].image_size",
                 "calibration from corner files needs the cameras' image size: add "
                 "image_size = [width, height] (pixels) to [session]");
      size = *from_images;
    } else if (from_images && *from_images != size) {
      throw InputError(session_file, "[session].image_size",
                       "says " + std::to_string(size[0]) + " x " + std::to_string(size[1]) +
                           " pixels, but camera " + name + "'s calibration frames are " +
                           std::to_string((*from_images)[0]) + " x " +
                           std::to_string((*from_images)[1]));
    }
    camera.width = size[0];
    camera.height = size[1];
    const std::filesystem::path corners = paths.calibration_corners(name);
    camera.calibration_file = corners.string();
    CheckInput(std::filesystem::exists(corners), camera.calibration_file, "",
               "missing: camera " + name + " needs its board corners of the calibration take");
    camera.calibration = ReadCornersCsv(corners);
    const std::filesystem::path floor = paths.floor_corners(name);
    camera.floor_file = floor.string();
    if (std::filesystem::exists(floor)) camera.floor = ReadCornersCsv(floor);
  }
  CheckInput(session.board.has_value(), session_file, "[board]",
             "missing: the board take (calibration/<camera>.corners.csv) needs the board's "
             "description (type, cols, rows, square_m, marker_m)");
  return CalibrateRig(*session.board, cameras, options, summary);
}

}  // namespace hamilton
