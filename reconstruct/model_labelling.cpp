#include "reconstruct/model_labelling.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace hamilton {

std::string ModelLabellingOptions::Check() const {
  if (!(gate_m > 0.0)) return "gate_m must be positive";
  if (!(min_confidence >= 0.0 && min_confidence < 1.0)) return "min_confidence must be in [0, 1)";
  if (!(relabel_below_confidence >= 0.0 && relabel_below_confidence <= 1.0))
    return "relabel_below_confidence must be in [0, 1]";
  if (min_stretch_frames < 1) return "min_stretch_frames must be at least 1";
  if (!(min_predicted_share > 0.0 && min_predicted_share <= 1.0))
    return "min_predicted_share must be in (0, 1]";
  return "";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A stretch that may take a label: an unlabelled track (a column of `unlabelled`) or a labelled
// stretch of labels.csv (its column of `markers`).
struct Candidate {
  bool labelled = false;
  int column = 0;           // in `unlabelled`, or the label's column in `markers`
  int record = -1;          // labelled: index into labels
  std::vector<int> frames;  // its valid samples
  std::vector<double> fit;  // d_l per label (kInf: not measurable)
  int best = -1;            // the free label of least d, or -1
  double confidence = 0.0;
  bool contested = false;
  int Original() const { return labelled ? column : -1; }
  int first() const { return frames.front(); }
  int last() const { return frames.back(); }
};

const MarkerTrajectories& SourceOf(const Candidate& c, const MarkerTrajectories& markers,
                                   const MarkerTrajectories& unlabelled) {
  return c.labelled ? markers : unlabelled;
}

// d_l for every label: the RMS distance to its prediction over the candidate's frames.
void FitLabels(const MarkerTrajectories& predictions, const MarkerTrajectories& source,
               double min_share, Candidate* c) {
  c->fit.assign(predictions.num_markers(), kInf);
  for (int l = 0; l < predictions.num_markers(); ++l) {
    double sum = 0.0;
    int count = 0;
    for (int f : c->frames) {
      if (!predictions.Valid(f, l)) continue;
      sum += (source.At(f, c->column) - predictions.At(f, l)).squaredNorm();
      ++count;
    }
    if (count > 0 && count >= min_share * static_cast<double>(c->frames.size()))
      c->fit[l] = std::sqrt(sum / count);
  }
}

// occupied[f * labels + l]: a measured sample of label l at frame f.
std::vector<char> Occupancy(const MarkerTrajectories& markers) {
  std::vector<char> occupied(markers.residuals.size(), 0);
  for (size_t i = 0; i < occupied.size(); ++i) occupied[i] = markers.residuals[i] > 0.0f;
  return occupied;
}

bool FreeFor(const Candidate& c, int label, const MarkerTrajectories& markers,
             const std::vector<char>& occupied) {
  if (label == c.Original()) return true;
  for (int f : c.frames)
    if (occupied[markers.Index(f, label)]) return false;
  return true;
}

// The best free label and the confidence against every other label.
void ChooseLabel(const MarkerTrajectories& markers, const std::vector<char>& occupied,
                 Candidate* c) {
  double best = kInf;
  for (int l = 0; l < static_cast<int>(c->fit.size()); ++l)
    if (c->fit[l] < best && FreeFor(*c, l, markers, occupied)) best = c->fit[l], c->best = l;
  if (c->best < 0) return;
  double next = kInf;
  for (int l = 0; l < static_cast<int>(c->fit.size()); ++l)
    if (l != c->best) next = std::min(next, c->fit[l]);
  c->confidence = std::isfinite(next) && next > 0.0 ? std::clamp(1.0 - best / next, 0.0, 1.0) : 1.0;
}

std::vector<int> ValidFrames(const MarkerTrajectories& t, int column, int first, int last) {
  std::vector<int> frames;
  for (int f = std::max(first, 0); f <= std::min(last, t.num_frames - 1); ++f)
    if (t.Valid(f, column)) frames.push_back(f);
  return frames;
}

bool Reconsidered(const LabelRecord& r, const ModelLabellingOptions& options) {
  return (options.relabel_unverified && r.HasFlag(kUnverifiedFlag)) ||
         r.confidence < options.relabel_below_confidence;
}

std::vector<Candidate> Candidates(const MarkerTrajectories& markers,
                                  const MarkerTrajectories& unlabelled,
                                  const std::vector<LabelRecord>& labels,
                                  const ModelLabellingOptions& options) {
  std::vector<Candidate> out;
  for (int u = 0; u < unlabelled.num_markers(); ++u) {
    Candidate c;
    c.column = u;
    c.frames = ValidFrames(unlabelled, u, 0, unlabelled.num_frames - 1);
    if (static_cast<int>(c.frames.size()) >= options.min_stretch_frames) out.push_back(c);
  }
  for (size_t r = 0; r < labels.size(); ++r) {
    if (!Reconsidered(labels[r], options)) continue;
    const auto it = std::find(markers.labels.begin(), markers.labels.end(), labels[r].marker);
    if (it == markers.labels.end()) continue;
    Candidate c;
    c.labelled = true;
    c.column = static_cast<int>(it - markers.labels.begin());
    c.record = static_cast<int>(r);
    c.frames = ValidFrames(markers, c.column, labels[r].first_frame, labels[r].last_frame);
    if (static_cast<int>(c.frames.size()) >= options.min_stretch_frames) out.push_back(c);
  }
  return out;
}

bool Overlap(const Candidate& a, const Candidate& b) {
  return a.first() <= b.last() && b.first() <= a.last();
}

// Two candidates for one label that overlap in time and fit it alike: neither is sure.
void MarkContested(double min_confidence, std::vector<Candidate>* candidates) {
  for (size_t i = 0; i < candidates->size(); ++i)
    for (size_t j = i + 1; j < candidates->size(); ++j) {
      Candidate& a = (*candidates)[i];
      Candidate& b = (*candidates)[j];
      if (a.best < 0 || a.best != b.best || !Overlap(a, b)) continue;
      const double da = a.fit[a.best], db = b.fit[b.best];
      if (std::min(da, db) > (1.0 - min_confidence) * std::max(da, db))
        a.contested = b.contested = true;
    }
}

// Moves the candidate's samples into label column `label` of markers.
void MoveSamples(const Candidate& c, int label, MarkerTrajectories* markers,
                 MarkerTrajectories* unlabelled, std::vector<char>* occupied) {
  MarkerTrajectories& source = c.labelled ? *markers : *unlabelled;
  const Eigen::Vector3d nan = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  for (int f : c.frames) {
    const size_t i = source.Index(f, c.column);
    const Eigen::Vector3d p = source.positions[i];
    const float residual = source.residuals[i];
    const uint8_t mask = source.camera_masks[i];
    source.Set(f, c.column, nan, -1.0f);
    if (c.labelled) (*occupied)[markers->Index(f, c.column)] = 0;
    markers->Set(f, label, p, residual, mask);
    (*occupied)[markers->Index(f, label)] = 1;
  }
}

LabelRecord ModelRecord(const Candidate& c, const MarkerTrajectories& markers,
                        const std::vector<LabelRecord>& labels) {
  LabelRecord record;
  if (c.labelled) record = labels[c.record];
  record.marker = markers.labels[c.best];
  record.first_frame = c.first();
  record.last_frame = c.last();
  record.confidence = c.confidence;
  std::erase(record.flags, std::string(kUnverifiedFlag));
  record.flags.push_back(kModelLabelledFlag);
  return record;
}

void CheckInputs(const MarkerTrajectories& predictions, const ModelLabellingOptions& options,
                 const MarkerTrajectories& markers, const MarkerTrajectories& unlabelled) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "ModelLabellingOptions: " + problem);
  CheckArgument(
      predictions.labels == markers.labels && predictions.num_frames == markers.num_frames,
      "LabelFromModel: the predictions need the markers' labels and frames");
  CheckArgument(unlabelled.num_markers() == 0 || unlabelled.num_frames == markers.num_frames,
                "LabelFromModel: the unlabelled tracks need the markers' frames");
}

}  // namespace

