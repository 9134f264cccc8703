#include "reconstruct/butterworth.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace hamilton {
namespace {

// tests/data/butterworth_scipy.json: scipy.signal.butter, lfilter_zi and filtfilt (SciPy 1.10.1)
// on a synthetic signal and a real heel trajectory (metres); tests/data/make_butterworth_scipy.py.
nlohmann::json ScipyCases() {
  std::ifstream in(std::string(HAMILTON_TEST_DATA) + "/butterworth_scipy.json");
  EXPECT_TRUE(in.good()) << "tests/data/butterworth_scipy.json is missing";
  return nlohmann::json::parse(in)["cases"];
}

double MaxDifference(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

TEST(Butterworth, DesignMatchesScipyButter) {
  const nlohmann::json cases = ScipyCases();
  ASSERT_GE(cases.size(), 12u);
  for (const nlohmann::json& c : cases) {
    const IirFilter filter = DesignButterworthLowPass(c["order"], c["cutoff_hz"], c["rate_hz"]);
    EXPECT_LT(MaxDifference(filter.b, c["b"].get<std::vector<double>>()), 1e-12) << c["name"];
    EXPECT_LT(MaxDifference(filter.a, c["a"].get<std::vector<double>>()), 1e-12) << c["name"];
    EXPECT_LT(MaxDifference(LfilterZi(filter), c["zi"].get<std::vector<double>>()), 1e-10)
        << c["name"];
  }
}

TEST(Butterworth, FiltFiltMatchesScipyTo1e9) {
  for (const nlohmann::json& c : ScipyCases()) {
    const IirFilter filter = DesignButterworthLowPass(c["order"], c["cutoff_hz"], c["rate_hz"]);
    const std::vector<double> y = FiltFilt(filter, c["x"].get<std::vector<double>>(), c["padlen"]);
    EXPECT_LT(MaxDifference(y, c["y"].get<std::vector<double>>()), 1e-9) << c["name"];
  }
}

TEST(Butterworth, DefaultPaddingIsScipys) {
  // SciPy 1.10 filtfilt: padlen = 3 * max(len(a), len(b)); order 2 has three coefficients each.
  const IirFilter filter = DesignButterworthLowPass(2, 6.0, 100.0);
  EXPECT_EQ(FiltFiltDefaultPadding(filter), 9);
  EXPECT_THROW(FiltFilt(filter, std::vector<double>(9, 1.0)), std::invalid_argument);
  // A constant passes unchanged (unit DC gain, steady-state initial conditions).
  for (double v : FiltFilt(filter, std::vector<double>(10, 2.5))) EXPECT_NEAR(v, 2.5, 1e-12);
}

TEST(Butterworth, ZeroLagAndGainAtCutoff) {
  // Forward-backward: the gain is |H|^2, 0.5 at the design cutoff, and there is no phase lag.
  const double rate = 1000.0, cutoff = 50.0;
  const IirFilter filter = DesignButterworthLowPass(2, cutoff, rate);
  std::vector<double> x(4000);
  for (size_t i = 0; i < x.size(); ++i) x[i] = std::sin(2.0 * M_PI * cutoff * i / rate);
  const std::vector<double> y = FiltFilt(filter, x);
  for (size_t i = 1000; i < 3000; ++i) EXPECT_NEAR(y[i], 0.5 * x[i], 1e-6) << i;
}

TEST(Butterworth, RejectsBadDesigns) {
  EXPECT_THROW(DesignButterworthLowPass(0, 6.0, 100.0), std::invalid_argument);
  EXPECT_THROW(DesignButterworthLowPass(2, 50.0, 100.0), std::invalid_argument);
  EXPECT_THROW(DesignButterworthLowPass(2, 0.0, 100.0), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
