#include "reconstruct/gcv_spline.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace hamilton {

std::string GcvSplineOptions::Check() const {
  if (!(min_cutoff_hz > 0.0)) return "gcv.min_cutoff_hz must be positive";
  if (!(max_share > 0.0 && max_share <= 1.0)) return "gcv.max_share must lie in (0, 1]";
  if (grid_points < 3) return "gcv.grid_points must be at least 3";
  if (refine_iterations < 0) return "gcv.refine_iterations must not be negative";
  return "";
}

double GcvLambdaFromCutoff(double cutoff_hz, double rate_hz) {
  return rate_hz / std::pow(2.0 * M_PI * cutoff_hz, 4);
}

double GcvCutoffFromLambda(double lambda, double rate_hz) {
  return std::pow(lambda / rate_hz, -0.25) / (2.0 * M_PI);
}

namespace {

// M = R + lambda Q^T Q (pentadiagonal, m = n - 2) as L D L^T: l1[i] = L(i, i-1), l2[i] = L(i, i-2).
struct BandFactor {
  std::vector<double> d, l1, l2;
};

BandFactor Factor(int m, double h, double lambda) {
  const double on = 2.0 * h / 3.0 + 6.0 * lambda / (h * h);
  const double off1 = h / 6.0 - 4.0 * lambda / (h * h);
  const double off2 = lambda / (h * h);
  BandFactor f{std::vector<double>(m), std::vector<double>(m, 0.0), std::vector<double>(m, 0.0)};
  for (int i = 0; i < m; ++i) {
    if (i >= 2) f.l2[i] = off2 / f.d[i - 2];
    if (i >= 1) f.l1[i] = (off1 - (i >= 2 ? f.l2[i] * f.l1[i - 1] * f.d[i - 2] : 0.0)) / f.d[i - 1];
    f.d[i] = on - (i >= 1 ? f.l1[i] * f.l1[i] * f.d[i - 1] : 0.0) -
             (i >= 2 ? f.l2[i] * f.l2[i] * f.d[i - 2] : 0.0);
  }
  return f;
}

// Solves L D L^T x = r in place.
void Solve(const BandFactor& f, std::vector<double>* r) {
  std::vector<double>& x = *r;
  const int m = static_cast<int>(x.size());
  for (int i = 0; i < m; ++i)
    x[i] -= (i >= 1 ? f.l1[i] * x[i - 1] : 0.0) + (i >= 2 ? f.l2[i] * x[i - 2] : 0.0);
  for (int i = 0; i < m; ++i) x[i] /= f.d[i];
  for (int i = m - 1; i >= 0; --i)
    x[i] -= (i + 1 < m ? f.l1[i + 1] * x[i + 1] : 0.0) + (i + 2 < m ? f.l2[i + 2] * x[i + 2] : 0.0);
}

// tr(M^-1 Q^T Q) from the band of M^-1 (Hutchinson and de Hoog's recurrence).
double TraceInverseTimesQtQ(const BandFactor& f, double h) {
  const int m = static_cast<int>(f.d.size());
  std::vector<double> s0(m + 2, 0.0), s1(m + 2, 0.0), s2(m + 2, 0.0);  // S(i,i), S(i,i+1), S(i,i+2)
  for (int i = m - 1; i >= 0; --i) {
    const double a = i + 1 < m ? f.l1[i + 1] : 0.0, b = i + 2 < m ? f.l2[i + 2] : 0.0;
    s2[i] = -a * s1[i + 1] - b * s0[i + 2];
    s1[i] = -a * s0[i + 1] - b * s1[i + 1];
    s0[i] = 1.0 / f.d[i] - a * s1[i] - b * s2[i];
  }
  double t0 = 0.0, t1 = 0.0, t2 = 0.0;
  for (int i = 0; i < m; ++i) {
    t0 += s0[i];
    if (i + 1 < m) t1 += s1[i];
    if (i + 2 < m) t2 += s2[i];
  }
  return (6.0 * t0 - 8.0 * t1 + 2.0 * t2) / (h * h);
}

}  // namespace

std::vector<double> SmoothingSpline(const std::vector<double>& y, double rate_hz, double lambda,
                                    GcvSplineSummary* summary) {
  const int n = static_cast<int>(y.size());
  CheckArgument(n >= 3, "smoothing spline: at least 3 samples");
  CheckArgument(rate_hz > 0.0 && lambda > 0.0,
                "smoothing spline: rate and lambda must be positive");
  const double h = 1.0 / rate_hz;
  const int m = n - 2;
  const BandFactor f = Factor(m, h, lambda);
  std::vector<double> gamma(m);
  for (int j = 0; j < m; ++j) gamma[j] = (y[j] - 2.0 * y[j + 1] + y[j + 2]) / h;
  Solve(f, &gamma);
  std::vector<double> g(n);
  double rss = 0.0;
  for (int i = 0; i < n; ++i) {
    const double q = ((i < m ? gamma[i] : 0.0) - 2.0 * (i >= 1 && i - 1 < m ? gamma[i - 1] : 0.0) +
                      (i >= 2 ? gamma[i - 2] : 0.0)) /
                     h;
    g[i] = y[i] - lambda * q;
    rss += (lambda * q) * (lambda * q);
  }
  if (summary) {
    const double trace_residual = lambda * TraceInverseTimesQtQ(f, h);  // tr(I - A)
    summary->lambda = lambda;
    summary->cutoff_hz = GcvCutoffFromLambda(lambda, rate_hz);
    summary->rss = rss;
    summary->dof = n - trace_residual;
    summary->gcv = trace_residual > 0.0 ? n * rss / (trace_residual * trace_residual) : 0.0;
  }
  return g;
}

namespace {

double Gcv(const std::vector<double>& y, double rate_hz, double log_lambda) {
  GcvSplineSummary s;
  SmoothingSpline(y, rate_hz, std::exp(log_lambda), &s);
  return s.gcv;
}

}  // namespace

std::vector<double> GcvSmoothingSpline(const std::vector<double>& y, double rate_hz,
                                       const GcvSplineOptions& options, GcvSplineSummary* summary) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  if (y.size() < 4) return y;
  // log lambda from the highest cutoff (smallest lambda) to the lowest.
  const double lo = std::log(GcvLambdaFromCutoff(options.max_share * rate_hz, rate_hz));
  const double hi = std::log(GcvLambdaFromCutoff(options.min_cutoff_hz, rate_hz));
  const int k = options.grid_points;
  std::vector<double> score(k);
  int best = 0;
  for (int i = 0; i < k; ++i) {
    score[i] = Gcv(y, rate_hz, lo + (hi - lo) * i / (k - 1));
    if (score[i] < score[best]) best = i;
  }
  // Golden section on the grid interval around the best point.
  const double step = (hi - lo) / (k - 1);
  double a = lo + step * std::max(best - 1, 0), b = lo + step * std::min(best + 1, k - 1);
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = Gcv(y, rate_hz, c), fd = Gcv(y, rate_hz, d);
  for (int it = 0; it < options.refine_iterations; ++it) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - r * (b - a), fc = Gcv(y, rate_hz, c);
    } else {
      a = c, c = d, fc = fd;
      d = a + r * (b - a), fd = Gcv(y, rate_hz, d);
    }
  }
  double log_lambda = fc < fd ? c : d;
  if (std::min(fc, fd) > score[best]) log_lambda = lo + step * best;
  return SmoothingSpline(y, rate_hz, std::exp(log_lambda), summary);
}

}  // namespace hamilton
