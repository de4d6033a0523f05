#pragma once
/// Reproducible random numbers: std::mt19937_64 (its output sequence is fixed by the standard)
/// with our own mappings to ranges, because the standard distributions are
/// implementation-defined. Drive i of a run with base seed S uses seed S + i.

#include <cstdint>
#include <random>

#include "sim/scenario/scenario.hpp"

namespace mpcb::sim {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1): the top 53 bits of one draw.
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi] (hi itself has probability 0 unless lo == hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  double uniform(const Range& r) { return uniform(r.min, r.max); }
  /// Uniform integer in [lo, hi], by rejection (exactly uniform).
  int integer(int lo, int hi) {
    const std::uint64_t n = static_cast<std::uint64_t>(hi - lo) + 1;
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t x;
    do x = engine_(); while (x >= limit);
    return lo + static_cast<int>(x % n);
  }
  int integer(const IntRange& r) { return integer(r.min, r.max); }
  bool bernoulli(double p) { return unit() < p; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace mpcb::sim
