#include "solve/model_alternatives.h"

#include <algorithm>
#include <string>
#include <vector>

namespace hamilton {

namespace {

void Remove(std::vector<std::string>* names, const std::vector<std::string>& gone) {
  names->erase(std::remove_if(names->begin(), names->end(),
                              [&gone](const std::string& n) {
                                return std::find(gone.begin(), gone.end(), n) != gone.end();
                              }),
               names->end());
}

void Add(std::vector<std::string>* names, const std::string& name) {
  if (std::find(names->begin(), names->end(), name) == names->end()) names->push_back(name);
}

}  // namespace

Model ModelForTrial(const Model& model, const MarkerIndex& trial) {
  Model out = model;
  for (const MarkerAlternative& a : model.alternatives) {
    if (trial.Find(a.marker) < 0) continue;
    ModelSegment& segment = out.segments[out.FindSegment(a.segment)];
    // Only when every replaced marker is absent: a trial with both keeps the full set (the point
    // is the alternative marker either way, EvaluateModel).
    const bool replaced = trial.Missing(a.replaces).size() == a.replaces.size();
    if (replaced) {
      Remove(&segment.markers, a.replaces);
      Remove(&out.markers, a.replaces);
    }
    Add(&segment.markers, a.marker);
    Add(&out.markers, a.marker);
  }
  return out;
}

}  // namespace hamilton