// The unlabelled columns that still hold a sample.
void DropEmptyTracks(MarkerTrajectories* unlabelled) {
  std::vector<int> keep;
  for (int u = 0; u < unlabelled->num_markers(); ++u)
    if (!ValidFrames(*unlabelled, u, 0, unlabelled->num_frames - 1).empty()) keep.push_back(u);
  if (static_cast<int>(keep.size()) < unlabelled->num_markers())
    *unlabelled = SelectMarkers(*unlabelled, keep);
}

void SortLabelRecords(const MarkerTrajectories& markers, std::vector<LabelRecord>* labels) {
  auto column = [&markers](const LabelRecord& r) {
    return std::find(markers.labels.begin(), markers.labels.end(), r.marker) -
           markers.labels.begin();
  };
  std::stable_sort(labels->begin(), labels->end(), [&](const LabelRecord& a, const LabelRecord& b) {
    const auto ca = column(a), cb = column(b);
    return ca != cb ? ca < cb : a.first_frame < b.first_frame;
  });
}

void RemoveFilledSamples(MarkerTrajectories* t) {
  const Eigen::Vector3d nan = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  for (size_t i = 0; i < t->residuals.size(); ++i)
    if (t->residuals[i] == 0.0f) {
      t->positions[i] = nan;
      t->residuals[i] = -1.0f;
      t->camera_masks[i] = 0;
    }
}

