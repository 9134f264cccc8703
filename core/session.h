#pragma once
// session.toml: what was recorded, and the layout of a session folder (see docs/formats.md).

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/board.h"

namespace hamilton {

// [subject]: how `hamilton run` calibrates the subject when the session has no skeleton.toml.
// [[subject]] (several subjects in the take, docs/two_subjects.md): one table per subject, which
// also names the subject, the prefix of its labels and its own files (relative to the session;
// the defaults follow from the name).
struct SessionSubject {
  std::string model;        // a shipped model by name, or a model file (solve/model_reader.h)
  std::string static_take;  // `static`: a folder of <camera>.csv centroids (static/) or a C3D/TRC
  // `functional`: labelled C3D/TRC motion trials (relative to the session) for the model's SCoRE
  // joint centres (hips, solve/functional_centres.h). Empty: the model's fallbacks.
  std::vector<std::string> functional = {};
  // [[subject]] only (empty in a single [subject] table):
  std::string name = "";          // unique; results/<name>/ and truth/<name>/ hold its files
  std::string prefix = "";        // of its labels ("S1" gives S1:LASI); default: the name
  std::string skeleton = "";      // its calibrated skeleton; default skeleton_<name>.toml
  std::string measurements = "";  // its subject.toml; default subject_<name>.toml
};

// [fill]: gap filling in `hamilton reconstruct` and `hamilton run` (docs/gap_filling.md): the
// methods tried in order for every gap ("spline", "quintic", "pattern", "rigid", "model"; checked
// where they are used) and the longest gap of each, seconds: one value for every method or one
// per method, all positive.
struct SessionFill {
  std::vector<std::string> methods;
  std::vector<double> max_gap_s;
};

struct SessionConfig {
  std::string name;
  double rate_hz = 0.0;  // capture frame rate
  int frames = 0;        // frames in the capture take
  std::vector<std::string> cameras;
  // Optional `image_size = [width, height]` in [session]: the cameras' sensor size in pixels,
  // needed by calibration when the session holds only corner files (no images). {0, 0} when absent.
  std::array<int, 2> image_size{0, 0};
  // [board]: the calibration target; needed only when the session has a board take.
  std::optional<BoardConfig> board;
  // [wand] markers_m: the markers' positions along a straight wand, metres from its first marker,
  // strictly increasing. Empty when the table is absent.
  std::vector<double> wand_markers_m;
  // [lframe] markers_m: the L-frame's marker centres in the world frame it defines (Z up,
  // metres). Empty when the table is absent.
  std::vector<Eigen::Vector3d> lframe_markers_m;
  // [intrinsics] focal_px: the first focal length guess of every camera (pixels) when
  // calibration/intrinsics.toml is absent.
  std::optional<double> focal_px;
  // [subject] model, static, functional.
  std::optional<SessionSubject> subject;
  // [[subject]]: two or more subjects in the take (then `subject` is empty), in the file's order.
  std::vector<SessionSubject> subjects;
  // [fill] method, max_gap_s; absent: no gap filling unless a command asks for it.
  std::optional<SessionFill> fill;
};

// Paths inside a session folder, in one place.
struct SessionPaths {
  std::filesystem::path root;
  explicit SessionPaths(std::filesystem::path dir) : root(std::move(dir)) {}
  std::filesystem::path session_toml() const { return root / "session.toml"; }
  std::filesystem::path rig_toml() const { return root / "rig.toml"; }
  std::filesystem::path skeleton_toml() const { return root / "skeleton.toml"; }
  std::filesystem::path capture_csv(const std::string& camera) const {
    return root / "capture" / (camera + ".csv");
  }
  std::filesystem::path calibration_corners(const std::string& camera) const {
    return root / "calibration" / (camera + ".corners.csv");
  }
  std::filesystem::path floor_corners(const std::string& camera) const {
    return root / "calibration" / "floor" / (camera + ".corners.csv");
  }
  std::filesystem::path wand_dir() const { return root / "calibration" / "wand"; }
  std::filesystem::path wand_csv(const std::string& camera) const {
    return wand_dir() / (camera + ".csv");
  }
  std::filesystem::path lframe_dir() const { return root / "calibration" / "lframe"; }
  std::filesystem::path lframe_csv(const std::string& camera) const {
    return lframe_dir() / (camera + ".csv");
  }
  std::filesystem::path intrinsics_toml() const { return root / "calibration" / "intrinsics.toml"; }
  std::filesystem::path results() const { return root / "results"; }
  std::filesystem::path markers_c3d() const { return results() / "markers.c3d"; }
  std::filesystem::path markers_trc() const { return results() / "markers.trc"; }
  std::filesystem::path fills_csv() const { return results() / "fills.csv"; }
  std::filesystem::path labels_csv() const { return results() / "labels.csv"; }
  // The tracks the labeller left unlabelled (reconstruct/reconstruct_session.h).
  std::filesystem::path unlabelled_c3d() const { return results() / "unlabelled.c3d"; }
  // The labelled markers a later step reads: results/markers.c3d when it exists, else
  // results/markers.trc (which may not exist either).
  std::filesystem::path markers() const {
    return std::filesystem::exists(markers_c3d()) ? markers_c3d() : markers_trc();
  }
  std::filesystem::path truth() const { return root / "truth"; }
  std::filesystem::path subject_toml() const { return root / "subject.toml"; }
  // A subject of [[subject]]: its calibrated skeleton, its measurements, its results folder.
  std::filesystem::path subject_skeleton(const SessionSubject& s) const {
    return root / s.skeleton;
  }
  std::filesystem::path subject_measurements(const SessionSubject& s) const {
    return root / s.measurements;
  }
  std::filesystem::path subject_results(const SessionSubject& s) const {
    return results() / s.name;
  }
  // A static take of centroids: static/<camera>.csv (capture/'s format).
  std::filesystem::path static_csv(const std::string& take, const std::string& camera) const {
    return root / take / (camera + ".csv");
  }
};

}  // namespace hamilton
