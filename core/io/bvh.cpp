#include "core/io/bvh.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/bvh_internal.h"
#include "core/io/text_lines.h"
#include "core/rotation/conversions.h"
#include "core/rotation/euler.h"

namespace hamilton {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Deeper hierarchies are rejected (a human skeleton has ~30 levels at most); keeps the parser and
// the writer safe from pathological files.
constexpr int kMaxDepth = 512;

struct Token {
  std::string_view text;
  size_t line;  // 1-based
};

// Splits `text` into lines (LF or CRLF) and whitespace-separated tokens.
struct Lexer {
  std::vector<std::string_view> lines;
  explicit Lexer(std::string_view text) : lines(SplitLines(text)) {}
};

std::optional<double> ParseDouble(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (error != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::optional<long long> ParseInteger(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  long long value = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || error != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return value;
}

std::string Place(size_t line) { return "line " + std::to_string(line); }

// Throws the InputError for `line`: the motion checks call it on failure so that they build their
// messages only then (they run for every frame and value).
[[noreturn]] void FailLine(const std::string& file, size_t line, const std::string& what) {
  throw InputError(file, Place(line), what);
}

// A channel name, case-insensitively (the names BvhChannelName gives).
std::optional<BvhChannel> ParseChannel(std::string_view s) {
  const std::string lower = ToLower(s);
  for (BvhChannel channel :
       {BvhChannel::kXposition, BvhChannel::kYposition, BvhChannel::kZposition,
        BvhChannel::kXrotation, BvhChannel::kYrotation, BvhChannel::kZrotation})
    if (lower == ToLower(BvhChannelName(channel))) return channel;
  return std::nullopt;
}

}  // namespace

const char* BvhChannelName(BvhChannel c) {
  switch (c) {
    case BvhChannel::kXposition:
      return "Xposition";
    case BvhChannel::kYposition:
      return "Yposition";
    case BvhChannel::kZposition:
      return "Zposition";
    case BvhChannel::kXrotation:
      return "Xrotation";
    case BvhChannel::kYrotation:
      return "Yrotation";
    case BvhChannel::kZrotation:
      return "Zrotation";
  }
  return "?";
}

namespace {

bool IsRotation(BvhChannel c) {
  return c == BvhChannel::kXrotation || c == BvhChannel::kYrotation || c == BvhChannel::kZrotation;
}
int Axis(BvhChannel c) { return static_cast<int>(c) % 3; }

// The axes of a joint's rotation channels, in the listed order.
std::vector<int> RotationAxes(const std::vector<BvhChannel>& channels) {
  std::vector<int> axes;
  for (BvhChannel c : channels)
    if (IsRotation(c)) axes.push_back(Axis(c));
  return axes;
}

// Empty when `channels` is a valid channel list, else what is wrong with it: positions at most once
// each, at most three rotations with no axis repeated next to itself ("ZXZ" is fine, "ZZX" is not).
std::string ChannelProblem(const std::vector<BvhChannel>& channels) {
  bool position_seen[3] = {false, false, false};
  for (BvhChannel c : channels) {
    if (IsRotation(c)) continue;
    if (position_seen[Axis(c)]) return std::string("repeats ") + BvhChannelName(c);
    position_seen[Axis(c)] = true;
  }
  const std::vector<int> axes = RotationAxes(channels);
  if (axes.size() > 3) return "has more than three rotation channels";
  for (size_t i = 1; i < axes.size(); ++i) {
    if (axes[i] == axes[i - 1]) return "repeats a rotation axis twice in a row";
  }
  return "";
}

// Parses the HIERARCHY section into `motion->joints`; returns the index of the MOTION line.
class HierarchyParser {
 public:
  HierarchyParser(const Lexer& lexer, const std::string& file) : lexer_(lexer), file_(file) {}

  size_t Parse(BvhMotion* motion) {
    motion_ = motion;
    size_t line = 0;
    while (line < lexer_.lines.size() && SplitWords(lexer_.lines[line]).empty()) ++line;
    CheckInput(line < lexer_.lines.size() && SplitWords(lexer_.lines[line]).front() == "HIERARCHY",
               file_, Place(line + 1), "expected HIERARCHY at the start of a BVH file");
    for (++line; line < lexer_.lines.size(); ++line) {
      const std::vector<std::string_view> tokens = SplitWords(lexer_.lines[line]);
      place_ = Place(line + 1);
      for (size_t t = 0; t < tokens.size();) {
        if (tokens[t] == "MOTION") {
          Check(open_.empty() && !expect_brace_, "MOTION before the hierarchy is closed");
          Check(!motion->joints.empty(), "the hierarchy has no ROOT");
          Check(t + 1 == tokens.size(), "unexpected text after MOTION");
          return line;
        }
        t = ParseToken(tokens, t);
      }
    }
    throw InputError(file_, Place(lexer_.lines.size()),
                     motion->joints.empty()            ? "the hierarchy has no ROOT"
                     : open_.empty() && !expect_brace_ ? "no MOTION section"
                                                       : "the hierarchy is truncated");
  }

 private:
  void Check(bool condition, const std::string& what) const {
    CheckInput(condition, file_, place_, what);
  }

  // Consumes the statement starting at tokens[t]; returns the index of the next token.
  size_t ParseToken(const std::vector<std::string_view>& tokens, size_t t) {
    const std::string_view word = tokens[t];
    if (expect_brace_) {
      Check(word == "{", "expected '{' after '" + motion_->joints.back().name + "'");
      expect_brace_ = false;
      return t + 1;
    }
    if (word == "ROOT" || word == "JOINT") {
      Check((word == "ROOT") == open_.empty(),
            word == "ROOT" ? "ROOT inside another joint" : "JOINT outside any ROOT");
      size_t end = t + 1;
      std::string name;
      while (end < tokens.size() && tokens[end] != "{") {
        Check(tokens[end] != "}", "unexpected '}' in the name of a " + std::string(word));
        if (!name.empty()) name += ' ';
        name.append(tokens[end++]);
      }
      Check(!name.empty(), std::string(word) + " without a name");
      OpenJoint(name, false);
      return end;
    }
    if (word == "End") {
      Check(!open_.empty(), "End Site outside any joint");
      Check(t + 1 < tokens.size() && tokens[t + 1] == "Site", "expected 'End Site'");
      OpenJoint(motion_->joints[static_cast<size_t>(open_.back())].name + "_End", true);
      return t + 2;
    }
    Check(!open_.empty(), "unexpected '" + std::string(word) + "' outside any joint");
    const size_t index = static_cast<size_t>(open_.back());
    BvhJoint& joint = motion_->joints[index];
    if (word == "}") {
      Check(has_offset_[index], "joint '" + joint.name + "' has no OFFSET");
      open_.pop_back();
      return t + 1;
    }
    if (word == "OFFSET") return ParseOffset(tokens, t, index);
    if (word == "CHANNELS") return ParseChannels(tokens, t, index);
    throw InputError(file_, place_,
                     "unexpected '" + std::string(word) + "' in joint '" + joint.name + "'");
  }

  void OpenJoint(const std::string& name, bool end_site) {
    Check(static_cast<int>(open_.size()) < kMaxDepth,
          "the hierarchy is nested deeper than " + std::to_string(kMaxDepth) + " levels");
    if (!open_.empty()) {
      Check(!motion_->joints[static_cast<size_t>(open_.back())].end_site,
            "an End Site cannot have children");
    }
    BvhJoint joint;
    joint.name = name;
    joint.parent = open_.empty() ? -1 : open_.back();
    joint.end_site = end_site;
    open_.push_back(static_cast<int>(motion_->joints.size()));
    motion_->joints.push_back(std::move(joint));
    has_offset_.push_back(false);
    has_channels_.push_back(false);
    expect_brace_ = true;
  }

  size_t ParseOffset(const std::vector<std::string_view>& tokens, size_t t, size_t index) {
    BvhJoint& joint = motion_->joints[index];
    Check(!has_offset_[index], "joint '" + joint.name + "' has two OFFSETs");
    Check(t + 3 < tokens.size(), "OFFSET needs three numbers on its line");
    for (int axis = 0; axis < 3; ++axis) {
      const std::string_view s = tokens[t + 1 + static_cast<size_t>(axis)];
      const std::optional<double> value = ParseDouble(s);
      Check(value.has_value(), "bad OFFSET number '" + std::string(s) + "'");
      joint.offset[axis] = *value;
    }
    has_offset_[index] = true;
    return t + 4;
  }

  size_t ParseChannels(const std::vector<std::string_view>& tokens, size_t t, size_t index) {
    BvhJoint& joint = motion_->joints[index];
    Check(!joint.end_site, "an End Site has no CHANNELS");
    Check(!has_channels_[index], "joint '" + joint.name + "' has two CHANNELS lines");
    Check(t + 1 < tokens.size(), "CHANNELS needs a count");
    const std::optional<long long> count = ParseInteger(tokens[t + 1]);
    Check(count && *count >= 0 && *count <= 6,
          "bad channel count '" + std::string(tokens[t + 1]) + "' (0 to 6)");
    const size_t listed = tokens.size() - t - 2;
    Check(listed == static_cast<size_t>(*count),
          "CHANNELS " + std::to_string(*count) + " lists " + std::to_string(listed) + " channels");
    for (size_t c = 0; c < listed; ++c) {
      const std::optional<BvhChannel> channel = ParseChannel(tokens[t + 2 + c]);
      Check(channel.has_value(), "unknown channel '" + std::string(tokens[t + 2 + c]) + "'");
      joint.channels.push_back(*channel);
    }
    const std::string problem = ChannelProblem(joint.channels);
    Check(problem.empty(), "the channel list of '" + joint.name + "' " + problem);
    has_channels_[index] = true;
    return tokens.size();
  }

  const Lexer& lexer_;
  const std::string& file_;
  BvhMotion* motion_ = nullptr;
  std::string place_;
  std::vector<int> open_;  // the joints whose '}' has not been read yet
  bool expect_brace_ = false;
  std::vector<bool> has_offset_;
  std::vector<bool> has_channels_;
};

// The sequence used to write (and read) a joint's rotation channels: its rotation axes in the
// listed order, completed with the missing axes when it has fewer than three (their angles are 0).
EulerSequence ChannelSequence(const std::vector<int>& axes) {
  EulerSequence seq{{0, 1, 2}, true};
  if (axes.size() == 3) {
    seq.axes = {axes[0], axes[1], axes[2]};
  } else if (axes.size() == 2) {
    seq.axes = {axes[0], axes[1], 3 - axes[0] - axes[1]};
  } else if (axes.size() == 1) {
    seq.axes = {axes[0], (axes[0] + 1) % 3, (axes[0] + 2) % 3};
  }
  return seq;
}

// Sets the local rotation and translation of every joint from one frame's channel values.
void ApplyFrame(const std::vector<BvhJoint>& joints, const std::vector<double>& values,
                std::vector<Eigen::Quaterniond>* rotations,
                std::vector<Eigen::Vector3d>* translations) {
  size_t v = 0;
  rotations->assign(joints.size(), Eigen::Quaterniond::Identity());
  translations->resize(joints.size());
  for (size_t j = 0; j < joints.size(); ++j) {
    Eigen::Vector3d translation = joints[j].offset;
    Eigen::Vector3d angles = Eigen::Vector3d::Zero();
    int rotation_count = 0;
    for (BvhChannel c : joints[j].channels) {
      const double value = values[v++];
      if (IsRotation(c)) {
        angles[rotation_count++] = value * kDegToRad;
      } else {
        translation[Axis(c)] = value;
      }
    }
    (*translations)[j] = translation;
    if (rotation_count > 0) {
      const EulerSequence seq = ChannelSequence(RotationAxes(joints[j].channels));
      (*rotations)[j] = QuaternionFromEuler(angles, seq).normalized();
    }
  }
}

// Parses the MOTION section that follows line index `motion_line`.
void ParseMotion(const Lexer& lexer, size_t motion_line, const std::string& file,
                 BvhMotion* motion) {
  size_t line = motion_line + 1;
  // "Frames: N" and "Frame Time: t", each on its own line.
  auto header_value = [&](std::string_view key) {
    while (line < lexer.lines.size() && SplitWords(lexer.lines[line]).empty()) ++line;
    CheckInput(line < lexer.lines.size(), file, Place(lexer.lines.size()),
               "the file ends before '" + std::string(key) + "'");
    const std::string_view text = lexer.lines[line];
    const size_t colon = text.find(':');
    std::string label;
    for (std::string_view token : SplitWords(text.substr(0, colon))) {
      if (!label.empty()) label += ' ';
      label.append(token);
    }
    CheckInput(colon != std::string_view::npos && label == key, file, Place(line + 1),
               "expected '" + std::string(key) + ": ...'");
    const std::vector<std::string_view> rest = SplitWords(text.substr(colon + 1));
    CheckInput(rest.size() == 1, file, Place(line + 1),
               "expected one value after '" + std::string(key) + ":'");
    ++line;
    return rest.front();
  };
  const std::string_view frames_text = header_value("Frames");
  const std::optional<long long> frames = ParseInteger(frames_text);
  CheckInput(frames && *frames >= 0 && *frames < (1LL << 31), file, Place(line),
             "bad frame count '" + std::string(frames_text) + "'");
  const std::string_view time_text = header_value("Frame Time");
  const std::optional<double> frame_time = ParseDouble(time_text);
  CheckInput(frame_time && *frame_time > 0.0, file, Place(line),
             "bad Frame Time '" + std::string(time_text) + "' (seconds, > 0)");
  motion->frame_time_s = *frame_time;

  size_t channel_count = 0;
  for (const BvhJoint& joint : motion->joints) channel_count += joint.channels.size();
  std::vector<double> values(channel_count);
  for (; line < lexer.lines.size(); ++line) {
    const std::vector<std::string_view> tokens = SplitWords(lexer.lines[line]);
    if (tokens.empty()) continue;
    if (motion->num_frames() >= *frames)
      FailLine(file, line + 1, "more frame lines than 'Frames: " + std::to_string(*frames) + "'");
    if (tokens.size() != channel_count) {
      FailLine(file, line + 1,
               "frame " + std::to_string(motion->num_frames()) + " has " +
                   std::to_string(tokens.size()) + " values, the hierarchy declares " +
                   std::to_string(channel_count) + " channels");
    }
    for (size_t i = 0; i < tokens.size(); ++i) {
      const std::optional<double> value = ParseDouble(tokens[i]);
      if (!value) {
        FailLine(file, line + 1,
                 "bad number '" + std::string(tokens[i]) + "' (value " + std::to_string(i + 1) +
                     " of frame " + std::to_string(motion->num_frames()) + ")");
      }
      values[i] = *value;
    }
    motion->rotations.emplace_back();
    motion->translations.emplace_back();
    ApplyFrame(motion->joints, values, &motion->rotations.back(), &motion->translations.back());
    // Keep each quaternion in the hemisphere of its predecessor.
    if (motion->num_frames() > 1) {
      const auto& previous = motion->rotations[motion->rotations.size() - 2];
      auto& current = motion->rotations.back();
      for (size_t j = 0; j < current.size(); ++j)
        current[j] = InHemisphereOf(current[j], previous[j]);
    }
  }
  CheckInput(motion->num_frames() == *frames, file, Place(lexer.lines.size()),
             "the file ends after " + std::to_string(motion->num_frames()) + " of " +
                 std::to_string(*frames) + " frames");
}

// ---------------------------------------------------------------------------------------------
// Writing

std::string FormatFixed(double value, int precision) {
  char buffer[512];
  const auto result =
      std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::fixed, precision);
  if (result.ec != std::errc()) {
    const auto shortest = std::to_chars(buffer, buffer + sizeof(buffer), value);
    return std::string(buffer, shortest.ptr);
  }
  return std::string(buffer, result.ptr);
}

}  // namespace

namespace bvh_internal {

void CheckWritable(const BvhMotion& motion, int precision) {
  CheckArgument(precision >= 0 && precision <= 17, "WriteBvh: precision must be in [0, 17]");
  CheckArgument(!motion.joints.empty(), "WriteBvh: the motion has no joints");
  CheckArgument(std::isfinite(motion.frame_time_s) && motion.frame_time_s > 0.0,
                "WriteBvh: frame_time_s must be > 0");
  for (size_t j = 0; j < motion.joints.size(); ++j) {
    const BvhJoint& joint = motion.joints[j];
    CheckArgument(joint.parent >= -1 && joint.parent < static_cast<int>(j),
                  "WriteBvh: joint '" + joint.name + "' must come after its parent");
    CheckArgument(joint.parent >= 0 || !joint.end_site, "WriteBvh: an End Site cannot be a root");
    CheckArgument(joint.parent < 0 || !motion.joints[static_cast<size_t>(joint.parent)].end_site,
                  "WriteBvh: an End Site cannot have children");
    CheckArgument(!joint.end_site || joint.channels.empty(),
                  "WriteBvh: an End Site has no channels");
    CheckArgument(joint.channels.size() <= 6 && ChannelProblem(joint.channels).empty(),
                  "WriteBvh: bad channel list for '" + joint.name + "'");
    CheckArgument(joint.offset.allFinite(), "WriteBvh: non-finite OFFSET");
    // The reader must read the name back: one line, not blank, no '{' or '}' standing alone
    // (runs of whitespace inside come back as single spaces).
    const std::vector<std::string_view> words = SplitWords(joint.name);
    bool plain = !words.empty() && joint.name.find_first_of("\r\n") == std::string::npos;
    for (std::string_view word : words) plain = plain && word != "{" && word != "}";
    CheckArgument(joint.end_site || plain,
                  "WriteBvh: joint name '" + joint.name +
                      "' must be one line, not blank, without '{' or '}' standing alone");
  }
  CheckArgument(motion.translations.size() == motion.rotations.size(),
                "WriteBvh: rotations and translations must have one entry per frame");
  for (int f = 0; f < motion.num_frames(); ++f) {
    CheckArgument(motion.rotations[static_cast<size_t>(f)].size() == motion.joints.size() &&
                      motion.translations[static_cast<size_t>(f)].size() == motion.joints.size(),
                  "WriteBvh: frame " + std::to_string(f) + " must have one entry per joint");
  }
}

// Joints in depth-first order (children in index order) with their depth.
std::vector<std::pair<int, int>> DepthFirst(const std::vector<BvhJoint>& joints) {
  std::vector<std::vector<int>> children(joints.size());
  std::vector<int> roots;
  for (size_t j = 0; j < joints.size(); ++j) {
    (joints[j].parent < 0 ? roots : children[static_cast<size_t>(joints[j].parent)])
        .push_back(static_cast<int>(j));
  }
  std::vector<std::pair<int, int>> order;
  std::vector<std::pair<int, int>> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, 0);
  while (!stack.empty()) {
    const auto [joint, depth] = stack.back();
    stack.pop_back();
    order.emplace_back(joint, depth);
    const std::vector<int>& kids = children[static_cast<size_t>(joint)];
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.emplace_back(*it, depth + 1);
  }
  return order;
}

void WriteHierarchy(const BvhMotion& motion, const std::vector<std::pair<int, int>>& order,
                    int precision, std::ostream& out) {
  out << "HIERARCHY\n";
  int open = 0;  // braces open
  auto close_to = [&](int depth) {
    while (open > depth) {
      --open;
      out << std::string(static_cast<size_t>(open), '\t') << "}\n";
    }
  };
  for (const auto& [index, depth] : order) {
    close_to(depth);
    const BvhJoint& joint = motion.joints[static_cast<size_t>(index)];
    const std::string indent(static_cast<size_t>(depth), '\t');
    if (joint.end_site) {
      out << indent << "End Site\n";
    } else {
      out << indent << (joint.parent < 0 ? "ROOT " : "JOINT ") << joint.name << "\n";
    }
    out << indent << "{\n" << indent << "\tOFFSET";
    for (int axis = 0; axis < 3; ++axis) out << " " << FormatFixed(joint.offset[axis], precision);
    out << "\n";
    if (!joint.end_site) {
      out << indent << "\tCHANNELS " << joint.channels.size();
      for (BvhChannel c : joint.channels) out << " " << BvhChannelName(c);
      out << "\n";
    }
    open = depth + 1;
  }
  close_to(0);
}

std::string MotionHeader(long long num_frames, double frame_time_s) {
  char buffer[64];
  const auto time = std::to_chars(buffer, buffer + sizeof(buffer), frame_time_s);
  return "MOTION\nFrames: " + std::to_string(num_frames) +
         "\nFrame Time: " + std::string(buffer, time.ptr) + "\n";
}

void AppendFrameLine(const BvhMotion& motion, const std::vector<std::pair<int, int>>& order,
                     int frame, bool first, int precision, std::vector<Eigen::Vector3d>& previous,
                     std::string& line) {
  const size_t f = static_cast<size_t>(frame);
  const size_t start = line.size();
  for (const auto& entry : order) {
    const size_t j = static_cast<size_t>(entry.first);
    const BvhJoint& joint = motion.joints[j];
    if (joint.channels.empty()) continue;
    const std::vector<int> axes = RotationAxes(joint.channels);
    Eigen::Vector3d angles = Eigen::Vector3d::Zero();
    if (!axes.empty()) {
      const EulerSequence seq = ChannelSequence(axes);
      const Eigen::Quaterniond& q = motion.rotations[f][j];
      angles = first ? EulerFromQuaternion(q, seq) : EulerFromQuaternionNear(q, seq, previous[j]);
      previous[j] = angles;
    }
    const Eigen::Vector3d& translation = motion.translations[f][j];
    int rotation_count = 0;
    for (BvhChannel c : joint.channels) {
      const double value =
          IsRotation(c) ? angles[rotation_count++] / kDegToRad : translation[Axis(c)];
      if (line.size() > start) line += ' ';
      line += FormatFixed(value, precision);
    }
  }
  line += '\n';
}

}  // namespace bvh_internal

