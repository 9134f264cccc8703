#pragma once
// Optimal one-to-one assignment (the Hungarian algorithm, O(n^3)), shared by the labelling steps.
// (Their rigid fit of matched point sets is FitRigid in core/rigid_fit.h.)

#include <vector>

#include <Eigen/Core>

namespace hamilton {

// Assigns rows to columns of `cost` (rows x cols, any shape) minimising the total cost, where
// leaving a row or a column unassigned costs `unassigned_cost`. Returns for each row its column,
// or -1 when it stays unassigned. Pairs costing more than 2 * unassigned_cost never match.
std::vector<int> SolveAssignment(const Eigen::MatrixXd& cost, double unassigned_cost);

}  // namespace hamilton
