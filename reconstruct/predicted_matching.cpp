#include "reconstruct/predicted_matching.h"

#include <algorithm>
#include <cmath>

namespace hamilton {

std::string PredictedMatchingOptions::Check() const {
  if (!(gate_px > 0.0)) return "predicted_matching.gate_px must be positive";
  if (min_views < 3) return "predicted_matching.min_views must be at least 3";
  if (!(max_step_m > 0.0)) return "predicted_matching.max_step_m must be positive";
  if (stretch_frames < 1) return "predicted_matching.stretch_frames must be at least 1";
  return "";
}

void PredictedMatchingSummary::Add(const PredictedMatchingSummary& other) {
  predicted_points += other.predicted_points;
  full_points += other.full_points;
  ambiguous += other.ambiguous;
  unverified += other.unverified;
}

namespace {

constexpr int kNone = -1;
constexpr int kTwo = -2;  // two centroids in a gate, or two predictions on one centroid
// What a clearance must exceed beyond the distances it is compared with (pixels): the rounding
// of the distances (about 1e-13 px at image coordinates) never decides.
constexpr double kClearanceMarginPx = 1e-6;

}  // namespace

PredictedMatcher::PredictedMatcher(const CorrespondenceOptions& correspondence,
                                   const GhostFilterOptions& ghosts,
                                   const PredictedMatchingOptions& options)
    : correspondence_(correspondence), ghosts_(ghosts), options_(options) {}

bool PredictedMatcher::Project(const Rig& rig, const RigGeometry& geometry, int c,
                               const Eigen::Vector3d& point, Eigen::Vector2d* pixel) const {
  const Eigen::Vector3d p = geometry.rotations[c] * point + geometry.translations[c];
  if (!(p.z() > correspondence_.triangulation.min_depth_m)) return false;
  ProjectPointInCamera(rig.cameras[c].intrinsics.data(), p.data(), pixel->data());
  return true;
}

void PredictedMatcher::Predict(const Rig& rig, const RigGeometry& geometry,
                               const FrameViews& frame) {
  const int n = static_cast<int>(frame.views.size());
  size_t used = 0;
  for (int m = 0; m < static_cast<int>(markers_.size()); ++m) {
    if (!markers_[m].has_velocity) continue;
    if (predictions_.size() <= used) predictions_.emplace_back();
    Prediction& prediction = predictions_[used++];
    prediction.marker = m;
    prediction.views.clear();
    prediction.rejected = false;
    prediction.pixels.assign(n, Eigen::Vector2d::Zero());
    prediction.around.assign(n, PixelIndex::Neighbourhood());
    const Eigen::Vector3d predicted = markers_[m].position + markers_[m].velocity;
    // The clearances reach the support radius beyond the gate: where the refined point's pixel
    // moved less than that, they settle the verification's lookups (NearestAtRefined).
    const double search = options_.gate_px + correspondence_.support_radius_px;
    for (int c = 0; c < n && !prediction.rejected; ++c) {
      PixelIndex::Neighbourhood& around = prediction.around[c];
      if (Project(rig, geometry, c, predicted, &prediction.pixels[c]))
        around = index_[c].Around(prediction.pixels[c], options_.gate_px, search);
      if (around.count > 1) prediction.rejected = true;
      if (around.nearest >= 0) prediction.views.emplace_back(c, around.nearest);
    }
    if (prediction.rejected) {
      ++summary_.ambiguous;
      prediction.views.clear();
    }
  }
  predictions_.resize(used);
  // Two predictions on one centroid: both are left to the full matcher.
  for (int p = 0; p < static_cast<int>(predictions_.size()); ++p)
    for (const auto& [c, k] : predictions_[p].views) {
      int& owner = owner_[c][k];
      owner = owner == kNone ? p : kTwo;
    }
  for (Prediction& prediction : predictions_) {
    if (prediction.rejected) continue;
    for (const auto& [c, k] : prediction.views)
      if (owner_[c][k] == kTwo) prediction.rejected = true;
    if (prediction.rejected) ++summary_.ambiguous;
  }
}

int PredictedMatcher::NearestAtRefined(const Prediction& prediction, const FrameViews& frame, int c,
                                       const Eigen::Vector2d& pixel, int expected) const {
  const double radius = correspondence_.support_radius_px;
  const PixelIndex::Neighbourhood& around = prediction.around[c];
  const double moved_px = (pixel - prediction.pixels[c]).norm();
  // Every centroid lies at least sqrt(clearance2) - moved_px from `pixel`, every centroid but the
  // prediction's nearest sqrt(clearance_other2) - moved_px (the triangle inequality).
  if (expected == kNone) {
    // None within the radius: every centroid is farther.
    const double beyond_px = radius + kClearanceMarginPx + moved_px;
    if (around.clearance2 > beyond_px * beyond_px) return kNone;
  } else if (expected == around.nearest) {
    // The expected centroid within the radius (Nearest's own test) and every other farther.
    const double d2 = (frame.views[c].pixels[expected] - pixel).squaredNorm();
    const double beyond_px = std::sqrt(d2) + kClearanceMarginPx + moved_px;
    if (d2 <= radius * radius && around.clearance_other2 > beyond_px * beyond_px) return expected;
  }
  return index_[c].Nearest(pixel, radius);
}

bool PredictedMatcher::Verify(const Rig& rig, const RigGeometry& geometry, const FrameViews& frame,
                              Prediction* prediction, FramePoint* point) {
  if (static_cast<int>(prediction->views.size()) < options_.min_views) return false;
  TriangulatedPoint& triangulated = triangulated_;
  // The refinement starts from the prediction (constant velocity): no linear estimate.
  const Marker& marker = markers_[prediction->marker];
  const Eigen::Vector3d predicted = marker.position + marker.velocity;
  if (!VerifyViews(rig, geometry, frame, correspondence_, &prediction->views, &point_views_,
                   &triangulated, &predicted) ||
      static_cast<int>(prediction->views.size()) < options_.min_views) {
    ++summary_.unverified;
    return false;
  }
  // The refined point's projection must find its views as the full matcher's gathering would
  // (the nearest centroid within the support radius), and no centroid in the other cameras: else
  // the full matcher, which weighs every candidate, decides. In the views' cameras the
  // triangulation's own projections of the point are the pixels a new projection would give.
  size_t v = 0;
  const std::vector<std::pair<int, int>>& views = prediction->views;
  for (int c = 0; c < static_cast<int>(frame.views.size()); ++c) {
    const bool has_view = v < views.size() && views[v].first == c;
    const int expected = has_view ? views[v].second : kNone;
    Eigen::Vector2d pixel;
    const int k = has_view
                      ? NearestAtRefined(*prediction, frame, c, triangulated.pixels[v], expected)
                  : Project(rig, geometry, c, triangulated.point_in_world, &pixel)
                      ? NearestAtRefined(*prediction, frame, c, pixel, expected)
                      : kNone;
    if (has_view) ++v;
    if (k != expected) {
      ++summary_.unverified;
      return false;
    }
  }
  point->position = triangulated.point_in_world;
  point->rms_px = triangulated.rms_px;
  point->rms_ray_distance_m = triangulated.rms_ray_distance_m;
  point->views = views;
  return true;
}

void PredictedMatcher::MatchLeftovers(const Rig& rig, const RigGeometry& geometry,
                                      const FrameViews& frame, std::vector<FramePoint>* points) {
  const int n = static_cast<int>(frame.views.size());
  leftovers_.views.resize(n);
  leftover_index_.resize(n);
  int cameras_with_leftovers = 0;
  for (int c = 0; c < n; ++c) {
    const ViewCentroids& view = frame.views[c];
    ViewCentroids& left = leftovers_.views[c];
    left.pixels.clear();
    left.normalized.clear();
    left.rays_in_world.clear();
    leftover_index_[c].clear();
    for (int k = 0; k < view.size(); ++k) {
      if (owner_[c][k] != kNone) continue;
      left.pixels.push_back(view.pixels[k]);
      left.normalized.push_back(view.normalized[k]);
      left.rays_in_world.push_back(view.rays_in_world[k]);
      leftover_index_[c].push_back(k);
    }
    if (left.size() > 0) ++cameras_with_leftovers;
  }
  if (cameras_with_leftovers < 2) return;
  for (FramePoint& point : full_matcher_.Find(rig, geometry, leftovers_, correspondence_)) {
    for (auto& [c, k] : point.views) k = leftover_index_[c][k];
    points->push_back(std::move(point));
    ++summary_.full_points;
  }
}

void PredictedMatcher::Remember(const std::vector<FramePoint>& points) {
  std::vector<Marker>& next = next_markers_;
  next.assign(points.size(), Marker());
  std::vector<char>& continued = continued_;
  continued.assign(markers_.size(), 0);
  std::vector<int>& unlinked = unlinked_;
  unlinked.clear();
  for (size_t i = 0; i < points.size(); ++i) {
    next[i].position = points[i].position;
    const auto [c, k] = points[i].views.front();
    const int p = owner_[c][k];
    if (p < 0) {
      unlinked.push_back(static_cast<int>(i));
      continue;
    }
    const Marker& before = markers_[predictions_[p].marker];
    continued[predictions_[p].marker] = 1;
    next[i].velocity = points[i].position - before.position;
    next[i].has_velocity = true;
  }
  // The full matcher's points: the nearest previous point no prediction continued, if near.
  for (int i : unlinked) {
    int best = -1;
    double best_d2 = options_.max_step_m * options_.max_step_m;
    for (size_t m = 0; m < markers_.size(); ++m) {
      if (continued[m]) continue;
      const double d2 = (markers_[m].position - points[i].position).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best = static_cast<int>(m);
      }
    }
    if (best < 0) continue;
    continued[best] = 1;
    next[i].velocity = points[i].position - markers_[best].position;
    next[i].has_velocity = true;
  }
  markers_.swap(next);  // the previous markers' buffer is the next frame's
}

