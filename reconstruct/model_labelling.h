#pragma once
// Labelling from the skeleton's solved pose (docs/model_labelling.md): a stretch of a trajectory
// that the labeller left unlabelled (an unlabelled track, results/unlabelled.c3d), labelled with
// a confidence below a threshold, or flagged `unverified`, is compared with where the solved
// skeleton puts the markers that are missing over its frames; it takes the label whose predicted
// path it follows best when that fit is within a gate and clearly better than the next label's.
// The predictions are data: the forward kinematics of the IK pose of every frame through the
// skeleton's marker offsets, which app/ computes with solve/ (solve/model_fill.h) and hands over
// (reconstruct must not include solve). So a marker coming back after its whole segment was hidden
// takes its label from where the skeleton puts it, even with no marker of its segment in view.
//
// For a candidate stretch S (its valid samples p_f, f in F) and a label l whose column is free
// over F (no measured sample there: the label is missing, or S itself holds it):
//   d_l = RMS over f in F of |p_f - prediction_l(f)|  (frames where the prediction exists, at
//                                                       least min_predicted_share of F)
//   confidence = clamp(1 - d_best / d_next, 0, 1)     (d_next: every other label's d, free or
//                                                       not, so a point between two predictions
//                                                       is never sure)
// labels.csv's confidence (reconstruct/label_confidence.h) with the model's distance in place of
// the rigidity mismatch. S takes the best label when d_best <= gate_m and confidence >=
// min_confidence; stretches are decided in the order of their d_best, and one that overlaps a
// stretch already given that label, or another candidate for it with a fit within the margin,
// stays as it was (a ghost beside a returning marker takes nothing from it).

#include <string>
#include <vector>

#include "core/io/labels_csv.h"
#include "core/trajectories.h"

namespace hamilton {

struct ModelLabellingOptions {
  // Largest RMS distance of a stretch to the predicted path of the label it takes (metres). The
  // prediction of a marker whose segment is hidden carries the IK's error there (the segment's
  // pose held from before): centimetres after a second of walking.
  double gate_m = 0.05;
  // Smallest confidence (1 - d_best / d_next) for a stretch to take a label: 0.5 needs the next
  // label twice as far.
  double min_confidence = 0.5;
  // Labelled stretches (labels.csv) below this confidence are reconsidered; 0: none.
  double relabel_below_confidence = 0.0;
  bool relabel_unverified = true;  // labelled stretches flagged `unverified` are reconsidered
  int min_stretch_frames = 3;      // shorter candidates are left alone (ghosts are short)
  // A label's prediction must exist in this share of a candidate's frames.
  double min_predicted_share = 0.8;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct ModelLabellingSummary {
  int candidates = 0;    // stretches considered (unlabelled tracks + labelled stretches)
  int labelled = 0;      // unlabelled tracks that took a label
  int relabelled = 0;    // labelled stretches given another label
  int kept = 0;          // labelled stretches reconsidered and confirmed by the model
  long samples = 0;      // samples that took a label from the model
  int outside_gate = 0;  // candidates whose best fit was beyond gate_m
  int ambiguous = 0;     // within the gate, below min_confidence or contested
};

// Filled samples (residual 0) made missing: the measured samples alone.
void RemoveFilledSamples(MarkerTrajectories* trajectories);

// The columns of the unlabelled tracks that still hold a sample (the others dropped).
void DropEmptyTracks(MarkerTrajectories* unlabelled);

// labels.csv records sorted by their marker's column in `markers`, then by first frame.
void SortLabelRecords(const MarkerTrajectories& markers, std::vector<LabelRecord>* labels);

// `markers` holds the labelled columns, `unlabelled` the unlabelled tracks (one per column; may be
// empty), `labels` the labels.csv records of `markers` (frames counted from markers.first_frame
// = 0). `predictions` has markers' labels and frames (missing where the skeleton has no such
// marker or the frame was not solved). Filled samples (residual 0) of `markers` are removed
// first: fill the gaps again afterwards. A labelled stretch may take its own label again or a
// label free over its frames; an unlabelled track only a label free over its frames (swaps of
// two labelled stretches are the swap detector's, reconstruct/swap_repair.h). On return, the
// stretches that took a label are in its column (and out of `unlabelled`, whose emptied columns
// are dropped); reconsidered stretches that fit no label stay as they were; `labels` holds one
// record per labelled stretch, those the model decided with its confidence and the flag
// `model_labelled` (no longer `unverified`), sorted by marker column and first frame. Throws
// std::invalid_argument for invalid options or trajectories whose frames or labels disagree.
ModelLabellingSummary LabelFromModel(const MarkerTrajectories& predictions,
                                     const ModelLabellingOptions& options,
                                     MarkerTrajectories* markers, MarkerTrajectories* unlabelled,
                                     std::vector<LabelRecord>* labels);

}  // namespace hamilton