BvhMotion ParseBvh(const std::string& text, const std::string& file_name) {
  const Lexer lexer(text);
  BvhMotion motion;
  HierarchyParser parser(lexer, file_name);
  const size_t motion_line = parser.Parse(&motion);
  ParseMotion(lexer, motion_line, file_name, &motion);
  return motion;
}

BvhMotion ReadBvh(const std::filesystem::path& path) {
  return ParseBvh(ReadFileToString(path), path.string());
}

std::string FormatBvh(const BvhMotion& motion, int precision) {
  using namespace bvh_internal;
  CheckWritable(motion, precision);
  const std::vector<std::pair<int, int>> order = DepthFirst(motion.joints);
  std::ostringstream out;
  WriteHierarchy(motion, order, precision, out);
  out << MotionHeader(motion.num_frames(), motion.frame_time_s);
  std::vector<Eigen::Vector3d> previous(motion.joints.size());
  std::string line;
  for (int f = 0; f < motion.num_frames(); ++f) {
    line.clear();
    AppendFrameLine(motion, order, f, f == 0, precision, previous, line);
    out << line;
  }
  return out.str();
}

void WriteBvh(const std::filesystem::path& path, const BvhMotion& motion, int precision) {
  const std::string text = FormatBvh(motion, precision);
  WriteFileAtomically(path, [&](std::ostream& stream) { stream << text; });
}

