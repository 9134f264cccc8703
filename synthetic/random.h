#pragma once
// Deterministic random numbers for synthetic scenes. The engine is std::mt19937_64, whose output
// the C++ standard fixes; the distributions are our own (the standard library's are implementation
// defined), so that one seed gives the same session on every platform.
//
// Each part of a scene draws from its own stream (Rng::Stream(seed, "rig")), so that changing how
// many numbers one part draws leaves the others unchanged.

#include <cmath>
#include <cstdint>
#include <random>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hamilton {

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}

  // A stream for one named part of a scene: the seed mixed with a hash of the name (FNV-1a, then
  // SplitMix64).
  static Rng Stream(uint64_t seed, std::string_view name) {
    uint64_t h = 1469598103934665603ull;
    for (char c : name) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    return Rng(SplitMix64(seed ^ SplitMix64(h)));
  }

  // Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Uniform integer in [0, n), n > 0 (the modulo bias is below 2^-40 for the n used here).
  int UniformInt(int n) { return static_cast<int>(engine_() % static_cast<uint64_t>(n)); }
  // True with probability p.
  bool Bernoulli(double p) { return Uniform() < p; }
  // Normal with mean 0 and standard deviation sigma (Box-Muller, both values used).
  double Gaussian(double sigma = 1.0) {
    if (has_spare_) {
      has_spare_ = false;
      return sigma * spare_;
    }
    double u1 = Uniform();
    while (u1 <= 0.0) u1 = Uniform();
    const double u2 = Uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * M_PI * u2);
    has_spare_ = true;
    return sigma * r * std::cos(2.0 * M_PI * u2);
  }
  Eigen::Vector2d Gaussian2(double sigma) {
    const double x = Gaussian(sigma);
    return Eigen::Vector2d(x, Gaussian(sigma));
  }
  // Poisson with mean `mean` (Knuth's method; for the small means of ghost counts).
  int Poisson(double mean) {
    const double limit = std::exp(-mean);
    int k = 0;
    double p = Uniform();
    while (p > limit) {
      ++k;
      p *= Uniform();
    }
    return k;
  }
  // A uniformly random unit vector.
  Eigen::Vector3d UnitVector() {
    const double z = Uniform(-1.0, 1.0);
    const double phi = Uniform(0.0, 2.0 * M_PI);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    return Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z);
  }
  // Fisher-Yates shuffle of a random-access range.
  template <typename Vector>
  void Shuffle(Vector* v) {
    for (int i = static_cast<int>(v->size()) - 1; i > 0; --i)
      std::swap((*v)[i], (*v)[UniformInt(i + 1)]);
  }

 private:
  static uint64_t SplitMix64(uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
  }

  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace hamilton
