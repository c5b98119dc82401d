// The bond law of MODEL §3 (thesis eqs. 4.10-4.14), checked against its closed-form values.
#include "TestScene.hpp"
#include "engines/BondForce.hpp"
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

using namespace spall;
using std::numbers::pi;

namespace {
// Two particles of radius 58 nm on a face bond; body 0 fixed, body 1 moves along x with a
// prescribed velocity (blocked x, so its motion is exact).
const char* kPairIni = R"(
[sphere.a]
group = particle
radius = 58e-9
position = 0 0 0
blocked = all
[sphere.b]
group = particle
radius = 58e-9
position = 116e-9 0 0
velocity = %g 0 0
blocked = all
[engines]
list = bond_force rk4
[rk4]
dt = %g
)";

std::unique_ptr<Scene> pair(double v, double dt) {
  char ini[1024];
  std::snprintf(ini, sizeof ini, kPairIni, v, dt);
  auto s = test::sceneFromIni(ini, false);
  s->bonds.add(0, 1, 116e-9);
  s->setup();
  return s;
}
} // namespace

TEST_CASE("bond constants follow eqs. 4.11 and 4.12 with the atomic bond length") {
  const Material m; // YSZ defaults: E 200 GPa, gamma 1.4 J/m^2, lambda 0.52 nm
  const BondLaw law = makeBondLaw(std::pow(116e-9, 2), m.E, m.gamma, m.lambda);
  const double sigma = std::sqrt(m.gamma * m.E / (2 * m.lambda));
  CHECK(sigma == Approx(16.4e9).epsilon(0.003));       // MODEL §3: sigma* ~ 16.4 GPa
  CHECK(law.delta == Approx(0.134e-9).epsilon(0.003)); // MODEL §3: delta ~ 0.134 nm
  CHECK(law.k0 == Approx(std::pow(116e-9, 2) * m.E / m.lambda).epsilon(1e-12)); // Hooke, eq. 4.9
  // Full separation releases A_B 2 sigma* delta / pi = A_B gamma (eq. 4.10 with gamma_B = gamma):
  // with eqs. 4.11-4.12 the product sigma* delta is pi gamma / 2, independent of lambda.
  CHECK(law.ruptureEnergy() / (std::pow(116e-9, 2) * m.gamma) == Approx(1).epsilon(1e-12));
}

TEST_CASE("the bond law's inlined sine matches std::sin on [0, pi]") {
  double worst = 0;
  for (int k = 0; k <= 100000; ++k) {
    const double x = pi * k / 100000;
    worst = std::max(worst, std::abs(sinZeroToPi(x) - std::sin(x)));
  }
  INFO("max abs difference " << worst);
  CHECK(worst < 4e-16);
  CHECK(sinZeroToPi(0) == 0.0);
}

TEST_CASE("bond force at u = delta/2 is A_B sigma*, zero past delta and after rupture") {
  auto s = pair(0, 1e-15);
  const auto* bf = s->find<BondForce>();
  const BondLaw& law = bf->law(0);
  std::vector<Vec3> f;
  auto forceAt = [&](double u) {
    s->bodies.x[1] = Vec3(116e-9 + u, 0, 0);
    s->evaluateForces(State{s->bodies.x.data(), s->bodies.v.data(), 0}, f);
    return -f[1].x(); // attraction pulls body 1 back towards body 0
  };
  CHECK(forceAt(law.delta / 2) == Approx(law.aSigma).epsilon(1e-12));
  CHECK(forceAt(-1e-12) == Approx(-law.k0 * 1e-12).epsilon(1e-9)); // linear compression, repulsive
  CHECK(forceAt(1.01 * law.delta) == 0.0);                         // within a step: no repulsion
  s->step();                                                       // commit: the bond breaks
  REQUIRE(s->bonds.intact[0] == 0);
  REQUIRE(s->ruptures.size() == 1);
  CHECK(forceAt(law.delta / 2) == 0.0); // broken for good
}

TEST_CASE("a slow pull of one bond does the work A_B 2 sigma* delta / pi") {
  // Pull at constant speed through the whole law in ~4000 steps; the work done on body 1 against
  // the bond, W = integral F du, is summed by the trapezoidal rule from the engine's force.
  const double delta = pair(0, 1e-15)->find<BondForce>()->law(0).delta;
  const double v = 1.0, dt = 1.2 * delta / v / 4000;
  auto s = pair(v, dt);
  const BondLaw& law = s->find<BondForce>()->law(0);
  std::vector<Vec3> f;
  auto force = [&] {
    s->evaluateForces(State{s->bodies.x.data(), s->bodies.v.data(), s->time}, f);
    return -f[1].x();
  };
  double work = 0, prev = force();
  while (s->bonds.intact[0]) {
    s->step();
    const double now = force();
    work += 0.5 * (prev + now) * v * dt;
    prev = now;
  }
  const double expected = law.aSigma * 2 * law.delta / pi;
  INFO("work " << work << " J vs " << expected << " J");
  CHECK(work == Approx(expected).epsilon(0.005));
}
