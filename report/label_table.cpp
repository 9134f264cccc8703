#include "report/label_table.h"

#include <algorithm>
#include <set>
#include <tuple>

#include "report/format.h"

namespace hamilton::report {

namespace {

std::string JoinFlags(const std::vector<std::string>& flags) {
  std::string out;
  for (const std::string& flag : flags) out += (out.empty() ? "" : ", ") + flag;
  return out;
}

}  // namespace

Table LabelTable(const std::vector<LabelRecord>& labels, double rate_hz) {
  std::vector<const LabelRecord*> order;
  for (const LabelRecord& l : labels) order.push_back(&l);
  std::sort(order.begin(), order.end(), [](const LabelRecord* a, const LabelRecord* b) {
    const bool ua = a->HasFlag(kUnverifiedFlag), ub = b->HasFlag(kUnverifiedFlag);
    return std::tie(ua, a->confidence, a->marker, a->first_frame) <
           std::tie(ub, b->confidence, b->marker, b->first_frame);
  });
  Table table{"Labelled stretches (results/labels.csv), least confident first",
              {"marker", "frames", "seconds", "confidence", "flags"},
              {}};
  for (const LabelRecord* l : order) {
    const double seconds = rate_hz > 0.0 ? (l->last_frame - l->first_frame + 1) / rate_hz : 0.0;
    table.rows.push_back(
        {l->marker, std::to_string(l->first_frame) + "-" + std::to_string(l->last_frame),
         Format("%.2f", seconds), l->HasFlag(kUnverifiedFlag) ? "-" : Format("%.3f", l->confidence),
         JoinFlags(l->flags)});
  }
  return table;
}

std::string LabelNote(const std::vector<LabelRecord>& labels) {
  std::set<std::string> markers;
  int doubtful = 0, unverified = 0, repaired = 0;
  for (const LabelRecord& l : labels) {
    markers.insert(l.marker);
    if (l.HasFlag(kUnverifiedFlag))
      ++unverified;
    else if (l.confidence < kDoubtfulConfidence)
      ++doubtful;
    repaired += l.HasFlag(kSwapRepairedFlag);
  }
  return std::to_string(labels.size()) + " labelled stretches of " +
         std::to_string(markers.size()) + " markers; " + std::to_string(doubtful) + " below " +
         Format("%.1f", kDoubtfulConfidence) + " confidence; " + std::to_string(unverified) +
         " unverified (no marker of their segment in view); " + std::to_string(repaired) +
         " swaps repaired.";
}

}  // namespace hamilton::report
