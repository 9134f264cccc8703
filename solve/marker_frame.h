#pragma once
// Marker positions of one frame looked up by name. Labels with a subject prefix ("Subject:LASI",
// as Vicon writes them) answer to the bare name; when two trajectories share a name the first
// wins. Missing samples are absent.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/trajectories.h"

namespace hamilton {

// The label without a "Subject:" prefix (the text after the last ':').
std::string_view BareMarkerLabel(std::string_view label);
// Every label without its prefix.
std::vector<std::string> BareMarkerLabels(std::vector<std::string> labels);

// Column of each bare label in a MarkerTrajectories.
class MarkerIndex {
 public:
  explicit MarkerIndex(const MarkerTrajectories& trajectories);
  // -1 when no trajectory has this name.
  int Find(std::string_view name) const;
  // The names asked for that no trajectory has.
  std::vector<std::string> Missing(const std::vector<std::string>& names) const;

 private:
  std::map<std::string, int, std::less<>> columns_;
};

// One frame's named points: the markers of a trajectory frame plus points added by the model
// (joint centres, virtual markers), all in metres.
class PointSet {
 public:
  PointSet() = default;
  PointSet(const MarkerTrajectories& trajectories, const MarkerIndex& index, int frame);

  std::optional<Eigen::Vector3d> Find(std::string_view name) const;
  bool Has(std::string_view name) const { return Find(name).has_value(); }
  // Throws std::out_of_range naming the point when it is absent.
  Eigen::Vector3d At(std::string_view name) const;
  void Set(const std::string& name, const Eigen::Vector3d& point) { added_[name] = point; }
  const std::map<std::string, Eigen::Vector3d, std::less<>>& added() const { return added_; }

 private:
  const MarkerTrajectories* trajectories_ = nullptr;
  const MarkerIndex* index_ = nullptr;
  int frame_ = 0;
  std::map<std::string, Eigen::Vector3d, std::less<>> added_;
};

}  // namespace hamilton
