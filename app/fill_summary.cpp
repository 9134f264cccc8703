#include "app/fill_summary.h"

#include <cstdio>

namespace hamilton::app {

void PrintFillsByMethod(const GapFillSummary& summary) {
  for (int i = 0; i < kNumFillMethods; ++i) {
    if (summary.gaps_by_method[i] == 0) continue;
    std::printf("  filled by %-12s %d gaps, %d samples\n",
                FillMethodName(static_cast<FillMethod>(i)), summary.gaps_by_method[i],
                summary.samples_by_method[i]);
  }
  if (summary.gaps_left > 0)
    std::printf("  gaps left            %d (longer than --max-gap, or no donor or segment)\n",
                summary.gaps_left);
}

}  // namespace hamilton::app
