// hamilton convert IN OUT: C3D <-> TRC, C3D -> C3D, TRC -> TRC, BVH -> BVH, with unit and axis
// options. The kind of each file comes from its extension.
#include <filesystem>
#include <iostream>
#include <string>

#include "app/commands.h"
#include "core/error.h"
#include "core/io/bvh.h"
#include "core/io/c3d.h"
#include "core/io/c3d_point_kinds.h"
#include "core/io/markers_io.h"
#include "core/io/text_lines.h"
#include "core/io/trc.h"

namespace hamilton::app {

namespace fs = std::filesystem;

namespace {

struct ConvertOptions {
  fs::path input, output;
  bool y_up_to_z_up = false;  // the input is Y up (OpenSim TRC, BVH): turn it to Hamilton's Z up
  bool z_up_to_y_up = false;  // the reverse, for tools that expect Y up
  double scale = 0.0;         // BVH only: multiply offsets and translations (0: keep the numbers)
  bool all_points = false;    // C3D -> TRC: also the model outputs (angles, forces, ...)
};

std::string Kind(const fs::path& path) {
  const std::string ext = ToLower(path.extension().string());
  if (ext == ".c3d" || ext == ".trc" || ext == ".bvh") return ext.substr(1);
  throw InputError(path.string(), "",
                   "unknown file type '" + ext + "' (expected .c3d, .trc, .bvh)");
}

void ConvertMarkers(const ConvertOptions& options) {
  const std::string in = Kind(options.input), out = Kind(options.output);
  const bool change_axes = options.y_up_to_z_up || options.z_up_to_y_up;
  if (in == "c3d" && out == "c3d" && !change_axes) {
    // Lossless: analog channels, events and every parameter group survive.
    WriteC3d(options.output, ReadC3d(options.input));
    return;
  }
  MarkerTrajectories trajectories = ReadMarkerTrajectories(options.input);
  if (in == "c3d" && out == "trc" && !options.all_points) {
    // OpenSim reads every TRC column as a marker: Plug-in Gait's angles, forces, ... stay out.
    const C3dFile file = ReadC3d(options.input);
    const std::vector<int> markers = C3dMarkerIndices(file);
    const size_t dropped = trajectories.labels.size() - markers.size();
    trajectories = SelectMarkers(trajectories, markers);
    if (dropped > 0)
      std::cerr << "note: " << dropped
                << " model outputs (angles, forces, ...) left out; --all-points keeps them\n";
  }
  if (options.y_up_to_z_up) TrajectoriesYUpToZUp(&trajectories);
  if (options.z_up_to_y_up) TrajectoriesZUpToYUp(&trajectories);
  if (out == "c3d") {
    WriteC3dTrajectories(options.output, trajectories);
  } else {
    WriteTrc(options.output, trajectories);
  }
  if (in == "c3d" && (out != "c3d" || change_axes))
    std::cerr << "note: only the point data were converted (analog channels and other groups are "
                 "kept by a plain C3D -> C3D conversion)\n";
}

void ConvertBvh(const ConvertOptions& options) {
  BvhMotion motion = ReadBvh(options.input);
  if (options.scale != 0.0) ScaleBvh(&motion, options.scale);
  if (options.y_up_to_z_up) BvhYUpToZUp(&motion);
  CheckInput(!options.z_up_to_y_up, "", "--to-y-up",
             "BVH files are converted from Y up (--to-z-up) only");
  WriteBvh(options.output, motion);
}

void Convert(const ConvertOptions& options) {
  CheckInput(fs::exists(options.input), options.input.string(), "", "no such file");
  CheckInput(!(options.y_up_to_z_up && options.z_up_to_y_up), "", "--to-z-up/--to-y-up",
             "choose one axis change");
  CheckInput(options.scale >= 0.0, "", "--scale", "the scale must be positive");
  const std::string in = Kind(options.input), out = Kind(options.output);
  CheckInput(fs::absolute(options.input) != fs::absolute(options.output), options.output.string(),
             "", "the output must differ from the input");
  if (in == "bvh" || out == "bvh") {
    CheckInput(in == out, options.output.string(), "", "BVH converts only to BVH");
    ConvertBvh(options);
  } else {
    CheckInput(options.scale == 0.0, "", "--scale",
               "--scale applies to BVH (C3D and TRC declare their units)");
    ConvertMarkers(options);
  }
  std::cout << "wrote " << options.output.string() << "\n";
}

}  // namespace

void RegisterConvert(CLI::App& app) {
  auto options = std::make_shared<ConvertOptions>();
  CLI::App* cmd = app.add_subcommand(
      "convert",
      "Convert C3D <-> TRC, C3D -> C3D, TRC -> TRC, BVH -> BVH. C3D and TRC are written in\n"
      "millimetres; readers honour the units a file declares. A BVH keeps its numbers unless\n"
      "--scale is given. Axes change only when asked (--to-z-up, --to-y-up).");
  cmd->add_option("IN", options->input, "input file (.c3d, .trc, .bvh)")->required();
  cmd->add_option("OUT", options->output, "output file (.c3d, .trc, .bvh); written atomically")
      ->required();
  cmd->add_flag("--to-z-up", options->y_up_to_z_up,
                "the input is Y up: map (x, y, z) -> (x, -z, y), Hamilton's Z-up world");
  cmd->add_flag("--to-y-up", options->z_up_to_y_up,
                "the input is Z up (C3D, TRC only): map (x, y, z) -> (x, z, -y)");
  cmd->add_option("--scale", options->scale,
                  "BVH only: multiply offsets and translations, e.g. 0.01 for cm -> m");
  cmd->add_flag("--all-points", options->all_points,
                "C3D -> TRC: keep the model outputs too (angles, forces, moments, powers, segment "
                "frames, centre of mass); by default only markers, as OpenSim expects");
  cmd->callback([options] { Convert(*options); });
}

}  // namespace hamilton::app
