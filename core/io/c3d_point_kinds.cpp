#include "core/io/c3d_point_kinds.h"

#include <array>
#include <map>
#include <set>
#include <utility>

namespace hamilton {

namespace {

struct TypeGroup {
  const char* parameter;  // POINT:<parameter> lists the labels of this kind
  C3dPointKind kind;
};

constexpr std::array<TypeGroup, 6> kTypeGroups{{{"ANGLES", C3dPointKind::kAngle},
                                                {"FORCES", C3dPointKind::kForce},
                                                {"MOMENTS", C3dPointKind::kMoment},
                                                {"POWERS", C3dPointKind::kPower},
                                                {"SCALARS", C3dPointKind::kScalar},
                                                {"REACTIONS", C3dPointKind::kReaction}}};

// The kind of a POINT:TYPE_GROUPS entry such as "ANGLES" (its pairs are plural, singular).
bool KindOfTypeGroup(const std::string& name, C3dPointKind* kind) {
  for (const TypeGroup& group : kTypeGroups)
    if (name == group.parameter) {
      *kind = group.kind;
      return true;
    }
  return false;
}

// The (parameter, kind) pairs to read: POINT:TYPE_GROUPS' plural entries when the file has them,
// else the six of Plug-in Gait's convention.
std::vector<std::pair<std::string, C3dPointKind>> TypeParameters(const C3dFile& file) {
  std::vector<std::pair<std::string, C3dPointKind>> out;
  if (file.Find("POINT", "TYPE_GROUPS") != nullptr) {
    for (const std::string& name : file.StringsWithContinuations("POINT", "TYPE_GROUPS")) {
      C3dPointKind kind;
      if (KindOfTypeGroup(name, &kind)) out.emplace_back(name, kind);
    }
  }
  if (out.empty())
    for (const TypeGroup& group : kTypeGroups) out.emplace_back(group.parameter, group.kind);
  return out;
}

bool IsCentreOfMass(const std::string& label) {
  return label.rfind("CentreOfMass", 0) == 0 || label.rfind("CenterOfMass", 0) == 0;
}

// Prefixes p for which pO, pA, pL and pP are all labels: Plug-in Gait's segment frames.
std::set<std::string> SegmentFramePrefixes(const std::vector<std::string>& labels) {
  const std::set<std::string> all(labels.begin(), labels.end());
  std::set<std::string> prefixes;
  for (const std::string& label : labels) {
    if (label.size() < 2 || label.back() != 'O') continue;
    const std::string prefix = label.substr(0, label.size() - 1);
    if (all.count(prefix + "A") && all.count(prefix + "L") && all.count(prefix + "P"))
      prefixes.insert(prefix);
  }
  return prefixes;
}

}  // namespace

const char* C3dPointKindName(C3dPointKind kind) {
  switch (kind) {
    case C3dPointKind::kMarker:
      return "markers";
    case C3dPointKind::kAngle:
      return "angles";
    case C3dPointKind::kForce:
      return "forces";
    case C3dPointKind::kMoment:
      return "moments";
    case C3dPointKind::kPower:
      return "powers";
    case C3dPointKind::kScalar:
      return "scalars";
    case C3dPointKind::kReaction:
      return "reactions";
    case C3dPointKind::kSegmentFrame:
      return "segment-frame points";
    case C3dPointKind::kCentreOfMass:
      return "centre of mass";
  }
  return "points";
}

std::string WithoutSubjectPrefix(const std::string& label) {
  const size_t colon = label.rfind(':');
  return colon == std::string::npos ? label : label.substr(colon + 1);
}

std::vector<C3dPointKind> ClassifyC3dPoints(const C3dFile& file) {
  std::vector<std::string> labels = file.PointLabels();
  for (std::string& label : labels) label = WithoutSubjectPrefix(label);
  std::map<std::string, C3dPointKind> listed;  // label -> kind, from POINT:ANGLES, ...
  for (const auto& [parameter, kind] : TypeParameters(file))
    for (const std::string& name : file.StringsWithContinuations("POINT", parameter))
      listed.emplace(WithoutSubjectPrefix(name), kind);
  const std::set<std::string> frames = SegmentFramePrefixes(labels);
  std::vector<C3dPointKind> kinds(labels.size(), C3dPointKind::kMarker);
  for (size_t i = 0; i < labels.size(); ++i) {
    const std::string& label = labels[i];
    if (const auto it = listed.find(label); it != listed.end()) {
      kinds[i] = it->second;
    } else if (IsCentreOfMass(label)) {
      kinds[i] = C3dPointKind::kCentreOfMass;
    } else if (label.size() >= 2 && frames.count(label.substr(0, label.size() - 1)) &&
               std::string("OALP").find(label.back()) != std::string::npos) {
      kinds[i] = C3dPointKind::kSegmentFrame;
    }
  }
  return kinds;
}

std::vector<int> C3dMarkerIndices(const C3dFile& file) {
  const std::vector<C3dPointKind> kinds = ClassifyC3dPoints(file);
  std::vector<int> markers;
  for (size_t i = 0; i < kinds.size(); ++i)
    if (kinds[i] == C3dPointKind::kMarker) markers.push_back(static_cast<int>(i));
  return markers;
}

}  // namespace hamilton
