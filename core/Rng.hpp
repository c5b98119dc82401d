#pragma once
// Project-defined random numbers (docs/model.md §2): the same seed gives the same sequence on every
// platform and standard library. Generator: xoshiro256** (Blackman & Vigna), seeded through
// SplitMix64. Bounded integers: Lemire's multiply-shift with rejection (exactly uniform).
#include <cstdint>
#include <vector>

namespace spall {

class Rng {
public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t next();
  std::uint64_t below(std::uint64_t n); // uniform in [0, n), n > 0
  double uniform();                     // uniform in [0, 1) with 53 random bits
  // Fisher-Yates shuffle of 0..n-1, drawing below(k+1) for k = n-1 down to 1.
  std::vector<std::uint32_t> permutation(std::uint32_t n);
  const std::uint64_t* state() const { return s_; } // 4 words
  void restore(const std::uint64_t* state) {
    for (int k = 0; k < 4; ++k) s_[k] = state[k];
  }

private:
  std::uint64_t s_[4];
};

} // namespace spall
