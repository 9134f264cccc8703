#include "core/io/asf_amc.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <string_view>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/text_lines.h"
#include "core/rotation/conversions.h"
#include "core/rotation/euler.h"

namespace hamilton {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// The file's lines, each split into words; '#' starts a comment.
struct Lines {
  std::vector<std::vector<std::string_view>> words;
  explicit Lines(std::string_view text) {
    for (std::string_view line : SplitLines(text))
      words.push_back(SplitWords(line.substr(0, line.find('#'))));
  }
};

std::string Place(size_t index) { return "line " + std::to_string(index + 1); }

class Reader {
 public:
  Reader(const std::string& file) : file_(file) {}
  void Check(bool condition, size_t line, const std::string& what) const {
    if (!condition) Fail(line, what);
  }
  // For the checks that run per frame or per value: `if (!ok) Fail(...)` builds the message only
  // on failure, where Check builds it every time.
  [[noreturn]] void Fail(size_t line, const std::string& what) const {
    throw InputError(file_, Place(line), what);
  }
  double Number(std::string_view s, size_t line) const {
    std::string_view t = s;
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    double value = 0.0;
    const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (t.empty() || error != std::errc() || end != t.data() + t.size() || !std::isfinite(value))
      Fail(line, "bad number '" + std::string(s) + "'");
    return value;
  }
  Eigen::Vector3d Vector(const std::vector<std::string_view>& w, size_t first, size_t line) const {
    Check(w.size() >= first + 3, line, "expected three numbers after '" + std::string(w[0]) + "'");
    return {Number(w[first], line), Number(w[first + 1], line), Number(w[first + 2], line)};
  }
  // A rotation order such as "XYZ": three distinct axes.
  std::array<int, 3> Order(std::string_view s, size_t line) const {
    const std::string order = ToLower(s);
    Check(order.size() == 3, line, "bad rotation order '" + std::string(s) + "'");
    std::array<int, 3> axes{};
    for (int i = 0; i < 3; ++i) {
      const char c = order[static_cast<size_t>(i)];
      Check(c >= 'x' && c <= 'z', line, "bad rotation order '" + std::string(s) + "'");
      axes[static_cast<size_t>(i)] = c - 'x';
    }
    Check(axes[0] != axes[1] && axes[1] != axes[2] && axes[0] != axes[2], line,
          "bad rotation order '" + std::string(s) + "' (three different axes)");
    return axes;
  }
  const std::string& file() const { return file_; }

