// RK4 convergence order on a single-bond oscillator in the linear range (docs/model.md §6). Body 1
// (mass m) is bonded to a fixed body 0 and starts displaced by u0 << delta, so x(t) = u0 cos(w t)
// with w = sqrt(k0 / m) (the sine law's slope at 0 is k0 and its cubic term is (pi u0/delta)^2/6 ~
// 2e-8 relative here). The global error of a fourth-order method falls 16x when dt halves.
#include "TestScene.hpp"
#include "engines/BondForce.hpp"
#include <catch2/catch.hpp>
#include <cmath>

using namespace spall;

namespace {
double errorAfterTenPeriods(const std::string& integrator, double omegaDt) {
  const double m = 1e-17;
  const Material ysz;
  // The engine's default reading (pair distance): L = b0 = 116 nm.
  const BondLaw law = makeBondLaw(std::pow(116e-9, 2), ysz.E, ysz.gamma, 116e-9);
  const double w = std::sqrt(law.k0 / m), u0 = 1e-4 * law.delta;
  char ini[1024];
  std::snprintf(ini, sizeof ini, R"(
[sphere.a]
group = particle
radius = 58e-9
blocked = all
mass = %g
[sphere.b]
group = particle
radius = 58e-9
position = %.17g 0 0
blocked = y z
mass = %g
[engines]
list = bond_force %s
[%s]
dt = %.17g
)",
                m, 116e-9 + u0, m, integrator.c_str(), integrator.c_str(), omegaDt / w);
  auto s = test::sceneFromIni(ini, false);
  s->bonds.add(0, 1, 116e-9);
  s->setup();
  const auto steps = std::lround(10 * 2 * 3.141592653589793 / omegaDt);
  for (long k = 0; k < steps; ++k) s->step();
  // Phase-space error (position and velocity / w), so phase and amplitude errors both count.
  const double ex = s->bodies.x[1].x() - 116e-9 - u0 * std::cos(w * s->time);
  const double ev = s->bodies.v[1].x() + u0 * w * std::sin(w * s->time);
  return std::hypot(ex, ev / w) / u0;
}
} // namespace

TEST_CASE("RK4 is fourth order: halving dt cuts the error 16x") {
  const double e1 = errorAfterTenPeriods("rk4", 0.2), e2 = errorAfterTenPeriods("rk4", 0.1);
  const double ratio = e1 / e2;
  INFO("error at w dt = 0.2: " << e1 << ", at 0.1: " << e2 << ", ratio " << ratio);
  CHECK(ratio == Approx(16).epsilon(0.10));
}

TEST_CASE("velocity Verlet is second order: halving dt cuts the error 4x") {
  const double e1 = errorAfterTenPeriods("velocity_verlet", 0.2),
               e2 = errorAfterTenPeriods("velocity_verlet", 0.1);
  const double ratio = e1 / e2;
  INFO("error at w dt = 0.2: " << e1 << ", at 0.1: " << e2 << ", ratio " << ratio);
  CHECK(ratio == Approx(4).epsilon(0.10));
}
