#pragma once
// A cubic smoothing spline of equally spaced samples with its smoothing chosen by generalised
// cross-validation, after Woltring's GCVSPL idea (H. J. Woltring, Adv. Eng. Software 8, 1986;
// Craven and Wahba, Numer. Math. 31, 1979). Written from the textbook formulation, not from
// GCVSPL's code (whose licence forbids commercial use):
//
//   g = argmin sum_i (y_i - g(t_i))^2 + lambda * integral g''(t)^2 dt,   t_i = i h,
//
// solved in Reinsch's form (Green and Silverman, Nonparametric Regression and Generalized Linear
// Models, 1994, ch. 2): (R + lambda Q^T Q) gamma = Q^T y, g = y - lambda Q gamma, with Q (n x n-2)
// the second-difference matrix over h and R (n-2 x n-2) tridiagonal (2h/3 on, h/6 off the
// diagonal). The band of (R + lambda Q^T Q)^-1 needed for the trace of the influence matrix comes
// from the LDL^T recurrence of Hutchinson and de Hoog (Numer. Math. 47, 1985), so that each lambda
// costs O(n). GCV(lambda) = n RSS / tr(I - A(lambda))^2 is minimised over log lambda: a grid,
// then golden-section refinement.
//
// lambda is reported also as the equivalent cutoff: the spline's transfer function on a long
// equally spaced record is 1 / (1 + lambda h (2 pi f)^4), half power at f_c = (lambda h)^(-1/4)
// / (2 pi).

#include <string>
#include <vector>

namespace hamilton {

struct GcvSplineOptions {
  // The search range of lambda, as equivalent cutoffs in Hz: [min_cutoff_hz, max_share * rate].
  double min_cutoff_hz = 0.1;
  double max_share = 0.5;
  int grid_points = 41;        // log-spaced grid before refinement
  int refine_iterations = 40;  // golden-section steps on the best grid interval
  // Empty when usable, else what is wrong.
  std::string Check() const;
};

struct GcvSplineSummary {
  double lambda = 0.0;     // units of y^2 s^3
  double cutoff_hz = 0.0;  // equivalent cutoff of lambda
  double gcv = 0.0;        // GCV score at lambda
  double rss = 0.0;        // residual sum of squares
  double dof = 0.0;        // tr(A): equivalent degrees of freedom
};

// Smoothing-spline cutoff <-> lambda for samples at rate_hz (see above).
double GcvLambdaFromCutoff(double cutoff_hz, double rate_hz);
double GcvCutoffFromLambda(double lambda, double rate_hz);

// The cubic smoothing spline of y (samples at rate_hz, at least 3) at the knots for a given
// lambda > 0; *summary (optional) gets its GCV score, RSS and tr(A).
std::vector<double> SmoothingSpline(const std::vector<double>& y, double rate_hz, double lambda,
                                    GcvSplineSummary* summary = nullptr);

// The same with lambda minimising GCV. Fewer than 4 samples come back unchanged.
std::vector<double> GcvSmoothingSpline(const std::vector<double>& y, double rate_hz,
                                       const GcvSplineOptions& options = {},
                                       GcvSplineSummary* summary = nullptr);

}  // namespace hamilton
