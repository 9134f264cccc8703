// hamilton info FILE: what a C3D, TRC, BVH, rig.toml, session.toml (or session folder) holds.
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>

#include "app/commands.h"
#include "core/error.h"
#include "core/io/bvh.h"
#include "core/io/c3d.h"
#include "core/io/c3d_point_kinds.h"
#include "core/io/frame_source.h"
#include "core/io/text_io.h"
#include "core/io/text_lines.h"
#include "core/io/trc.h"

namespace hamilton::app {

namespace fs = std::filesystem;

namespace {

void PrintGaps(const MarkerTrajectories& t) {
  std::cout << "  " << std::left << std::setw(16) << "marker" << std::right << std::setw(10)
            << "valid %" << std::setw(8) << "gaps" << std::setw(14) << "longest gap\n";
  for (int m = 0; m < t.num_markers(); ++m) {
    const MarkerGaps gaps = CountGaps(t, m);
    const double valid =
        t.num_frames > 0 ? 100.0 * (t.num_frames - gaps.missing) / t.num_frames : 0.0;
    std::cout << "  " << std::left << std::setw(16) << t.labels[m] << std::right << std::fixed
              << std::setprecision(1) << std::setw(10) << valid << std::setw(8) << gaps.runs
              << std::setw(13) << gaps.longest_run << "\n";
  }
}

void PrintTrajectories(const MarkerTrajectories& t, const std::string& units) {
  std::cout << "markers: " << t.num_markers() << "\nframes: " << t.num_frames << " (first frame "
            << t.first_frame << ")\nrate: " << t.rate_hz
            << " Hz\nduration: " << (t.rate_hz > 0 ? t.num_frames / t.rate_hz : 0.0)
            << " s\nunits in the file: " << units << "\n";
  PrintGaps(t);
}

// Points that are not markers (Plug-in Gait's angles, forces, ..., docs/c3d.md): counted per kind
// and listed apart, so that "markers:" counts markers only.
void PrintModelOutputs(const C3dFile& file, const MarkerTrajectories& all) {
  const std::vector<C3dPointKind> kinds = ClassifyC3dPoints(file);
  std::map<C3dPointKind, std::vector<std::string>> outputs;
  for (size_t i = 0; i < kinds.size(); ++i)
    if (kinds[i] != C3dPointKind::kMarker) outputs[kinds[i]].push_back(all.labels[i]);
  if (outputs.empty()) return;
  std::cout << "points: " << kinds.size() << " (model outputs besides the markers:";
  const char* separator = " ";
  for (const auto& [kind, labels] : outputs) {
    std::cout << separator << labels.size() << " " << C3dPointKindName(kind);
    separator = ", ";
  }
  std::cout << ")\n";
  for (const auto& [kind, labels] : outputs) {
    std::cout << "  " << C3dPointKindName(kind) << ":";
    for (const std::string& label : labels) std::cout << " " << label;
    std::cout << "\n";
  }
}

void InfoC3d(const fs::path& path) {
  const C3dFile file = ReadC3d(path);
  const char* processor = file.processor == C3dProcessor::kIntel ? "Intel"
                          : file.processor == C3dProcessor::kDec ? "DEC"
                                                                 : "SGI/MIPS";
  std::cout << "C3D: " << processor << ", " << (file.float_storage() ? "float" : "integer")
            << " storage\nanalog channels: " << file.num_analog_channels << " ("
            << file.analog_samples_per_frame << " samples per frame)\ngroups:";
  for (const C3dGroup& group : file.groups) std::cout << " " << group.name;
  std::cout << "\n";
  for (const std::string& warning : file.warnings) std::cout << "warning: " << warning << "\n";
  const MarkerTrajectories all = C3dToTrajectories(file);
  PrintModelOutputs(file, all);
  PrintTrajectories(SelectMarkers(all, C3dMarkerIndices(file)), file.PointUnits());
}

void InfoBvh(const fs::path& path) {
  const BvhMotion motion = ReadBvh(path);
  int joints = 0, channels = 0;
  for (const BvhJoint& joint : motion.joints) {
    joints += joint.end_site ? 0 : 1;
    channels += static_cast<int>(joint.channels.size());
  }
  std::cout << "BVH: " << joints << " joints (+" << motion.joints.size() - joints << " end sites), "
            << channels << " channels\nframes: " << motion.num_frames()
            << "\nframe time: " << motion.frame_time_s << " s ("
            << (motion.frame_time_s > 0 ? 1.0 / motion.frame_time_s : 0.0) << " Hz)\n";
  for (const BvhJoint& joint : motion.joints) {
    int depth = 0;
    for (int p = joint.parent; p >= 0; p = motion.joints[p].parent) ++depth;
    std::cout << "  " << std::string(2 * depth, ' ') << joint.name;
    for (BvhChannel c : joint.channels) std::cout << " " << BvhChannelName(c);
    std::cout << "\n";
  }
}

void InfoRig(const fs::path& path) {
  const Rig rig = ReadRigToml(path);
  std::cout << "rig: " << rig.cameras.size()
            << " cameras, adjusted = " << (rig.adjusted ? "true" : "false")
            << ", RMS reprojection error " << rig.error_px << " px\n";
  std::cout << std::fixed << std::setprecision(3);
  for (const Camera& c : rig.cameras) {
    const Eigen::Vector3d centre = c.CenterInWorld();
    std::cout << "  " << c.name << ": " << c.width << "x" << c.height << ", f = (" << c.fx() << ", "
              << c.fy() << ") px, centre (" << c.cx() << ", " << c.cy() << "), " << c.num_distortion
              << " distortion coefficients, position (" << centre.x() << ", " << centre.y() << ", "
              << centre.z() << ") m\n";
  }
}

// What one take of one camera is: detected files, images or a video (frames as its header says).
std::string TakeDescription(const fs::path& folder, const std::string& camera,
                            const fs::path& detected_file) {
  std::string text;
  if (fs::exists(detected_file)) text = detected_file.filename().string();
  const std::optional<FrameSource> source = FindFrameSource(folder, camera);
  if (source) {
    const int frames = ApproximateFrameCount(*source);
    text += (text.empty() ? "" : ", ") + std::string(source->is_video() ? "video " : "images ") +
            fs::relative(source->path, folder.parent_path()).string() +
            (frames > 0 ? " (" + std::string(source->is_video() ? "~" : "") +
                              std::to_string(frames) + " frames)"
                        : "");
  }
  return text.empty() ? "none" : text;
}

void InfoSession(const fs::path& dir) {
  const SessionPaths paths(dir);
  const SessionConfig s = ReadSessionToml(paths.session_toml());
  std::cout << "session: " << s.name << "\nrate: " << s.rate_hz << " Hz\nframes: " << s.frames
            << " (" << (s.rate_hz > 0 ? s.frames / s.rate_hz : 0.0) << " s)\ncameras:";
  for (const std::string& c : s.cameras) std::cout << " " << c;
  std::cout << "\n";
  if (s.board)
    std::cout << "board: " << BoardTypeName(s.board->type) << " " << s.board->cols << "x"
              << s.board->rows << ", square " << s.board->square_m << " m\n";
  if (!s.wand_markers_m.empty()) {
    std::cout << "wand: " << s.wand_markers_m.size() << " markers over "
              << s.wand_markers_m.back() - s.wand_markers_m.front() << " m\n";
  }
  if (!s.lframe_markers_m.empty())
    std::cout << "L-frame: " << s.lframe_markers_m.size() << " markers\n";
  for (const std::string& c : s.cameras)
    std::cout << c << ": calibration "
              << TakeDescription(dir / "calibration", c, paths.calibration_corners(c))
              << (fs::exists(paths.wand_csv(c)) ? "; wand " + paths.wand_csv(c).filename().string()
                                                : "")
              << (fs::exists(paths.lframe_csv(c))
                      ? "; L-frame " + paths.lframe_csv(c).filename().string()
                      : "")
              << "; capture " << TakeDescription(dir / "capture", c, paths.capture_csv(c)) << "\n";
  auto present = [](const fs::path& p) { return fs::exists(p) ? "yes" : "no"; };
  std::cout << "rig.toml: " << present(paths.rig_toml())
            << "\nskeleton.toml: " << present(paths.skeleton_toml())
            << "\nresults/markers.c3d: " << present(paths.markers_c3d())
            << "\nresults/joints.csv: " << present(paths.results() / "joints.csv")
            << "\ntruth/: " << present(paths.truth()) << "\n";
}

void Info(const fs::path& path) {
  CheckInput(fs::exists(path), path.string(), "", "no such file or folder");
  if (fs::is_directory(path)) return InfoSession(path);
  const std::string ext = ToLower(path.extension().string());
  if (ext == ".c3d") return InfoC3d(path);
  if (ext == ".trc") {
    const MarkerTrajectories t = ReadTrc(path);
    std::cout << "TRC\n";
    return PrintTrajectories(t, "as declared (read to metres)");
  }
  if (ext == ".bvh") return InfoBvh(path);
  if (path.filename() == "session.toml") return InfoSession(path.parent_path());
  if (ext == ".toml") return InfoRig(path);
  throw InputError(path.string(), "",
                   "unknown file type (expected .c3d, .trc, .bvh, rig.toml, "
                   "session.toml or a session folder)");
}

}  // namespace

void RegisterInfo(CLI::App& app) {
  auto path = std::make_shared<fs::path>();
  CLI::App* cmd = app.add_subcommand(
      "info",
      "Show what a file holds: markers, frames, rate, units and gaps per marker (C3D, TRC);\n"
      "joints and channels (BVH); cameras (rig.toml); a session folder's contents.");
  cmd->add_option("FILE", *path, "a .c3d, .trc, .bvh, rig.toml, session.toml or session folder")
      ->required();
  cmd->callback([path] { Info(*path); });
}

}  // namespace hamilton::app
