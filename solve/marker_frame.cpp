#include "solve/marker_frame.h"

#include <stdexcept>

namespace hamilton {

std::string_view BareMarkerLabel(std::string_view label) {
  const size_t colon = label.rfind(':');
  return colon == std::string_view::npos ? label : label.substr(colon + 1);
}

std::vector<std::string> BareMarkerLabels(std::vector<std::string> labels) {
  for (std::string& label : labels) label = std::string(BareMarkerLabel(label));
  return labels;
}

MarkerIndex::MarkerIndex(const MarkerTrajectories& trajectories) {
  for (int m = 0; m < trajectories.num_markers(); ++m)
    columns_.emplace(std::string(BareMarkerLabel(trajectories.labels[m])), m);
}

int MarkerIndex::Find(std::string_view name) const {
  const auto it = columns_.find(name);
  return it == columns_.end() ? -1 : it->second;
}

std::vector<std::string> MarkerIndex::Missing(const std::vector<std::string>& names) const {
  std::vector<std::string> missing;
  for (const std::string& name : names)
    if (Find(name) < 0) missing.push_back(name);
  return missing;
}

PointSet::PointSet(const MarkerTrajectories& trajectories, const MarkerIndex& index, int frame)
    : trajectories_(&trajectories), index_(&index), frame_(frame) {}

std::optional<Eigen::Vector3d> PointSet::Find(std::string_view name) const {
  if (const auto it = added_.find(name); it != added_.end()) return it->second;
  if (!index_) return std::nullopt;
  const int m = index_->Find(name);
  if (m < 0 || !trajectories_->Valid(frame_, m)) return std::nullopt;
  return trajectories_->At(frame_, m);
}

Eigen::Vector3d PointSet::At(std::string_view name) const {
  const std::optional<Eigen::Vector3d> p = Find(name);
  if (!p) throw std::out_of_range("point " + std::string(name) + " is missing");
  return *p;
}

}  // namespace hamilton
