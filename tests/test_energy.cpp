// Energy conservation of the undamped bonded block (docs/model.md §3, §4, §6): kinetic + bond +
// contact. RK4 damps an oscillation of frequency w by ~ (w dt)^6 / 144 of its energy per step, so
// over a fixed number of steps the energy error falls ~64x when dt halves; velocity Verlet
// conserves a shadow energy, so its error stays bounded and falls ~4x (second order).
#include "TestScene.hpp"
#include "engines/Integrator.hpp"
#include <catch2/catch.hpp>
#include <cmath>

using namespace spall;

namespace {
// A dense 6x6x6 bonded block with random velocities of up to 0.5 m/s (bonds stay far from
// rupture), no damping, no fixed bodies. dt = fraction * dt_crit.
std::unique_ptr<Scene> block(const std::string& integrator, double fraction) {
  char ini[512];
  std::snprintf(ini, sizeof ini, R"(
[lattice]
size = 696e-9 696e-9 696e-9
radius = 58e-9
[engines]
list = collider bond_force hertz_law %s
[%s]
dt_safety = %.17g
)",
                integrator.c_str(), integrator.c_str(), fraction);
  auto s = test::sceneFromIni(ini, false);
  Rng rng(7);
  for (auto& v : s->bodies.v)
    for (int k = 0; k < 3; ++k) v[k] = 0.5 * (2 * rng.uniform() - 1);
  s->setup();
  return s;
}

struct Drift {
  double final, max;
};
Drift relativeDrift(Scene& s, int steps) {
  const double e0 = test::mechanicalEnergy(s);
  double maxErr = 0;
  for (int k = 0; k < steps; ++k) {
    s.step();
    maxErr = std::max(maxErr, std::abs(test::mechanicalEnergy(s) - e0) / e0);
  }
  return {std::abs(test::mechanicalEnergy(s) - e0) / e0, maxErr};
}
} // namespace

TEST_CASE("undamped block keeps its energy within 1e-6 over 1000 RK4 steps at dt_crit / 30") {
  auto s = block("rk4", 1.0 / 30);
  REQUIRE(s->bonds.size() == 3 * 36 * 5 + 6 * 6 * 25 + 4 * 125); // 26-neighbour bonds of 6^3
  const Drift d = relativeDrift(*s, 1000);
  INFO("max relative energy error " << d.max);
  CHECK(d.max < 1e-6);
  CHECK(s->ruptures.empty());
}

TEST_CASE("RK4 energy error over a fixed number of steps scales like dt^6") {
  const double e1 = relativeDrift(*block("rk4", 1.0 / 4), 400).final;
  const double e2 = relativeDrift(*block("rk4", 1.0 / 8), 400).final;
  INFO("relative error at dt_crit/4: " << e1 << ", at dt_crit/8: " << e2 << ", ratio " << e1 / e2);
  CHECK(e1 / e2 > 40); // ideal 64; the Hertz d^(3/2) onset and mode mixing blur it
  CHECK(e1 / e2 < 90);
}

TEST_CASE("velocity Verlet: bounded, second-order energy error") {
  auto coarse = block("velocity_verlet", 1.0 / 8);
  const Drift a = relativeDrift(*coarse, 1000);
  const Drift b = relativeDrift(*coarse, 1000); // the next 1000 steps: no growth (bounded)
  const Drift fine = relativeDrift(*block("velocity_verlet", 1.0 / 16), 2000);
  INFO("max error first 1000 steps " << a.max << ", next 1000 " << b.max << ", at dt/2 "
                                     << fine.max);
  CHECK(b.max < 2 * a.max);
  CHECK(a.max / fine.max == Approx(4).epsilon(0.25));
}