 private:
  const std::string& file_;
};

// Rotations about the fixed axes `order[0]`, then `order[1]`, then `order[2]` by `angles` (radians,
// angles[i] about axis i).
Eigen::Quaterniond FixedAxesRotation(const Eigen::Vector3d& angles,
                                     const std::array<int, 3>& order) {
  const Eigen::Vector3d ordered(angles[order[0]], angles[order[1]], angles[order[2]]);
  return QuaternionFromEuler(ordered, EulerSequence{order, false}).normalized();
}

std::optional<AsfDof> ParseDof(std::string_view s) {
  static const std::map<std::string, AsfDof> kDofs = {{"tx", AsfDof::kTx}, {"ty", AsfDof::kTy},
                                                      {"tz", AsfDof::kTz}, {"rx", AsfDof::kRx},
                                                      {"ry", AsfDof::kRy}, {"rz", AsfDof::kRz}};
  const auto it = kDofs.find(ToLower(s));
  if (it == kDofs.end()) return std::nullopt;
  return it->second;
}

struct RawBone {
  AsfBone bone;
  Eigen::Vector3d axis_angles = Eigen::Vector3d::Zero();
  std::array<int, 3> axis_order = {0, 1, 2};
  bool has_name = false, has_direction = false, has_length = false;
  size_t line = 0;
};

// Reads one `begin ... end` block of :bonedata starting after line `*i`.
RawBone ParseBone(const Lines& lines, size_t* i, const Reader& r) {
  RawBone raw;
  raw.line = *i;
  for (++*i; *i < lines.words.size(); ++*i) {
    const std::vector<std::string_view>& w = lines.words[*i];
    if (w.empty()) continue;
    const std::string key = ToLower(w[0]);
    if (key == "end") return raw;
    r.Check(key[0] != ':', *i, "the bone block has no 'end'");
    if (key == "name") {
      r.Check(w.size() == 2, *i, "expected one name after 'name'");
      raw.bone.name = std::string(w[1]);
      raw.has_name = true;
    } else if (key == "direction") {
      raw.bone.direction = r.Vector(w, 1, *i);
      const double norm = raw.bone.direction.norm();
      r.Check(norm > 1e-12, *i, "the bone direction is zero");
      raw.bone.direction /= norm;
      raw.has_direction = true;
    } else if (key == "length") {
      r.Check(w.size() == 2, *i, "expected one number after 'length'");
      raw.bone.length = r.Number(w[1], *i);
      r.Check(raw.bone.length >= 0.0, *i, "negative bone length");
      raw.has_length = true;
    } else if (key == "axis") {
      raw.axis_angles = r.Vector(w, 1, *i);
      r.Check(w.size() == 5, *i, "expected 'axis a b c ORDER'");
      raw.axis_order = r.Order(w[4], *i);
    } else if (key == "dof") {
      for (size_t k = 1; k < w.size(); ++k) {
        const std::optional<AsfDof> dof = ParseDof(w[k]);
        r.Check(dof.has_value(), *i, "unsupported dof '" + std::string(w[k]) + "' (rx ry rz only)");
        r.Check(*dof >= AsfDof::kRx, *i,
                "translation dof '" + std::string(w[k]) + "' on a bone is not supported");
        for (AsfDof seen : raw.bone.dofs) r.Check(seen != *dof, *i, "repeated dof");
        raw.bone.dofs.push_back(*dof);
      }
    }
    // id, limits (and their continuation lines), bodymass, cofmass: not needed.
  }
  r.Check(false, lines.words.size() - 1, "the file ends inside a bone block");
  return raw;
}

void ParseRoot(const Lines& lines, size_t* i, const Reader& r, AsfSkeleton* s, RawBone* root) {
  root->bone.name = "root";
  root->has_name = root->has_direction = root->has_length = true;
  root->bone.dofs = {AsfDof::kTx, AsfDof::kTy, AsfDof::kTz, AsfDof::kRx, AsfDof::kRy, AsfDof::kRz};
  for (; *i + 1 < lines.words.size(); ++*i) {
    const std::vector<std::string_view>& w = lines.words[*i + 1];
    if (w.empty()) continue;
    const std::string key = ToLower(w[0]);
    if (key[0] == ':') return;
    const size_t line = *i + 1;
    if (key == "order") {
      root->bone.dofs.clear();
      for (size_t k = 1; k < w.size(); ++k) {
        const std::optional<AsfDof> dof = ParseDof(w[k]);
        r.Check(dof.has_value(), line, "unknown root dof '" + std::string(w[k]) + "'");
        for (AsfDof seen : root->bone.dofs) r.Check(seen != *dof, line, "repeated dof");
        root->bone.dofs.push_back(*dof);
      }
    } else if (key == "axis") {
      r.Check(w.size() == 2, line, "expected 'axis ORDER'");
      root->axis_order = r.Order(w[1], line);
      root->bone.rotation_order = root->axis_order;
    } else if (key == "position") {
      s->root_position = r.Vector(w, 1, line);
    } else if (key == "orientation") {
      root->axis_angles = r.Vector(w, 1, line);
    }
  }
}

// Reads `begin` / `parent child...` lines / `end` into child lists by name.
void ParseHierarchy(const Lines& lines, size_t* i, const Reader& r,
                    std::vector<std::pair<std::string, std::vector<std::string>>>* edges,
                    std::vector<size_t>* edge_lines) {
  for (; *i + 1 < lines.words.size(); ++*i) {
    const std::vector<std::string_view>& w = lines.words[*i + 1];
    if (w.empty()) continue;
    const std::string key = ToLower(w[0]);
    if (key[0] == ':') return;
    if (key == "begin" || key == "end") continue;
    r.Check(w.size() >= 2, *i + 1, "a hierarchy line names a parent and its children");
    edges->emplace_back(std::string(w[0]), std::vector<std::string>(w.begin() + 1, w.end()));
    edge_lines->push_back(*i + 1);
  }
}

}  // namespace

