// Same input and seed give bitwise-identical results for any thread count (docs/model.md §12), also
// while bonds break.
#include "TestScene.hpp"
#include "core/Parallel.hpp"
#include <catch2/catch.hpp>
#include <cstring>

using namespace spall;

namespace {
struct Outcome {
  std::vector<Vec3> x, v;
  Ruptures ruptures;
};

Outcome run(int threads) {
  ThreadLimit limit(threads);
  REQUIRE(ThreadLimit::active() == threads);
  auto s = test::sceneFromIni(R"(
[lattice]
size = 1.856e-6 1.856e-6 0.928e-6
radius = 58e-9
porosity = 0.15
[engines]
list = boundary_conditions collider bond_force hertz_law local_damper rk4
[boundary_conditions]
fix = bottom
)",
                              false, 5);
  // Violent random velocities (300 m/s) make many bonds exceed delta.
  Rng rng(11);
  for (auto& v : s->bodies.v)
    for (int k = 0; k < 3; ++k) v[k] = 300 * (2 * rng.uniform() - 1);
  s->setup();
  for (int k = 0; k < 300; ++k) s->step();
  return {s->bodies.x, s->bodies.v, s->ruptures};
}

bool sameBits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}
} // namespace

TEST_CASE("1 and 2 threads give bitwise-identical positions, velocities and rupture logs") {
  const Outcome one = run(1), two = run(2);
  INFO("ruptures: " << one.ruptures.size());
  REQUIRE(one.ruptures.size() > 100);
  CHECK(sameBits(one.x, two.x));
  CHECK(sameBits(one.v, two.v));
  REQUIRE(one.ruptures.size() == two.ruptures.size());
  for (std::size_t k = 0; k < one.ruptures.size(); ++k) {
    CHECK(one.ruptures[k].bond == two.ruptures[k].bond);
    CHECK(one.ruptures.step(k) == two.ruptures.step(k));
    CHECK(std::memcmp(one.ruptures[k].midpoint.data(), two.ruptures[k].midpoint.data(),
                      sizeof(Vec3)) == 0);
  }
}
