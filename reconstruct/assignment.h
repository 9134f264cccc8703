#pragma once
// Optimal one-to-one assignment (the Hungarian algorithm, O(n^3)) and the rigid fit of matched
// point sets (Kabsch), shared by the labelling steps.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/rigid3.h"

namespace hamilton {

// Assigns rows to columns of `cost` (rows x cols, any shape) minimising the total cost, where
// leaving a row or a column unassigned costs `unassigned_cost`. Returns for each row its column,
// or -1 when it stays unassigned. Pairs costing more than 2 * unassigned_cost never match.
std::vector<int> SolveAssignment(const Eigen::MatrixXd& cost, double unassigned_cost);

// The rigid transform b_from_a minimising sum w_i |b_from_a * a_i - b_i|^2 (Kabsch, proper
// rotation; weights all 1 when `weights` is empty). nullopt for fewer than three points or points
// spread less than `min_spread_m` (weighted RMS, metres) in a second direction (collinear: the
// rotation about the line is undetermined).
std::optional<Rigid3d> FitRigid(const std::vector<Eigen::Vector3d>& a,
                                const std::vector<Eigen::Vector3d>& b, double min_spread_m = 0.0,
                                const std::vector<double>& weights = {});

}  // namespace hamilton
