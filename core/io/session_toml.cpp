// session.toml and board tables (docs/formats.md).

#include <set>
#include <sstream>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/text_io.h"
#include "core/io/toml_util.h"

namespace hamilton {

namespace {

using toml_util::Table;

int SmallInt(const Table& table, std::string_view key) {
  const int64_t value = table.Int(key);
  if (value < 0 || value > 1000000000) table.Fail(key, "must be between 0 and 1e9");
  return static_cast<int>(value);
}

BoardConfig ReadBoard(const Table& table) {
  BoardConfig board;
  const std::string type = table.String("type");
  if (type == "charuco") {
    board.type = BoardType::kCharuco;
  } else if (type == "apriltag_grid") {
    board.type = BoardType::kAprilTagGrid;
  } else if (type == "chessboard") {
    board.type = BoardType::kChessboard;
  } else {
    table.Fail("type", "unknown board type '" + type +
                           "' (expected \"charuco\", \"apriltag_grid\" or \"chessboard\")");
  }
  board.cols = SmallInt(table, "cols");
  board.rows = SmallInt(table, "rows");
  board.square_m = table.Double("square_m");
  if (board.type != BoardType::kChessboard) {
    board.marker_m = table.Double("marker_m");
  } else {
    board.marker_m = table.OptionalDouble("marker_m").value_or(0.0);
  }
  if (board.type == BoardType::kCharuco) {
    board.dictionary = table.OptionalString("dictionary").value_or(board.dictionary);
    board.legacy_pattern = table.OptionalBool("legacy_pattern").value_or(false);
  }
  if (board.type == BoardType::kAprilTagGrid) {
    board.family = table.OptionalString("family").value_or(board.family);
    const std::string order = table.OptionalString("tag_order").value_or("top_left");
    if (order == "top_left") {
      board.tag_order = TagOrder::kTopLeft;
    } else if (order == "bottom_left") {
      board.tag_order = TagOrder::kBottomLeft;
    } else {
      table.Fail("tag_order", "unknown tag order '" + order +
                                  "' (expected \"top_left\", or \"bottom_left\" as Kalibr's "
                                  "aprilgrid)");
    }
  }
  const std::string problem = board.Check();
  if (!problem.empty()) throw InputError(table.file(), table.name(), problem);
  return board;
}

// [wand] markers_m: at least one position, strictly increasing.
std::vector<double> ReadWand(const Table& table) {
  std::vector<double> markers = table.Doubles("markers_m");
  if (markers.empty()) table.Fail("markers_m", "the wand needs at least one marker");
  for (size_t i = 1; i < markers.size(); ++i)
    if (!(markers[i] > markers[i - 1]))
      table.Fail("markers_m", "must be strictly increasing (entry " + std::to_string(i + 1) +
                                  " is not greater than entry " + std::to_string(i) + ")");
  return markers;
}

// [lframe] markers_m: three or more [x, y, z] rows, no two closer than 1 mm.
std::vector<Eigen::Vector3d> ReadLFrame(const Table& table) {
  const std::vector<std::vector<double>> rows = table.DoubleRows("markers_m");
  if (rows.size() < 3) table.Fail("markers_m", "the L-frame needs at least three markers");
  std::vector<Eigen::Vector3d> markers;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() != 3)
      table.Fail("markers_m", "entry " + std::to_string(i + 1) + " is not [x, y, z] (metres)");
    const Eigen::Vector3d point(rows[i][0], rows[i][1], rows[i][2]);
    for (size_t j = 0; j < markers.size(); ++j)
      if ((markers[j] - point).norm() < 1e-3)
        table.Fail("markers_m", "entries " + std::to_string(j + 1) + " and " +
                                    std::to_string(i + 1) + " are closer than 1 mm");
    markers.push_back(point);
  }
  return markers;
}

void WriteBoard(std::ostream& out, const BoardConfig& board) {
  out << "[board]\n";
  out << "type = " << toml_util::Quote(BoardTypeName(board.type)) << "\n";
  out << "cols = " << board.cols << "\n";
  out << "rows = " << board.rows << "\n";
  out << "square_m = " << toml_util::Float(board.square_m) << "\n";
  out << "marker_m = " << toml_util::Float(board.marker_m) << "\n";
  if (board.type == BoardType::kCharuco) {
    out << "dictionary = " << toml_util::Quote(board.dictionary) << "\n";
    if (board.legacy_pattern) out << "legacy_pattern = true\n";
  }
  if (board.type == BoardType::kAprilTagGrid) {
    out << "family = " << toml_util::Quote(board.family) << "\n";
    out << "tag_order = "
        << toml_util::Quote(board.tag_order == TagOrder::kBottomLeft ? "bottom_left" : "top_left")
        << "\n";
  }
}

