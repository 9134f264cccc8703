// The whole-model checks of a model file (solve/model_reader.h): names, references, the segment
// tree and the evaluation order of points and segments.
#include <algorithm>
#include <map>
#include <set>

#include "core/error.h"
#include "solve/model_reader.h"

namespace hamilton {

namespace {

std::string Where(const char* kind, const std::string& name, int line) {
  return std::string(kind) + " " + name + (line > 0 ? " (line " + std::to_string(line) + ")" : "");
}

// A node of the dependency graph: a point (index >= 0) or a segment (-1 - index).
struct Graph {
  const Model& model;
  std::vector<std::vector<int>> point_deps, segment_deps;

  std::string Place(int node) const {
    return node >= 0 ? Where("[[point]]", model.points[node].name, model.points[node].line)
                     : Where("[[segment]]", model.segments[-1 - node].name,
                             model.segments[-1 - node].line);
  }
  const std::vector<int>& Deps(int node) const {
    return node >= 0 ? point_deps[node] : segment_deps[-1 - node];
  }
  [[noreturn]] void Fail(int node, const std::string& what) const {
    throw InputError(model.file, Place(node), what);
  }
  // A reference to a marker (no node), a point or, with `segment`, a segment.
  void Use(int node, const std::string& name, bool segment, std::vector<int>* deps) const {
    if (segment) {
      const int s = model.FindSegment(name);
      if (s < 0) Fail(node, "unknown segment '" + name + "'");
      deps->push_back(-1 - s);
      return;
    }
    if (const int p = model.FindPoint(name); p >= 0) {
      deps->push_back(p);
      return;
    }
    if (!model.HasMarker(name))
      Fail(node, "unknown marker or point '" + name + "' (markers are listed by the segments)");
  }
};

// A point's inputs and segment; a score point's child segment and markers, and its fallback's.
void UsePoint(const Graph& g, int node, const ModelPoint& p, std::vector<int>* deps) {
  for (const std::string& in : p.inputs) g.Use(node, in, false, deps);
  if (!p.segment.empty()) g.Use(node, p.segment, true, deps);
  if (p.method != PointMethod::kScore) return;
  std::vector<int> unused;  // the child's frame is not an input of the point
  g.Use(node, p.child, true, &unused);
  if (g.model.segments[g.model.FindSegment(p.child)].parent != p.segment)
    g.Fail(node, "score: child '" + p.child + "' is not a child of parent '" + p.segment + "'");
  for (const ModelPoint& f : p.fallback) UsePoint(g, node, f, deps);
}

Graph BuildGraph(const Model& model) {
  Graph g{model, std::vector<std::vector<int>>(model.points.size()),
          std::vector<std::vector<int>>(model.segments.size())};
  for (size_t i = 0; i < model.points.size(); ++i) {
    const ModelPoint& p = model.points[i];
    const int node = static_cast<int>(i);
    UsePoint(g, node, p, &g.point_deps[i]);
  }
  for (size_t i = 0; i < model.segments.size(); ++i) {
    const ModelFrame& f = model.segments[i].frame;
    const int node = -1 - static_cast<int>(i);
    std::vector<int>* deps = &g.segment_deps[i];
    for (const std::string& p : f.points) g.Use(node, p, false, deps);
    if (!f.origin.empty()) g.Use(node, f.origin, false, deps);
    if (!f.along.empty()) g.Use(node, f.along, true, deps);
    if (!f.like.empty()) g.Use(node, f.like, true, deps);
    if (!f.heel.empty()) g.Use(node, f.heel, false, deps);
  }
  return g;
}

// Depth-first topological order; a node met again while on the stack closes a cycle.
void Visit(const Graph& g, int node, std::map<int, int>* state, std::vector<int>* stack,
           std::vector<int>* order) {
  const int s = (*state)[node];
  if (s == 2) return;
  if (s == 1) {
    std::string cycle;
    bool in = false;
    for (int n : *stack) {
      in = in || n == node;
      if (in) cycle += g.Place(n) + " -> ";
    }
    g.Fail(node, "cycle: " + cycle + g.Place(node));
  }
  (*state)[node] = 1;
  stack->push_back(node);
  for (int d : g.Deps(node)) Visit(g, d, state, stack, order);
  stack->pop_back();
  (*state)[node] = 2;
  order->push_back(node);
}

void CheckNames(const Model& model) {
  std::set<std::string> names;
  for (const ModelSegment& s : model.segments)
    if (!names.insert(s.name).second)
      throw InputError(model.file, Where("[[segment]]", s.name, s.line), "duplicate name");
  for (const ModelPoint& p : model.points) {
    if (!names.insert(p.name).second || model.HasMarker(p.name))
      throw InputError(model.file, Where("[[point]]", p.name, p.line),
                       "duplicate name (of a segment, point or marker)");
  }
}

void CheckTree(const Model& model) {
  int roots = 0;
  for (const ModelSegment& s : model.segments) {
    if (s.parent.empty()) {
      ++roots;
      continue;
    }
    if (model.FindSegment(s.parent) < 0)
      throw InputError(model.file, Where("[[segment]]", s.name, s.line),
                       "unknown parent '" + s.parent + "'");
    // Walking up from s must end at a root within as many steps as there are segments.
    std::string at = s.parent;
    for (size_t step = 0; !at.empty(); ++step) {
      if (step > model.segments.size() || at == s.name)
        throw InputError(model.file, Where("[[segment]]", s.name, s.line),
                         "cycle in the segment tree through '" + s.parent + "'");
      at = model.segments[model.FindSegment(at)].parent;
    }
  }
  if (model.segments.empty() || roots != 1)
    throw InputError(model.file, "[[segment]]", "want exactly one root segment (parent = \"\")");
}

void CheckAngles(const Model& model) {
  for (const AngleDefinition& a : model.angles)
    for (const std::string& s : {a.proximal, a.distal})
      if (!s.empty() && model.FindSegment(s) < 0)
        throw InputError(model.file, "[[angle]] " + a.name, "unknown segment '" + s + "'");
  for (const std::string& p : model.joint_centres)
    if (model.FindPoint(p) < 0)
      throw InputError(model.file, "[model].joint_centres", "unknown point '" + p + "'");
}

// The segment carrying every one of `markers` ("" when they are not all on one segment).
std::string SegmentOfMarkers(const Model& model, const std::vector<std::string>& markers) {
  for (const ModelSegment& s : model.segments) {
    bool all = !markers.empty();
    for (const std::string& m : markers)
      all = all && std::find(s.markers.begin(), s.markers.end(), m) != s.markers.end();
    if (all) return s.name;
  }
  return "";
}

// A point's or_marker: a new marker name standing in for the point's `of` markers, which must all
// sit on one segment (the one the alternative marker then joins).
void SetAlternatives(Model* model) {
  model->alternatives.clear();
  for (const ModelPoint& p : model->points) {
    if (p.or_marker.empty()) continue;
    const std::string place = Where("[[point]]", p.name, p.line);
    if (model->HasMarker(p.or_marker))
      throw InputError(model->file, place,
                       "or_marker '" + p.or_marker + "' is already a marker of a segment");
    const std::string segment = SegmentOfMarkers(*model, p.inputs);
    if (segment.empty())
      throw InputError(model->file, place,
                       "or_marker needs `of` to name markers of one segment, which it replaces");
    model->alternatives.push_back(MarkerAlternative{p.or_marker, p.inputs, segment});
  }
}

}  // namespace

void CheckModel(Model* model) {
  CheckNames(*model);
  SetAlternatives(model);
  CheckTree(*model);
  CheckAngles(*model);
  const Graph graph = BuildGraph(*model);
  std::map<int, int> state;
  std::vector<int> stack;
  model->order.clear();
  for (size_t i = 0; i < model->points.size(); ++i)
    Visit(graph, static_cast<int>(i), &state, &stack, &model->order);
  for (size_t i = 0; i < model->segments.size(); ++i)
    Visit(graph, -1 - static_cast<int>(i), &state, &stack, &model->order);
}

}  // namespace hamilton