ModelLabellingSummary LabelFromModel(const MarkerTrajectories& predictions,
                                     const ModelLabellingOptions& options,
                                     MarkerTrajectories* markers, MarkerTrajectories* unlabelled,
                                     std::vector<LabelRecord>* labels) {
  CheckInputs(predictions, options, *markers, *unlabelled);
  RemoveFilledSamples(markers);
  std::vector<char> occupied = Occupancy(*markers);
  std::vector<Candidate> candidates = Candidates(*markers, *unlabelled, *labels, options);
  ModelLabellingSummary summary;
  summary.candidates = static_cast<int>(candidates.size());
  for (Candidate& c : candidates) {
    FitLabels(predictions, SourceOf(c, *markers, *unlabelled), options.min_predicted_share, &c);
    ChooseLabel(*markers, occupied, &c);
    if (c.best >= 0 && c.fit[c.best] > options.gate_m) c.best = -1, ++summary.outside_gate;
  }
  MarkContested(options.min_confidence, &candidates);
  std::vector<Candidate*> order;
  for (Candidate& c : candidates)
    if (c.best >= 0) order.push_back(&c);
  std::sort(order.begin(), order.end(), [](const Candidate* a, const Candidate* b) {
    return a->fit[a->best] < b->fit[b->best];
  });
  std::vector<LabelRecord> decided;
  std::vector<int> replaced;  // records the model decided anew
  for (Candidate* c : order) {
    if (c->contested || c->confidence < options.min_confidence ||
        !FreeFor(*c, c->best, *markers, occupied)) {
      ++summary.ambiguous;
      continue;
    }
    decided.push_back(ModelRecord(*c, *markers, *labels));
    if (c->labelled) replaced.push_back(c->record);
    if (c->labelled && c->best == c->column) {
      ++summary.kept;
      continue;
    }
    MoveSamples(*c, c->best, markers, unlabelled, &occupied);
    summary.samples += static_cast<long>(c->frames.size());
    ++(c->labelled ? summary.relabelled : summary.labelled);
  }
  std::vector<LabelRecord> records;
  for (size_t r = 0; r < labels->size(); ++r)
    if (std::find(replaced.begin(), replaced.end(), static_cast<int>(r)) == replaced.end())
      records.push_back((*labels)[r]);
  records.insert(records.end(), decided.begin(), decided.end());
  SortLabelRecords(*markers, &records);
  *labels = std::move(records);
  DropEmptyTracks(unlabelled);
  return summary;
}

}  // namespace hamilton