int AsfSkeleton::Find(const std::string& bone_name) const {
  for (size_t b = 0; b < bones.size(); ++b) {
    if (bones[b].name == bone_name) return static_cast<int>(b);
  }
  return -1;
}

AsfSkeleton ParseAsf(const std::string& text, const std::string& file_name) {
  const Lines lines(text);
  const Reader r(file_name);
  AsfSkeleton skeleton;
  RawBone root;
  bool has_root = false;
  std::vector<RawBone> raw_bones;
  std::vector<std::pair<std::string, std::vector<std::string>>> edges;
  std::vector<size_t> edge_lines;
  std::string section;
  for (size_t i = 0; i < lines.words.size(); ++i) {
    const std::vector<std::string_view>& w = lines.words[i];
    if (w.empty()) continue;
    if (w[0][0] == ':') {
      section = ToLower(w[0]);
      if (section == ":name" && w.size() >= 2) skeleton.name = std::string(w[1]);
      if (section == ":root") {
        r.Check(!has_root, i, "two :root sections");
        has_root = true;
        root.line = i;
        ParseRoot(lines, &i, r, &skeleton, &root);
      } else if (section == ":hierarchy") {
        ParseHierarchy(lines, &i, r, &edges, &edge_lines);
      }
      continue;
    }
    const std::string key = ToLower(w[0]);
    if (section == ":units" && w.size() >= 2) {
      if (key == "length") {
        skeleton.length_unit = r.Number(w[1], i);
        r.Check(skeleton.length_unit > 0.0, i, "the length unit must be > 0");
      } else if (key == "angle") {
        const std::string unit = ToLower(w[1]);
        r.Check(unit == "deg" || unit == "rad", i, "angle units are 'deg' or 'rad'");
        skeleton.degrees = unit == "deg";
      }
    } else if (section == ":bonedata" && key == "begin") {
      raw_bones.push_back(ParseBone(lines, &i, r));
      const RawBone& b = raw_bones.back();
      r.Check(b.has_name && b.has_direction && b.has_length, b.line,
              "the bone block needs a name, a direction and a length");
    }
  }
  const size_t last = lines.words.empty() ? 0 : lines.words.size() - 1;
  r.Check(has_root, last, "no :root section");
  r.Check(!edges.empty() || raw_bones.empty(), last, "no :hierarchy section");

  // The bones in depth-first order from the root, as the hierarchy lists the children.
  std::map<std::string, size_t> by_name;  // into raw_bones
  for (size_t b = 0; b < raw_bones.size(); ++b) {
    r.Check(raw_bones[b].bone.name != "root" && by_name.emplace(raw_bones[b].bone.name, b).second,
            raw_bones[b].line, "duplicate bone name '" + raw_bones[b].bone.name + "'");
  }
  std::map<std::string, std::vector<std::string>> children;
  std::map<std::string, bool> has_parent;
  for (size_t e = 0; e < edges.size(); ++e) {
    const auto& [parent, kids] = edges[e];
    r.Check(parent == "root" || by_name.count(parent), edge_lines[e],
            "unknown bone '" + parent + "' in the hierarchy");
    for (const std::string& kid : kids) {
      r.Check(by_name.count(kid) > 0, edge_lines[e], "unknown bone '" + kid + "' in the hierarchy");
      r.Check(!has_parent[kid], edge_lines[e], "bone '" + kid + "' has two parents");
      has_parent[kid] = true;
      children[parent].push_back(kid);
    }
  }
  const double angle_scale = skeleton.degrees ? kDegToRad : 1.0;
  auto finish = [&](RawBone raw, int parent) {
    raw.bone.parent = parent;
    raw.bone.axis = FixedAxesRotation(raw.axis_angles * angle_scale, raw.axis_order);
    skeleton.bones.push_back(raw.bone);
  };
  finish(root, -1);
  std::vector<std::pair<std::string, int>> stack;  // (bone, parent index)
  auto push_children = [&](const std::string& name, int index) {
    const std::vector<std::string>& kids = children[name];
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.emplace_back(*it, index);
  };
  push_children("root", 0);
  while (!stack.empty()) {
    const auto [name, parent] = stack.back();
    stack.pop_back();
    finish(raw_bones[by_name[name]], parent);
    push_children(name, static_cast<int>(skeleton.bones.size()) - 1);
  }
  for (const RawBone& b : raw_bones) {
    r.Check(skeleton.Find(b.bone.name) >= 0, b.line,
            "bone '" + b.bone.name + "' is not connected to the root in the hierarchy");
  }
  return skeleton;
}

