// The per-body gather of central pair forces (core/CentralForces.hpp): its fixed slots (bodies
// with 1..6 pairs, padded with zero terms), its CSR path and the sparse gather (only the bodies
// with a pair) give bitwise the sums of a plain loop over each body's pairs in ascending order,
// for any thread count.
#include "core/CentralForces.hpp"
#include "core/Parallel.hpp"
#include "core/Rng.hpp"
#include <catch2/catch.hpp>
#include <cstring>
#include <vector>

using namespace spall;

namespace {
// The gather of pairs (a, b) over n bodies, slots and CSR path, against a plain per-body loop in
// pair order, bitwise, at 1 and 2 threads. Half the coefficients are an exact +0 or -0 (a Hertz
// candidate without overlap), and some forces start at exact zeros.
void checkGather(std::size_t n, const std::vector<Index>& a, const std::vector<Index>& b,
                 Rng& rng) {
  Csr byBody;
  byBody.build(n, a, b);
  std::vector<double> coef(a.size());
  for (double& c : coef) {
    const auto pick = rng.below(4);
    c = pick == 0 ? 0.0 : pick == 1 ? -0.0 : rng.uniform() - 0.5;
  }
  std::vector<Vec3> x(n), f0(n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = Vec3(rng.uniform(), rng.uniform(), rng.uniform());
    f0[k] = rng.below(3) == 0 ? Vec3::Zero() : Vec3(rng.uniform(), -rng.uniform(), 0.0);
  }
  std::vector<Vec3> expected = f0;
  for (std::size_t k = 0; k < n; ++k) {
    Vec3 sum = Vec3::Zero();
    for (auto e = byBody.start[k]; e < byBody.start[k + 1]; ++e) {
      const auto p = Csr::interaction(byBody.entry[e]);
      sum += coef[p] * (x[a[p] ^ b[p] ^ static_cast<Index>(k)] - x[k]);
    }
    expected[k] += sum;
  }
  CentralGather gather;
  gather.build(byBody, a.data(), b.data());
  SparseGather sparse;
  sparse.build(n, a, b);
  for (int threads : {1, 2}) {
    ThreadLimit limit(threads);
    std::vector<Vec3> slots = f0, csr = f0, few = f0;
    gather.add(byBody, a.data(), b.data(), coef.data(), x.data(), slots.data(), n);
    gatherCentralForces(byBody, a.data(), b.data(), coef.data(), x.data(), csr.data(), n);
    sparse.add(a.data(), b.data(), coef.data(), x.data(), few.data());
    CHECK(std::memcmp(slots.data(), expected.data(), n * sizeof(Vec3)) == 0);
    CHECK(std::memcmp(csr.data(), expected.data(), n * sizeof(Vec3)) == 0);
    CHECK(std::memcmp(few.data(), expected.data(), n * sizeof(Vec3)) == 0);
  }
}
} // namespace

TEST_CASE("the central-force gather gives bitwise the per-body sums in pair order") {
  Rng rng(11);
  std::vector<Index> a, b;
  SECTION("degrees 0 to about 18: slots, the CSR path and bodies without pairs") {
    constexpr std::size_t n = 400; // each body pairs with up to 9 later ones
    for (std::size_t k = 0; k + 1 < n; ++k)
      for (std::uint64_t m = rng.below(10); m > 0; --m)
        a.push_back(static_cast<Index>(k)),
            b.push_back(static_cast<Index>(k + 1 + rng.below(n - k - 1)));
    checkGather(n, a, b, rng);
  }
  SECTION("other ends near and beyond the slots' reach (3 (other - body) in 17 bits)") {
    constexpr std::size_t n = 60000;
    for (std::size_t k = 0; k < n; ++k)
      for (const std::size_t step : {std::size_t{1}, std::size_t{15000}, std::size_t{25000}})
        if (k + step < n && rng.below(2) == 0)
          a.push_back(static_cast<Index>(k)), b.push_back(static_cast<Index>(k + step));
    checkGather(n, a, b, rng);
  }
}
