#pragma once
// Zero-lag Butterworth low-pass filtering as SciPy does it: the digital filter of
// scipy.signal.butter(N, Wn) (analogue prototype poles, prewarped cutoff, bilinear transform; b/a
// coefficients) applied forward and backward as scipy.signal.filtfilt with its default padding
// (odd extension of padlen = 3 * max(len(a), len(b)) samples at each end) and its initial
// conditions (lfilter_zi scaled by the first sample of the padded signal, forward and backward).
// tests/reconstruct/butterworth_test.cpp checks both against SciPy 1.10 to 1e-9.
//
// Forward and backward doubles the order and squares the gain: butter(2, ...) applied this way is
// Winter's fourth-order zero-lag filter, its -3 dB point at about 0.80 of the design cutoff
// (see docs/filters.md).

#include <string>
#include <vector>

namespace hamilton {

// Digital IIR filter coefficients, a[0] = 1: y[n] = sum_k b[k] x[n-k] - sum_{k>0} a[k] y[n-k].
struct IirFilter {
  std::vector<double> b, a;
};

// scipy.signal.butter(order, cutoff_hz / (rate_hz / 2)): a low-pass Butterworth of `order` poles.
// Throws std::invalid_argument unless order is 1..10 and 0 < cutoff_hz < rate_hz / 2.
IirFilter DesignButterworthLowPass(int order, double cutoff_hz, double rate_hz);

// scipy.signal.lfilter_zi(b, a): the state of the transposed direct form II for a unit step in
// its steady state (size max(len(a), len(b)) - 1).
std::vector<double> LfilterZi(const IirFilter& filter);

// scipy.signal.lfilter(b, a, x, zi=zi): transposed direct form II, `state` updated in place.
std::vector<double> Lfilter(const IirFilter& filter, const std::vector<double>& x,
                            std::vector<double>* state);

// SciPy's default filtfilt padding: 3 * max(len(a), len(b)) samples.
int FiltFiltDefaultPadding(const IirFilter& filter);

// scipy.signal.filtfilt(b, a, x, padtype="odd", padlen=padlen); padlen < 0: the default. Throws
// std::invalid_argument when x.size() <= padlen (SciPy's ValueError).
std::vector<double> FiltFilt(const IirFilter& filter, const std::vector<double>& x,
                             int padlen = -1);

}  // namespace hamilton
