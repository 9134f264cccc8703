// Spline gap filling: cubic and quintic Hermite curves across a gap (reconstruct/gap_fill.h).

#include <algorithm>

#include <Eigen/Dense>

#include "reconstruct/gap_fill_methods.h"

namespace hamilton::gap_fill {

namespace {

struct EndDerivatives {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // per frame
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  // per frame^2
};

// Derivatives at frame `end` of marker m from a least-squares polynomial of degree up to
// `degree` through the consecutive valid samples end, end + side, ... (at most `context`).
EndDerivatives Derivatives(const MarkerTrajectories& x, int m, int end, int side, int degree,
                           int context) {
  std::vector<int> frames;
  for (int f = end;
       f >= 0 && f < x.num_frames && x.Valid(f, m) && static_cast<int>(frames.size()) < context;
       f += side)
    frames.push_back(f);
  EndDerivatives d;
  const int p = std::min<int>(degree, static_cast<int>(frames.size()) - 1);
  if (p < 1) return d;
  Eigen::MatrixXd design(frames.size(), p + 1);
  Eigen::MatrixXd values(frames.size(), 3);
  for (size_t i = 0; i < frames.size(); ++i) {
    const double t = frames[i] - end;
    double power = 1.0;
    for (int k = 0; k <= p; ++k, power *= t) design(i, k) = power;
    values.row(i) = (x.At(frames[i], m) - x.At(end, m)).transpose();
  }
  const Eigen::MatrixXd c = design.colPivHouseholderQr().solve(values);
  d.velocity = c.row(1).transpose();
  if (p >= 2) d.acceleration = 2.0 * c.row(2).transpose();
  return d;
}

// The cubic Hermite curve from pa (rate va) at s = 0 to pb (rate vb) at s = 1, the rates per
// unit of s.
Eigen::Vector3d CubicHermite(const Eigen::Vector3d& pa, const Eigen::Vector3d& va,
                             const Eigen::Vector3d& pb, const Eigen::Vector3d& vb, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * pa + (s3 - 2 * s2 + s) * va + (-2 * s3 + 3 * s2) * pb +
         (s3 - s2) * vb;
}

}  // namespace

std::vector<Eigen::Vector3d> FillHermite(const MarkerTrajectories& x, int m, int a, int b,
                                         int degree, int context) {
  const int fit_degree = degree >= 5 ? 3 : 2;
  const EndDerivatives da = Derivatives(x, m, a, -1, fit_degree, context);
  const EndDerivatives db = Derivatives(x, m, b, +1, fit_degree, context);
  const Eigen::Vector3d pa = x.At(a, m), pb = x.At(b, m);
  const double span = b - a;
  const Eigen::Vector3d va = da.velocity * span, vb = db.velocity * span;
  const Eigen::Vector3d aa = da.acceleration * span * span, ab = db.acceleration * span * span;
  std::vector<Eigen::Vector3d> out;
  for (int g = a + 1; g < b; ++g) {
    const double s = (g - a) / span, s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
    if (degree >= 5) {
      out.push_back((1 - 10 * s3 + 15 * s4 - 6 * s5) * pa + (s - 6 * s3 + 8 * s4 - 3 * s5) * va +
                    (0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5) * aa +
                    (0.5 * s3 - s4 + 0.5 * s5) * ab + (-4 * s3 + 7 * s4 - 3 * s5) * vb +
                    (10 * s3 - 15 * s4 + 6 * s5) * pb);
    } else {
      out.push_back(CubicHermite(pa, va, pb, vb, s));
    }
  }
  return out;
}

namespace {

// How far a rate must stand out of its noise to count (Interpolate): a rate k standard errors
// from the chord keeps k^2 / (k^2 + 100) of its difference. Chosen on bench/gap_fill_bench.cpp
// among 3, 10, 30 and 100 (docs/gap_filling.md): the larger, the less noise on rigid clusters.
constexpr double kRateSignificance = 100.0;

// The rate (per frame) at frame `end` of the least-squares line through up to `frames`
// consecutive valid samples end, end + side, ..., shrunk toward `chord` by its significance:
// chord + d |d|^2 / (|d|^2 + kRateSignificance se^2), d = rate - chord, se^2 the line's slope
// variance from its residuals, summed over the axes; the chord with fewer than three samples.
Eigen::Vector3d SignificantRate(const MarkerTrajectories& x, int m, int end, int side, int frames,
                                const Eigen::Vector3d& chord) {
  std::vector<int> f;
  for (int g = end;
       g >= 0 && g < x.num_frames && x.Valid(g, m) && static_cast<int>(f.size()) < frames;
       g += side)
    f.push_back(g);
  const int n = static_cast<int>(f.size());
  if (n < 3) return chord;
  double tm = 0.0;
  Eigen::Vector3d pm = Eigen::Vector3d::Zero();
  for (int g : f) tm += g, pm += x.At(g, m);
  tm /= n, pm /= n;
  double stt = 0.0;
  Eigen::Vector3d stp = Eigen::Vector3d::Zero();
  for (int g : f) stt += (g - tm) * (g - tm), stp += (g - tm) * (x.At(g, m) - pm);
  const Eigen::Vector3d v = stp / stt;
  double rss = 0.0;
  for (int g : f) rss += (x.At(g, m) - pm - (g - tm) * v).squaredNorm();
  const Eigen::Vector3d d = v - chord;
  const double d2 = d.squaredNorm(), noise2 = kRateSignificance * rss / (n - 2) / stt;
  if (!(d2 + noise2 > 0.0)) return chord;
  return chord + d * (d2 / (d2 + noise2));
}

}  // namespace

std::vector<Eigen::Vector3d> Interpolate(const MarkerTrajectories& x, int m, int a, int b,
                                         int rate_frames) {
  const double span = b - a;
  const Eigen::Vector3d pa = x.At(a, m), pb = x.At(b, m);
  const Eigen::Vector3d chord = (pb - pa) / span;  // the straight line's rate
  Eigen::Vector3d va = chord * span, vb = chord * span;
  if (rate_frames > 1) {
    va = SignificantRate(x, m, a, -1, rate_frames, chord) * span;
    vb = SignificantRate(x, m, b, +1, rate_frames, chord) * span;
  }
  std::vector<Eigen::Vector3d> out;
  for (int g = a + 1; g < b; ++g) {
    out.push_back(CubicHermite(pa, va, pb, vb, (g - a) / span));
  }
  return out;
}

}  // namespace hamilton::gap_fill
