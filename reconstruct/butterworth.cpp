#include "reconstruct/butterworth.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Dense>

#include "core/error.h"

namespace hamilton {

namespace {

using Complex = std::complex<double>;

// numpy.poly: the monic polynomial with these roots, highest power first.
std::vector<Complex> Poly(const std::vector<Complex>& roots) {
  std::vector<Complex> c = {1.0};
  for (const Complex& r : roots) {
    std::vector<Complex> next(c.size() + 1, 0.0);
    for (size_t i = 0; i < c.size(); ++i) {
      next[i] += c[i];
      next[i + 1] -= r * c[i];
    }
    c = std::move(next);
  }
  return c;
}

}  // namespace

IirFilter DesignButterworthLowPass(int order, double cutoff_hz, double rate_hz) {
  CheckArgument(order >= 1 && order <= 10, "Butterworth order must be 1..10");
  CheckArgument(rate_hz > 0.0 && cutoff_hz > 0.0 && cutoff_hz < 0.5 * rate_hz,
                "Butterworth cutoff must lie between 0 and half the sampling rate");
  const double wn = cutoff_hz / (0.5 * rate_hz);
  // scipy.signal.buttap: poles -exp(i pi m / (2N)), m = -N+1, -N+3, ..., N-1; gain 1.
  // iirfilter: the cutoff prewarped for the bilinear transform at fs = 2.
  const double fs2 = 4.0;
  const double warped = fs2 * std::tan(M_PI * wn / 2.0);
  std::vector<Complex> poles;
  double gain = 1.0;
  for (int m = -order + 1; m < order; m += 2)
    poles.push_back(-std::exp(Complex(0.0, M_PI * m / (2.0 * order))));
  // lp2lp_zpk: poles scaled by the cutoff, gain by cutoff^N.
  for (Complex& p : poles) p *= warped;
  gain *= std::pow(warped, order);
  // bilinear_zpk: z = (fs2 + p) / (fs2 - p), N zeros at -1, gain / prod(fs2 - p).
  Complex denominator = 1.0;
  for (const Complex& p : poles) denominator *= fs2 - p;
  gain *= (Complex(1.0) / denominator).real();
  std::vector<Complex> digital_poles;
  for (const Complex& p : poles) digital_poles.push_back((fs2 + p) / (fs2 - p));
  const std::vector<Complex> b = Poly(std::vector<Complex>(order, Complex(-1.0)));
  const std::vector<Complex> a = Poly(digital_poles);
  IirFilter filter;
  for (const Complex& c : b) filter.b.push_back(gain * c.real());
  for (const Complex& c : a) filter.a.push_back(c.real());
  return filter;
}

std::vector<double> LfilterZi(const IirFilter& filter) {
  const size_t n = std::max(filter.a.size(), filter.b.size());
  CheckArgument(!filter.a.empty() && filter.a[0] != 0.0, "IIR filter: a[0] must not be 0");
  std::vector<double> a(n, 0.0), b(n, 0.0);
  for (size_t i = 0; i < filter.a.size(); ++i) a[i] = filter.a[i] / filter.a[0];
  for (size_t i = 0; i < filter.b.size(); ++i) b[i] = filter.b[i] / filter.a[0];
  if (n < 2) return {};
  // (I - companion(a)^T) zi = b[1:] - a[1:] b[0].
  Eigen::MatrixXd i_minus_a = Eigen::MatrixXd::Identity(n - 1, n - 1);
  Eigen::VectorXd rhs(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) {
    i_minus_a(i, 0) += a[i + 1];
    if (i + 2 < n) i_minus_a(i, i + 1) -= 1.0;
    rhs(i) = b[i + 1] - a[i + 1] * b[0];
  }
  const Eigen::VectorXd zi = i_minus_a.partialPivLu().solve(rhs);
  return std::vector<double>(zi.data(), zi.data() + zi.size());
}

std::vector<double> Lfilter(const IirFilter& filter, const std::vector<double>& x,
                            std::vector<double>* state) {
  const size_t n = std::max(filter.a.size(), filter.b.size());
  std::vector<double> a(n, 0.0), b(n, 0.0);
  for (size_t i = 0; i < filter.a.size(); ++i) a[i] = filter.a[i] / filter.a[0];
  for (size_t i = 0; i < filter.b.size(); ++i) b[i] = filter.b[i] / filter.a[0];
  std::vector<double>& z = *state;
  CheckArgument(z.size() + 1 == n, "Lfilter: the state needs max(len(a), len(b)) - 1 values");
  std::vector<double> y(x.size());
  for (size_t k = 0; k < x.size(); ++k) {
    const double xk = x[k];
    const double yk = n > 1 ? z[0] + b[0] * xk : b[0] * xk;
    for (size_t i = 0; i + 2 < n; ++i) z[i] = z[i + 1] + xk * b[i + 1] - yk * a[i + 1];
    if (n > 1) z[n - 2] = xk * b[n - 1] - yk * a[n - 1];
    y[k] = yk;
  }
  return y;
}

int FiltFiltDefaultPadding(const IirFilter& filter) {
  return 3 * static_cast<int>(std::max(filter.a.size(), filter.b.size()));
}

std::vector<double> FiltFilt(const IirFilter& filter, const std::vector<double>& x, int padlen) {
  const int edge = padlen < 0 ? FiltFiltDefaultPadding(filter) : padlen;
  const int n = static_cast<int>(x.size());
  CheckArgument(n > edge, "filtfilt: the signal must be longer than the padding");
  // Odd extension: 2 x[0] - x[edge..1], x, 2 x[n-1] - x[n-2..n-1-edge].
  std::vector<double> ext;
  ext.reserve(n + 2 * edge);
  for (int i = edge; i >= 1; --i) ext.push_back(2.0 * x[0] - x[i]);
  ext.insert(ext.end(), x.begin(), x.end());
  for (int i = n - 2; i >= n - 1 - edge; --i) ext.push_back(2.0 * x[n - 1] - x[i]);
  const std::vector<double> zi = LfilterZi(filter);
  std::vector<double> state(zi.size());
  for (size_t i = 0; i < zi.size(); ++i) state[i] = zi[i] * ext.front();
  std::vector<double> y = Lfilter(filter, ext, &state);
  std::reverse(y.begin(), y.end());
  for (size_t i = 0; i < zi.size(); ++i) state[i] = zi[i] * y.front();
  y = Lfilter(filter, y, &state);
  std::reverse(y.begin(), y.end());
  return std::vector<double>(y.begin() + edge, y.begin() + edge + n);
}

}  // namespace hamilton
