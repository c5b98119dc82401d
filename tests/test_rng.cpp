// The project's own random numbers (docs/model.md §2).
#include "core/Rng.hpp"
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

using spall::Rng;

TEST_CASE("seeding follows SplitMix64 (reference value of Vigna's splitmix64.c)") {
  // xoshiro's state words are successive SplitMix64 outputs; for seed 0 the first is published.
  Rng r(0);
  CHECK(r.state()[0] == 0xe220a8397b1dcdafull);
}

TEST_CASE("permutations are permutations and reproducible") {
  auto p = Rng(9).permutation(1000);
  CHECK(p == Rng(9).permutation(1000));
  CHECK(p != Rng(10).permutation(1000));
  std::sort(p.begin(), p.end());
  for (std::uint32_t k = 0; k < 1000; ++k) CHECK(p[k] == k);
}

TEST_CASE("bounded integers are uniform (chi-square, 5 dof)") {
  Rng r(1);
  const int n = 60000;
  int counts[6] = {};
  for (int k = 0; k < n; ++k) ++counts[r.below(6)];
  double chi2 = 0;
  for (int c : counts) chi2 += std::pow(c - n / 6.0, 2) / (n / 6.0);
  CHECK(chi2 < 20.5); // p = 0.001 critical value for 5 degrees of freedom
}
