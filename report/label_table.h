#pragma once
// How sure the labelling is: the labelled stretches of results/labels.csv (core/io/labels_csv.h)
// as a table, least confident first, and a sentence that counts the doubtful, unverified and
// swap-repaired stretches.

#include <string>
#include <vector>

#include "core/io/labels_csv.h"
#include "report/report_data.h"

namespace hamilton::report {

// Stretches whose confidence is below this are counted as doubtful in LabelNote.
inline constexpr double kDoubtfulConfidence = 0.5;

// Columns: marker, frames (first-last), seconds, confidence, flags. Verified stretches come first
// in rising confidence, then the unverified ones; ties by marker and frame.
Table LabelTable(const std::vector<LabelRecord>& labels, double rate_hz);

// "52 labelled stretches of 45 markers; 0 below 0.5 confidence; 4 unverified (no marker of their
// segment in view); 0 swaps repaired."
std::string LabelNote(const std::vector<LabelRecord>& labels);

}  // namespace hamilton::report