std::vector<FramePoint> PredictedMatcher::Next(const Rig& rig, const RigGeometry& geometry,
                                               const FrameViews& frame, int* ghosts) {
  const int n = static_cast<int>(frame.views.size());
  index_.resize(n);
  owner_.resize(n);
  for (int c = 0; c < n; ++c) {
    index_[c].Build(frame.views[c].pixels);
    owner_[c].assign(frame.views[c].size(), kNone);
  }
  Predict(rig, geometry, frame);
  std::vector<FramePoint> points;
  points.reserve(markers_.size() + 8);  // the predictions' points and a few new ones
  std::vector<int>& kept = kept_;       // prediction of each point
  kept.clear();
  for (int p = 0; p < static_cast<int>(predictions_.size()); ++p) {
    Prediction& prediction = predictions_[p];
    if (prediction.rejected) continue;
    FramePoint point;
    if (!Verify(rig, geometry, frame, &prediction, &point)) {
      prediction.rejected = true;
      continue;
    }
    points.push_back(std::move(point));
    kept.push_back(p);
  }
  // The kept points own their centroids; a centroid two of them found goes back, with both.
  for (std::vector<int>& owners : owner_) std::fill(owners.begin(), owners.end(), kNone);
  for (int i = 0; i < static_cast<int>(points.size()); ++i)
    for (const auto& [c, k] : points[i].views) owner_[c][k] = owner_[c][k] == kNone ? i : kTwo;
  std::vector<char>& drop = drop_;
  drop.assign(points.size(), 0);
  for (int i = 0; i < static_cast<int>(points.size()); ++i)
    for (const auto& [c, k] : points[i].views) drop[i] |= owner_[c][k] == kTwo;
  for (std::vector<int>& owners : owner_) std::fill(owners.begin(), owners.end(), kNone);
  size_t out = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (drop[i]) {
      ++summary_.ambiguous;
      continue;
    }
    for (const auto& [c, k] : points[i].views) owner_[c][k] = kept[i];
    if (out != i) points[out] = std::move(points[i]);
    ++out;
  }
  points.resize(out);
  summary_.predicted_points += static_cast<long>(out);
  MatchLeftovers(rig, geometry, frame, &points);
  const int dropped = DropGhostPoints(rig, geometry, ghosts_, &points);
  if (ghosts) *ghosts = dropped;
  Remember(points);
  return points;
}

}  // namespace hamilton
