#pragma once
// The lines `hamilton reconstruct` and `hamilton fill` print about gap filling.

#include "reconstruct/gap_fill.h"

namespace hamilton::app {

// "filled by <method>     G gaps, S samples" for every method that filled something, then the
// gaps left unfilled.
void PrintFillsByMethod(const GapFillSummary& summary);

}  // namespace hamilton::app
