// engines/RuptureLimit: the squared-length threshold decides u = bondLength(d) - b0 > delta as
// bondLength does, bit for bit, also for lengths a few ulps around b0 + delta in any direction.
#include "core/Rng.hpp"
#include "engines/BondLaw.hpp"
#include "engines/RuptureLimit.hpp"
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

using namespace spall;

TEST_CASE("heldSquaredLength decides rupture as bondLength does") {
  Rng rng(5);
  std::size_t broken = 0, held = 0;
  for (int law = 0; law < 50; ++law) {
    const double b0 = 1e-7 * (0.5 + rng.uniform()), delta = b0 * 0.1 * rng.uniform();
    const double limit = heldSquaredLength(b0, delta);
    for (int k = 0; k < 2000; ++k) {
      // A random direction, length b0 + delta moved by up to 16 ulps.
      const double ux = 2 * rng.uniform() - 1, uy = 2 * rng.uniform() - 1,
                   uz = 2 * rng.uniform() - 1, norm = std::sqrt(ux * ux + uy * uy + uz * uz);
      const double len = (b0 + delta) * (1 + (rng.uniform() - 0.5) * 32 * 0x1p-52) / norm;
      const double dx = ux * len, dy = uy * len, dz = uz * len;
      const bool breaks = bondLength(dx, dy, dz) - b0 > delta;
      REQUIRE(breaks == (dx * dx + dy * dy + dz * dz > limit));
      ++(breaks ? broken : held);
    }
  }
  CHECK(broken > 10000); // both sides of the threshold are hit
  CHECK(held > 10000);
}

TEST_CASE("heldSquaredLength at its ends") {
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(heldSquaredLength(1.0, -2.0) == -1);    // breaks at s = 0
  CHECK(heldSquaredLength(1.0, inf) == inf);    // never breaks
  const double s = heldSquaredLength(2.0, 0.5); // the last s that holds, the next one breaks
  CHECK(!(std::sqrt(s) - 2.0 > 0.5));
  CHECK(std::sqrt(std::nextafter(s, inf)) - 2.0 > 0.5);
}