// [[subject]]: every subject named, names and prefixes unique, files defaulted from the name.
std::vector<SessionSubject> ReadSubjects(const Table& root) {
  std::vector<SessionSubject> subjects;
  std::set<std::string> names, prefixes;
  for (const Table& table : toml_util::TablesOf(root, "subject")) {
    SessionSubject s;
    s.name = table.String("name");
    if (s.name.empty() || s.name.find_first_of(": /\\\t") != std::string::npos)
      table.Fail("name", "must be a non-empty name without ':', '/', '\\' or blanks");
    if (!names.insert(s.name).second)
      table.Fail("name", "subject '" + s.name + "' is listed twice");
    s.model = table.String("model");
    if (s.model.empty()) table.Fail("model", "must name a model");
    s.prefix = table.OptionalString("prefix").value_or(s.name);
    if (s.prefix.empty() || s.prefix.find(':') != std::string::npos)
      table.Fail("prefix", "must be a non-empty prefix without ':'");
    if (!prefixes.insert(s.prefix).second)
      table.Fail("prefix", "prefix '" + s.prefix + "' is used by two subjects");
    s.static_take = table.OptionalString("static").value_or("static_" + s.name);
    s.skeleton = table.OptionalString("skeleton").value_or("skeleton_" + s.name + ".toml");
    s.measurements = table.OptionalString("measurements").value_or("subject_" + s.name + ".toml");
    if (table.Has("functional")) s.functional = table.Strings("functional");
    subjects.push_back(s);
  }
  return subjects;
}

// [fill]: methods in order, and one longest gap (seconds) for all or one per method.
SessionFill ReadFill(const Table& table) {
  SessionFill fill{table.Strings("method"), table.Doubles("max_gap_s")};
  if (fill.methods.empty()) table.Fail("method", "list at least one gap-filling method");
  if (fill.max_gap_s.size() != 1 && fill.max_gap_s.size() != fill.methods.size())
    table.Fail("max_gap_s", "give one longest gap for every method or one per method");
  for (double s : fill.max_gap_s)
    if (!(s > 0.0)) table.Fail("max_gap_s", "must be positive (seconds)");
  return fill;
}

void WriteFill(std::ostream& out, const SessionFill& fill) {
  out << "\n[fill]\nmethod = [";
  for (size_t i = 0; i < fill.methods.size(); ++i)
    out << (i ? ", " : "") << toml_util::Quote(fill.methods[i]);
  out << "]\nmax_gap_s = " << toml_util::FloatArray(fill.max_gap_s.data(), fill.max_gap_s.size())
      << "\n";
}

// `functional = [...]` of a subject's table, when it names trials.
void WriteFunctional(std::ostream& out, const SessionSubject& s) {
  if (s.functional.empty()) return;
  out << "functional = [";
  for (size_t i = 0; i < s.functional.size(); ++i)
    out << (i ? ", " : "") << toml_util::Quote(s.functional[i]);
  out << "]\n";
}

void WriteSubject(std::ostream& out, const SessionSubject& s) {
  out << "\n[[subject]]\nname = " << toml_util::Quote(s.name)
      << "\nprefix = " << toml_util::Quote(s.prefix) << "\nmodel = " << toml_util::Quote(s.model)
      << "\nstatic = " << toml_util::Quote(s.static_take)
      << "\nskeleton = " << toml_util::Quote(s.skeleton)
      << "\nmeasurements = " << toml_util::Quote(s.measurements) << "\n";
  WriteFunctional(out, s);
}

}  // namespace