AsfSkeleton ReadAsf(const std::filesystem::path& path) {
  return ParseAsf(ReadFileToString(path), path.string());
}

namespace {

// Sets bone `b`'s motion rotation (and the root position) from its values on an AMC line.
void ApplyAmcValues(const AsfSkeleton& skeleton, size_t b, const std::vector<double>& values,
                    double angle_scale, Eigen::Vector3d* root_position, Eigen::Quaterniond* q) {
  const AsfBone& bone = skeleton.bones[b];
  Eigen::Vector3d angles = Eigen::Vector3d::Zero();
  bool rotates = false;
  for (size_t k = 0; k < bone.dofs.size(); ++k) {
    const int dof = static_cast<int>(bone.dofs[k]);
    if (dof < 3) {
      (*root_position)[dof] = values[k];
    } else {
      angles[dof - 3] = values[k] * angle_scale;
      rotates = true;
    }
  }
  *q = rotates ? FixedAxesRotation(angles, bone.rotation_order) : Eigen::Quaterniond::Identity();
}

}  // namespace

AmcMotion ParseAmc(const std::string& text, const AsfSkeleton& skeleton,
                   const std::string& file_name) {
  const Lines lines(text);
  const Reader r(file_name);
  CheckArgument(!skeleton.bones.empty(), "ParseAmc: the skeleton has no root");
  bool degrees = skeleton.degrees;
  AmcMotion motion;
  std::map<std::string, size_t> by_name;
  for (size_t b = 0; b < skeleton.bones.size(); ++b) by_name.emplace(skeleton.bones[b].name, b);
  std::vector<double> values;
  std::optional<long long> previous_number;
  for (size_t i = 0; i < lines.words.size(); ++i) {
    const std::vector<std::string_view>& w = lines.words[i];
    if (w.empty()) continue;
    if (w[0][0] == ':') {
      const std::string key = ToLower(w[0]);
      r.Check(motion.num_frames() == 0 || (key != ":degrees" && key != ":radians"), i,
              "angle units after the first frame");
      if (key == ":degrees") degrees = true;
      if (key == ":radians") degrees = false;
      continue;
    }
    if (w.size() == 1 && by_name.count(std::string(w[0])) == 0) {  // a frame number
      long long number = 0;
      const auto [end, error] = std::from_chars(w[0].data(), w[0].data() + w[0].size(), number);
      if (error != std::errc() || end != w[0].data() + w[0].size())
        r.Fail(i, "expected a frame number, got '" + std::string(w[0]) + "'");
      r.Check(std::abs(number) < (1LL << 30), i, "frame number out of range");
      if (previous_number && number != *previous_number + 1) {
        r.Fail(i, "frame " + std::to_string(number) + " does not follow frame " +
                      std::to_string(*previous_number));
      }
      if (!previous_number) motion.first_frame = static_cast<int>(number);
      previous_number = number;
      motion.root_positions.push_back(skeleton.root_position);
      motion.rotations.emplace_back(skeleton.bones.size(), Eigen::Quaterniond::Identity());
      continue;
    }
    r.Check(motion.num_frames() > 0, i, "bone values before the first frame number");
    const auto it = by_name.find(std::string(w[0]));
    if (it == by_name.end()) r.Fail(i, "unknown bone '" + std::string(w[0]) + "'");
    const AsfBone& bone = skeleton.bones[it->second];
    if (w.size() != bone.dofs.size() + 1) {
      r.Fail(i, "bone '" + bone.name + "' has " + std::to_string(bone.dofs.size()) +
                    " dofs, the line " + std::to_string(w.size() - 1) + " values");
    }
    values.resize(bone.dofs.size());
    for (size_t k = 0; k < values.size(); ++k) values[k] = r.Number(w[k + 1], i);
    ApplyAmcValues(skeleton, it->second, values, degrees ? kDegToRad : 1.0,
                   &motion.root_positions.back(), &motion.rotations.back()[it->second]);
  }
  // Each quaternion series in the hemisphere of its predecessor.
  for (int f = 1; f < motion.num_frames(); ++f) {
    for (size_t b = 0; b < skeleton.bones.size(); ++b) {
      Eigen::Quaterniond& q = motion.rotations[static_cast<size_t>(f)][b];
      q = InHemisphereOf(q, motion.rotations[static_cast<size_t>(f) - 1][b]);
    }
  }
  return motion;
}

