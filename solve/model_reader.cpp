#include "solve/model_reader.h"

#include <algorithm>
#include <array>

#include "core/error.h"
#include "core/io/toml_util.h"
#include "core/rotation/euler.h"
#include "solve/cgm1_subject.h"

#ifndef HAMILTON_MODELS_SOURCE_DIR
#define HAMILTON_MODELS_SOURCE_DIR ""
#endif
#ifndef HAMILTON_MODELS_INSTALL_DIR
#define HAMILTON_MODELS_INSTALL_DIR ""
#endif

namespace hamilton {

namespace {

using toml_util::Table;
using toml_util::TablesOf;

int Axis(const Table& t, std::string_view key, double* sign) {
  std::string a = t.String(key);
  *sign = 1.0;
  if (!a.empty() && a[0] == '-') {
    *sign = -1.0;
    a = a.substr(1);
  }
  if (a == "x") return 0;
  if (a == "y") return 1;
  if (a == "z") return 2;
  t.Fail(key, "want x, y or z (optionally -x, ...)");
}

bool IsLeft(const Table& t) {
  const std::string side = t.String("side");
  if (side != "left" && side != "right") t.Fail("side", "want left or right");
  return side == "left";
}

void CheckParameter(const Table& t, std::string_view key, const std::string& name) {
  if (!Cgm1Parameter(Cgm1Subject{}, name))
    t.Fail(key, "unknown measurement '" + name + "' (docs/models.md lists them)");
}

ModelLength Length(const Table& t) {
  ModelLength l;
  l.sign = t.OptionalDouble("sign").value_or(1.0);
  if (l.sign != 1.0 && l.sign != -1.0) t.Fail("sign", "want 1 or -1");
  if (const std::optional<std::string> w = t.OptionalString("width")) {
    l.kind = ModelLength::Kind::kWidth;
    l.parameter = *w;
    CheckParameter(t, "width", *w);
  } else if (const std::optional<std::string> d = t.OptionalString("distance")) {
    l.kind = ModelLength::Kind::kDistance;
    l.parameter = *d;
    CheckParameter(t, "distance", *d);
  } else if (const std::optional<double> m = t.OptionalDouble("length_m")) {
    l.kind = ModelLength::Kind::kFixed;
    l.metres = *m;
  } else if (t.OptionalBool("marker_radius").value_or(false)) {
    l.kind = ModelLength::Kind::kMarkerRadius;
  } else {
    t.Fail("width", "want one of width, distance, length_m or marker_radius = true");
  }
  return l;
}

std::vector<std::string> Names(const Table& t, std::string_view key, size_t count) {
  std::vector<std::string> v = t.Strings(key);
  if (count && v.size() != count)
    t.Fail(key, "want " + std::to_string(count) + " names, got " + std::to_string(v.size()));
  return v;
}

void ReadScorePoint(const Table& t, ModelPoint* p);

ModelPoint ReadPointBody(const Table& t, const std::string& name, int line) {
  ModelPoint p;
  p.name = name;
  p.line = line;
  const std::string method = t.String("method");
  double sign = 1.0;
  if (method == "midpoint") {
    p.method = PointMethod::kMidpoint;
    p.inputs = Names(t, "of", 0);
    if (p.inputs.empty()) t.Fail("of", "want at least one name");
    p.or_marker = t.OptionalString("or_marker").value_or("");
  } else if (method == "chord") {
    p.method = PointMethod::kChord;
    p.inputs = {t.String("marker"), t.String("proximal"), t.String("wand")};
    p.length = Length(t);
    p.rotate_parameter = t.OptionalString("rotate").value_or("");
    if (!p.rotate_parameter.empty()) CheckParameter(t, "rotate", p.rotate_parameter);
    p.rotate_sign = t.OptionalDouble("rotate_sign").value_or(1.0);
    if (p.rotate_sign != 1.0 && p.rotate_sign != -1.0) t.Fail("rotate_sign", "want 1 or -1");
    p.abadd_parameter = t.OptionalString("abadd").value_or("");
    if (!p.abadd_parameter.empty()) CheckParameter(t, "abadd", p.abadd_parameter);
    p.abadd_sign = t.OptionalDouble("abadd_sign").value_or(1.0);
    if (p.abadd_sign != 1.0 && p.abadd_sign != -1.0) t.Fail("abadd_sign", "want 1 or -1");
  } else if (method == "davis") {
    p.method = PointMethod::kDavis;
    p.segment = t.String("segment");
    p.left = IsLeft(t);
  } else if (method == "along_axis") {
    p.method = PointMethod::kAlongAxis;
    p.inputs = {t.String("from")};
    p.segment = t.String("segment");
    p.axis = Axis(t, "axis", &sign);
    p.length = Length(t);
    p.length.sign *= sign;
  } else if (method == "wand_normal") {
    p.method = PointMethod::kWandNormal;
    p.inputs = {t.String("marker"), t.String("from")};
    p.segment = t.String("segment");
    p.axis = Axis(t, "axis", &sign);
    if (sign < 0) t.Fail("axis", "want a positive axis here");
  } else if (method == "plane_normal") {
    p.method = PointMethod::kPlaneNormal;
    p.inputs = {t.String("origin")};
    for (const std::string& n : Names(t, "normal", 4)) p.inputs.push_back(n);
    p.length = Length(t);
  } else if (method == "interpolate") {
    p.method = PointMethod::kInterpolate;
    p.inputs = {t.String("from"), t.String("to")};
    p.fraction = t.Double("fraction");
    if (!(p.fraction >= 0.0 && p.fraction <= 1.0)) t.Fail("fraction", "want a number in [0, 1]");
  } else if (method == "harrington") {
    p.method = PointMethod::kHarrington;
    p.inputs = Names(t, "pelvis", 4);
    p.left = IsLeft(t);
  } else if (method == "score") {
    ReadScorePoint(t, &p);
  } else {
    t.Fail("method", "unknown method '" + method +
                         "' (midpoint, chord, davis, along_axis, wand_normal, plane_normal, "
                         "interpolate, harrington, score)");
  }
  return p;
}

// method = "score": parent, child, optional parent_markers / child_markers, and a fallback point
// table (any other method) used when calibration had no functional trial.
void ReadScorePoint(const Table& t, ModelPoint* p) {
  p->method = PointMethod::kScore;
  p->segment = t.String("parent");
  p->child = t.String("child");
  if (t.Has("parent_markers")) p->parent_markers = t.Strings("parent_markers");
  if (t.Has("child_markers")) p->child_markers = t.Strings("child_markers");
  p->hinge = t.OptionalBool("hinge").value_or(false);
  const std::optional<Table> fallback = t.OptionalSubTable("fallback");
  if (!fallback) t.Fail("fallback", "missing: the construction used without --functional");
  if (fallback->OptionalString("method").value_or("") == "score")
    t.Fail("fallback", "a fallback cannot be score itself");
  ModelPoint f = ReadPointBody(*fallback, p->name, p->line);
  p->fallback = {f};
}

ModelPoint ReadPoint(const Table& t) {
  return ReadPointBody(t, t.String("name"), toml_util::LineOf(t.table()));
}

ModelFrame ReadFrame(const Table& t) {
  ModelFrame f;
  const std::string method = t.String("method");
  f.origin = t.OptionalString("origin").value_or("");
  f.static_offset = t.OptionalString("static_offset").value_or("");
  if (!f.static_offset.empty()) {
    if (f.static_offset != "foot" && f.static_offset != "head")
      t.Fail("static_offset", "want foot or head");
    if (f.static_offset == "foot") {
      f.left = IsLeft(t);
      f.heel = t.String("heel");
    }
  }
  auto axes = [&t]() {
    try {
      return AxesOrder::Parse(t.String("axes"));
    } catch (const std::invalid_argument& e) {
      t.Fail("axes", e.what());
    }
  };
  if (method == "points") {
    f.method = FrameMethod::kPoints;
    f.axes = axes();
    f.points = Names(t, "points", 3);
  } else if (method == "direction") {
    f.method = FrameMethod::kDirection;
    f.axes = axes();
    f.points = {t.String("from"), t.String("to")};
    f.along = t.String("along");
    double sign = 1.0;
    f.along_axis = Axis(t, "along_axis", &sign);
  } else if (method == "like") {
    f.method = FrameMethod::kLike;
    f.like = t.String("like");
    f.rotate_parameter = t.OptionalString("rotate").value_or("");
    if (!f.rotate_parameter.empty()) CheckParameter(t, "rotate", f.rotate_parameter);
    f.rotate_sign = t.OptionalDouble("rotate_sign").value_or(1.0);
  } else if (method == "world") {
    f.method = FrameMethod::kWorld;
  } else {
    t.Fail("method", "unknown frame method '" + method + "' (points, direction, like, world)");
  }
  if (f.method != FrameMethod::kLike && f.origin.empty()) t.Fail("origin", "missing key");
  return f;
}

std::array<double, 3> Triple(const Table& t, std::string_view key, std::array<double, 3> def) {
  if (!t.Has(key)) return def;
  const std::vector<double> v = t.Doubles(key);
  if (v.size() != 3) t.Fail(key, "want 3 numbers");
  return {v[0], v[1], v[2]};
}

// limits = { swing_deg = 70, twist_deg = [-40, 30], twist_axis = "z" }
ModelJointLimit ReadSwingTwistLimits(const Table& t) {
  ModelJointLimit l;
  l.swing_twist = true;
  for (const char* key : {"sequence", "min_deg", "max_deg"})
    if (t.Has(key)) t.Fail(key, "a swing-twist limit has swing_deg, twist_deg and twist_axis only");
  l.swing_deg = t.OptionalDouble("swing_deg").value_or(180.0);
  if (!(l.swing_deg > 0.0 && l.swing_deg <= 180.0)) t.Fail("swing_deg", "want (0, 180] degrees");
  if (t.Has("twist_deg")) {
    const std::vector<double> v = t.Doubles("twist_deg");
    if (v.size() != 2) t.Fail("twist_deg", "want [min, max] in degrees");
    l.twist_deg = {v[0], v[1]};
  }
  if (!(l.twist_deg[0] <= l.twist_deg[1]) || l.twist_deg[0] < -180.0 || l.twist_deg[1] > 180.0)
    t.Fail("twist_deg", "want -180 <= min <= max <= 180");
  double sign = 1.0;
  if (t.Has("twist_axis")) l.twist_axis = Axis(t, "twist_axis", &sign);
  if (sign < 0) t.Fail("twist_axis", "want x, y or z");
  return l;
}

ModelJointLimit ReadLimits(const Table& t) {
  if (t.Has("swing_deg") || t.Has("twist_deg") || t.Has("twist_axis"))
    return ReadSwingTwistLimits(t);
  ModelJointLimit l;
  l.sequence = t.OptionalString("sequence").value_or("YXZ");
  try {
    const EulerSequence seq = EulerSequence::Parse(l.sequence);
    if (!seq.intrinsic || IsProperEuler(seq))
      t.Fail("sequence", "want intrinsic Tait-Bryan (\"YXZ\")");
  } catch (const std::invalid_argument& e) {
    t.Fail("sequence", e.what());
  }
  l.min_deg = Triple(t, "min_deg", l.min_deg);
  l.max_deg = Triple(t, "max_deg", l.max_deg);
  for (int c = 0; c < 3; ++c)
    if (!(l.min_deg[c] <= l.max_deg[c]) || l.min_deg[c] < -180.0 || l.max_deg[c] > 180.0)
      t.Fail("min_deg", "want -180 <= min_deg <= max_deg <= 180 for each angle");
  return l;
}

ModelSegment ReadSegment(const Table& t) {
  ModelSegment s;
  s.name = t.String("name");
  s.line = toml_util::LineOf(t.table());
  s.parent = t.OptionalString("parent").value_or("");
  if (t.Has("markers")) s.markers = t.Strings("markers");
  const std::optional<Table> frame = t.OptionalSubTable("frame");
  if (!frame) t.Fail("frame", "missing frame definition");
  s.frame = ReadFrame(*frame);
  if (const std::optional<Table> limits = t.OptionalSubTable("limits")) {
    if (s.markers.empty() || s.parent.empty())
      t.Fail("limits", "only a segment with markers and a parent has a joint to limit");
    s.limits = ReadLimits(*limits);
  }
  return s;
}

AngleDefinition ReadAngle(const Table& t) {
  AngleDefinition a;
  a.name = t.String("name");
  a.proximal = t.OptionalString("proximal").value_or("progression");
  if (a.proximal == "progression") a.proximal.clear();
  a.distal = t.String("distal");
  a.sequence = t.OptionalString("sequence").value_or("YXZ");
  try {
    EulerSequence::Parse(a.sequence);
  } catch (const std::invalid_argument& e) {
    t.Fail("sequence", e.what());
  }
  const std::array<double, 3> order = Triple(t, "order", {0, 1, 2});
  for (int i = 0; i < 3; ++i) {
    a.index[i] = static_cast<int>(order[i]);
    if (a.index[i] < 0 || a.index[i] > 2 || a.index[i] != order[i])
      t.Fail("order", "want a permutation of 0, 1, 2");
  }
  a.sign = Triple(t, "signs", {1, 1, 1});
  a.offset_deg = Triple(t, "offsets_deg", {0, 0, 0});
  return a;
}

// [template]: height_m and one [x, y, z] (metres) per marker of the model.
void ReadTemplate(const Table& root, Model* model) {
  const std::optional<Table> t = root.OptionalSubTable("template");
  if (!t) return;
  model->template_height_m = t->Double("height_m");
  if (!(model->template_height_m > 0.5 && model->template_height_m < 2.5))
    t->Fail("height_m", "want a height in (0.5, 2.5) metres");
  const Table markers = t->SubTable("markers");
  for (const std::string& m : model->markers) {
    if (!markers.Has(m)) markers.Fail(m, "missing: the template needs every marker of the model");
    const std::vector<double> v = markers.Doubles(m);
    if (v.size() != 3) markers.Fail(m, "want [x, y, z] in metres");
    model->template_markers.emplace_back(m, Eigen::Vector3d(v[0], v[1], v[2]));
  }
}

}  // namespace

Model ReadModel(const std::filesystem::path& path) {
  const std::string file = path.string();
  const toml::table doc = toml_util::ParseFile(path);
  const Table root(doc, file, "");
  const Table header = root.SubTable("model");
  Model model;
  model.file = file;
  model.name = header.String("name");
  model.description = header.OptionalString("description").value_or("");
  if (header.Has("joint_centres")) model.joint_centres = header.Strings("joint_centres");
  for (const Table& t : TablesOf(root, "segment")) model.segments.push_back(ReadSegment(t));
  for (const Table& t : TablesOf(root, "point")) model.points.push_back(ReadPoint(t));
  for (const Table& t : TablesOf(root, "angle")) model.angles.push_back(ReadAngle(t));
  for (const ModelSegment& s : model.segments)
    for (const std::string& m : s.markers)
      if (!model.HasMarker(m)) model.markers.push_back(m);
  ReadTemplate(root, &model);
  CheckModel(&model);
  return model;
}

std::vector<std::filesystem::path> ModelSearchPath() {
  std::vector<std::filesystem::path> out;
  for (const char* dir : {HAMILTON_MODELS_INSTALL_DIR, HAMILTON_MODELS_SOURCE_DIR})
    if (*dir) out.emplace_back(dir);
  return out;
}

Model LoadModel(const std::string& name) {
  const bool is_path = name.find('/') != std::string::npos ||
                       (name.size() > 5 && name.substr(name.size() - 5) == ".toml");
  if (is_path) return ReadModel(name);
  std::string searched;
  for (const std::filesystem::path& dir : ModelSearchPath()) {
    const std::filesystem::path candidate = dir / (name + ".toml");
    if (std::filesystem::is_regular_file(candidate)) return ReadModel(candidate);
    searched += (searched.empty() ? "" : ", ") + dir.string();
  }
  throw InputError("", "--model", "no model called '" + name + "' (looked in " + searched + ")");
}

int Model::FindSegment(const std::string& n) const {
  for (size_t i = 0; i < segments.size(); ++i)
    if (segments[i].name == n) return static_cast<int>(i);
  return -1;
}

int Model::FindPoint(const std::string& n) const {
  for (size_t i = 0; i < points.size(); ++i)
    if (points[i].name == n) return static_cast<int>(i);
  return -1;
}

bool Model::HasMarker(const std::string& n) const {
  return std::find(markers.begin(), markers.end(), n) != markers.end();
}

}  // namespace hamilton