SessionConfig ReadSessionToml(const std::filesystem::path& path) {
  const toml::table document = toml_util::ParseFile(path);
  const Table root(document, path.string(), "");
  const Table table = root.SubTable("session");
  SessionConfig session;
  session.name = table.OptionalString("name").value_or("");
  session.rate_hz = table.Double("rate_hz");
  if (!(session.rate_hz > 0.0)) table.Fail("rate_hz", "must be positive");
  // Absent or 0: as many frames as the capture take holds (reconstruct counts them).
  session.frames = table.Has("frames") ? SmallInt(table, "frames") : 0;
  session.cameras = table.Strings("cameras");
  if (session.cameras.empty()) table.Fail("cameras", "the session needs at least one camera");
  std::set<std::string> names;
  for (const std::string& camera : session.cameras) {
    if (camera.empty()) table.Fail("cameras", "camera names must not be empty");
    if (!names.insert(camera).second)
      table.Fail("cameras", "camera '" + camera + "' is listed twice");
  }
  if (table.Has("image_size")) {
    const std::vector<int64_t> size = table.Ints("image_size");
    if (size.size() != 2 || size[0] <= 0 || size[1] <= 0 || size[0] > 1000000 || size[1] > 1000000)
      table.Fail("image_size", "expected [width, height] in pixels, both positive");
    session.image_size = {static_cast<int>(size[0]), static_cast<int>(size[1])};
  }
  if (root.Has("board")) session.board = ReadBoard(root.SubTable("board"));
  if (root.Has("wand")) session.wand_markers_m = ReadWand(root.SubTable("wand"));
  if (root.Has("lframe")) session.lframe_markers_m = ReadLFrame(root.SubTable("lframe"));
  const toml::node* subject_node = root.table().get("subject");
  if (subject_node && subject_node->is_array_of_tables()) {
    session.subjects = ReadSubjects(root);
  } else if (const std::optional<Table> subject = root.OptionalSubTable("subject")) {
    session.subject = SessionSubject{subject->String("model"), subject->String("static")};
    if (session.subject->model.empty()) subject->Fail("model", "must name a model");
    if (session.subject->static_take.empty()) subject->Fail("static", "must name the static take");
    if (subject->Has("functional")) session.subject->functional = subject->Strings("functional");
  }
  if (const std::optional<Table> intrinsics = root.OptionalSubTable("intrinsics")) {
    session.focal_px = intrinsics->Double("focal_px");
    if (!(*session.focal_px > 0.0)) intrinsics->Fail("focal_px", "must be positive (pixels)");
  }
  if (const std::optional<Table> fill = root.OptionalSubTable("fill"))
    session.fill = ReadFill(*fill);
  return session;
}

void WriteSessionToml(const std::filesystem::path& path, const SessionConfig& session) {
  std::ostringstream out;
  out << "[session]\n";
  out << "name = " << toml_util::Quote(session.name) << "\n";
  out << "rate_hz = " << toml_util::Float(session.rate_hz) << "\n";
  out << "frames = " << session.frames << "\n";
  out << "cameras = [";
  for (size_t i = 0; i < session.cameras.size(); ++i)
    out << (i ? ", " : "") << toml_util::Quote(session.cameras[i]);
  out << "]\n";
  if (session.image_size[0] > 0 || session.image_size[1] > 0)
    out << "image_size = [" << session.image_size[0] << ", " << session.image_size[1] << "]\n";
  if (session.board) {
    out << "\n";
    WriteBoard(out, *session.board);
  }
  if (!session.wand_markers_m.empty())
    out << "\n[wand]\nmarkers_m = "
        << toml_util::FloatArray(session.wand_markers_m.data(), session.wand_markers_m.size())
        << "\n";
  if (!session.lframe_markers_m.empty()) {
    out << "\n[lframe]\nmarkers_m = [";
    for (size_t i = 0; i < session.lframe_markers_m.size(); ++i)
      out << (i ? ", " : "") << toml_util::FloatArray(session.lframe_markers_m[i].data(), 3);
    out << "]\n";
  }
  if (session.focal_px)
    out << "\n[intrinsics]\nfocal_px = " << toml_util::Float(*session.focal_px) << "\n";
  if (session.subject)
    out << "\n[subject]\nmodel = " << toml_util::Quote(session.subject->model)
        << "\nstatic = " << toml_util::Quote(session.subject->static_take) << "\n";
  if (session.subject) WriteFunctional(out, *session.subject);
  for (const SessionSubject& subject : session.subjects) WriteSubject(out, subject);
  if (session.fill) WriteFill(out, *session.fill);
  const std::string text = out.str();
  WriteFileAtomically(path, [&](std::ostream& stream) { stream << text; });
}

BoardConfig ReadBoardToml(const std::filesystem::path& path) {
  const toml::table document = toml_util::ParseFile(path);
  const Table root(document, path.string(), "");
  return ReadBoard(root.SubTable("board"));
}

void WriteBoardToml(const std::filesystem::path& path, const BoardConfig& board) {
  std::ostringstream out;
  WriteBoard(out, board);
  const std::string text = out.str();
  WriteFileAtomically(path, [&](std::ostream& stream) { stream << text; });
}

}  // namespace hamilton
