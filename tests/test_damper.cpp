// Local non-viscous damping (docs/model.md §5, thesis eq. 4.18).
#include "TestScene.hpp"
#include "engines/LocalDamper.hpp"
#include <catch2/catch.hpp>

using namespace spall;

TEST_CASE("damped block: mechanical energy never rises, and the balance closes") {
  auto s = test::sceneFromIni(R"(
[lattice]
size = 696e-9 696e-9 696e-9
radius = 58e-9
[engines]
list = collider bond_force hertz_law local_damper rk4
[rk4]
dt_safety = 0.1
)",
                              false);
  Rng rng(3);
  for (auto& v : s->bodies.v)
    for (int k = 0; k < 3; ++k) v[k] = 2 * rng.uniform() - 1;
  s->setup();
  double prev = test::mechanicalEnergy(*s);
  const double e0 = prev;
  int rises = 0;
  for (int k = 0; k < 500; ++k) {
    s->step();
    const double e = test::mechanicalEnergy(*s);
    rises += e > prev * (1 + 1e-12);
    prev = e;
  }
  const EnergyLedger l = s->energy();
  INFO("energy " << e0 << " -> " << prev << ", damping " << l.dissipated.at("damping"));
  CHECK(rises == 0);
  CHECK(prev < 0.5 * e0);
  // Energy lost equals the work integrated by the damper (RK4 weights), to the scheme's accuracy.
  CHECK(prev + l.dissipated.at("damping") == Approx(e0).epsilon(1e-3));
}

TEST_CASE("a body with no net force keeps its velocity under damping") {
  auto s = test::sceneFromIni(R"(
[sphere.a]
group = particle
radius = 1e-7
velocity = 1 -2 3
[engines]
list = local_damper rk4
[rk4]
dt = 1e-12
)");
  for (int k = 0; k < 100; ++k) s->step();
  CHECK(s->bodies.v[0] == Vec3(1, -2, 3));
  CHECK(s->bodies.x[0].isApprox(Vec3(1, -2, 3) * s->time, 1e-12));
}
