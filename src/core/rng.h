// Seeded random numbers: every random choice in domain-infer goes through one of these, so that a
// run is reproducible from its seed.
#pragma once

#include <cstdint>
#include <random>

namespace di {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  // Uniform integer in [lo, hi].
  std::int64_t uniform_int(std::int64_t lo, std::int64_t hi) {
    return std::uniform_int_distribution<std::int64_t>(lo, hi)(engine_);
  }
  // Uniform real in [lo, hi).
  double uniform(double lo = 0.0, double hi = 1.0) {
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }
  double normal(double mean, double stddev) {
    return std::normal_distribution<double>(mean, stddev)(engine_);
  }
  bool bernoulli(double p) { return std::bernoulli_distribution(p)(engine_); }
  // A new independent generator derived from this one (for sub-tasks that must not disturb it).
  Rng split() { return Rng(engine_()); }

  std::mt19937_64& engine() { return engine_; }

  // Same state: both will draw the same numbers.
  bool operator==(const Rng&) const = default;

 private:
  std::mt19937_64 engine_;
};

}  // namespace di
