#pragma once
// Which method filled which samples, in the marker x time picture: the runs of results/fills.csv
// (core/io/fills_csv.h) turn a grid's "filled" bins into "filled by <method>" codes.

#include <vector>

#include "core/io/fills_csv.h"
#include "core/trajectories.h"
#include "report/report_data.h"

namespace hamilton::report {

// Sets grid->fill_methods (in the order of first appearance in `fills`) and recodes each
// kStatusFilled bin as kStatusFilledBy + k for the method k that filled most of its filled
// samples (residual 0 in `markers`). Runs of markers the take does not have, and frames outside
// it, are ignored; a filled bin no run covers stays kStatusFilled. `grid` is
// MakeStatusGrid(markers, ...).
void AddFillMethods(const MarkerTrajectories& markers, const std::vector<FillRecord>& fills,
                    StatusGrid* grid);

}  // namespace hamilton::report