AmcMotion ReadAmc(const std::filesystem::path& path, const AsfSkeleton& skeleton) {
  return ParseAmc(ReadFileToString(path), skeleton, path.string());
}

BvhMotion AsfAmcToBvh(const AsfSkeleton& skeleton, const AmcMotion& motion, double frame_time_s) {
  CheckArgument(!skeleton.bones.empty(), "AsfAmcToBvh: the skeleton has no root");
  CheckArgument(frame_time_s > 0.0, "AsfAmcToBvh: frame_time_s must be > 0");
  const size_t n = skeleton.bones.size();
  std::vector<bool> has_children(n, false);
  for (const AsfBone& bone : skeleton.bones) {
    if (bone.parent >= 0) has_children[static_cast<size_t>(bone.parent)] = true;
  }
  // BVH joints in depth-first order: the bones (already so ordered) with an End Site inserted
  // right after each leaf bone, which keeps the order depth-first.
  BvhMotion bvh;
  bvh.frame_time_s = frame_time_s;
  std::vector<int> joint_of_bone(n, -1);
  std::vector<int> bone_of_joint;
  using C = BvhChannel;
  for (size_t b = 0; b < n; ++b) {
    const AsfBone& bone = skeleton.bones[b];
    BvhJoint joint;
    joint.name = bone.name;
    if (bone.parent >= 0) {
      const AsfBone& parent = skeleton.bones[static_cast<size_t>(bone.parent)];
      joint.parent = joint_of_bone[static_cast<size_t>(bone.parent)];
      joint.offset = parent.length * parent.direction;
      joint.channels = {C::kZrotation, C::kYrotation, C::kXrotation};
    } else {
      joint.offset = skeleton.root_position;
      joint.channels = {C::kXposition, C::kYposition, C::kZposition,
                        C::kZrotation, C::kYrotation, C::kXrotation};
    }
    joint_of_bone[b] = static_cast<int>(bvh.joints.size());
    bone_of_joint.push_back(static_cast<int>(b));
    bvh.joints.push_back(joint);
    if (!has_children[b] && bone.parent >= 0) {
      BvhJoint end;
      end.name = bone.name + "_End";
      end.parent = joint_of_bone[b];
      end.offset = bone.length * bone.direction;
      end.end_site = true;
      bone_of_joint.push_back(-1);
      bvh.joints.push_back(end);
    }
  }
  bvh.rotations.resize(static_cast<size_t>(motion.num_frames()));
  bvh.translations.resize(static_cast<size_t>(motion.num_frames()));
  for (int f = 0; f < motion.num_frames(); ++f) {
    const auto& m = motion.rotations[static_cast<size_t>(f)];
    CheckArgument(m.size() == n, "AsfAmcToBvh: the motion does not match the skeleton");
    auto& rotations = bvh.rotations[static_cast<size_t>(f)];
    auto& translations = bvh.translations[static_cast<size_t>(f)];
    rotations.assign(bvh.joints.size(), Eigen::Quaterniond::Identity());
    translations.resize(bvh.joints.size());
    for (size_t j = 0; j < bvh.joints.size(); ++j) {
      translations[j] = bvh.joints[j].offset;
      const int b = bone_of_joint[j];
      if (b < 0) continue;
      const Eigen::Quaterniond& c = skeleton.bones[static_cast<size_t>(b)].axis;
      rotations[j] = (c * m[static_cast<size_t>(b)] * c.conjugate()).normalized();
      if (f > 0)
        rotations[j] = InHemisphereOf(rotations[j], bvh.rotations[static_cast<size_t>(f) - 1][j]);
    }
    translations[0] = motion.root_positions[static_cast<size_t>(f)];
  }
  return bvh;
}

}  // namespace hamilton