std::vector<Eigen::Vector3d> BvhJointPositions(const BvhMotion& motion, int frame) {
  CheckArgument(frame >= 0 && frame < motion.num_frames(), "BvhJointPositions: bad frame");
  const auto& rotations = motion.rotations[static_cast<size_t>(frame)];
  const auto& translations = motion.translations[static_cast<size_t>(frame)];
  CheckArgument(
      rotations.size() == motion.joints.size() && translations.size() == motion.joints.size(),
      "BvhJointPositions: the frame must have one entry per joint");
  std::vector<Eigen::Quaterniond> world_rotations(motion.joints.size());
  std::vector<Eigen::Vector3d> positions(motion.joints.size());
  for (size_t j = 0; j < motion.joints.size(); ++j) {
    const int parent = motion.joints[j].parent;
    CheckArgument(parent < static_cast<int>(j), "BvhJointPositions: parents must come first");
    if (parent < 0) {
      world_rotations[j] = rotations[j];
      positions[j] = translations[j];
    } else {
      const size_t p = static_cast<size_t>(parent);
      world_rotations[j] = world_rotations[p] * rotations[j];
      positions[j] = positions[p] + world_rotations[p] * translations[j];
    }
  }
  return positions;
}

void ScaleBvh(BvhMotion* motion, double factor) {
  CheckArgument(std::isfinite(factor) && factor > 0.0, "ScaleBvh: factor must be > 0");
  for (BvhJoint& joint : motion->joints) joint.offset *= factor;
  for (auto& frame : motion->translations)
    for (Eigen::Vector3d& t : frame) t *= factor;
}

void BvhYUpToZUp(BvhMotion* motion) {
  const Eigen::Quaterniond r(Eigen::AngleAxisd(std::numbers::pi / 2.0, Eigen::Vector3d::UnitX()));
  const Eigen::Matrix3d m = r.toRotationMatrix();
  // Channel axes follow the basis: Y -> Z, Z -> (-)Y; the sign is carried by the quaternion.
  auto rename = [](BvhChannel c) {
    const int axis = Axis(c);
    const int renamed = axis == 1 ? 2 : axis == 2 ? 1 : 0;
    return static_cast<BvhChannel>(static_cast<int>(c) - axis + renamed);
  };
  for (BvhJoint& joint : motion->joints) {
    joint.offset = m * joint.offset;
    for (BvhChannel& c : joint.channels) c = rename(c);
  }
  for (auto& frame : motion->translations)
    for (Eigen::Vector3d& t : frame) t = m * t;
  for (auto& frame : motion->rotations)
    for (Eigen::Quaterniond& q : frame) q = (r * q * r.conjugate()).normalized();
}

}  // namespace hamilton
