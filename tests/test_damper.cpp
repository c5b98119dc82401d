// Local non-viscous damping (docs/model.md §5, thesis eq. 4.18).
#include "TestScene.hpp"
#include "engines/LocalDamper.hpp"
#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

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

TEST_CASE("damping force and power per body: eq. 4.18 on damped, unblocked components, bitwise") {
  // Several reduce blocks (2048 bodies); undamped (projectile) and blocked bodies, zero velocity
  // components and signed zero forces among them in the first half; the second half all damped
  // (LocalDamper's flat loop), with blocked bodies in its first 1000.
  Scene s;
  const GroupId projectile = *s.bodies.groups.find("projectile");
  Rng rng(7);
  auto draw = [&](int n, int zeroEvery) {
    Vec3 u;
    for (int k = 0; k < 3; ++k)
      u[k] = (n + k) % zeroEvery == 0 ? (k ? -0.0 : 0.0) : 2 * rng.uniform() - 1;
    return u;
  };
  std::vector<Vec3> f;
  for (int n = 0; n < 5000; ++n) {
    BodySpec b;
    b.mass = b.radius = 1;
    b.group = n < 2500 && n % 7 == 0 ? projectile : GroupId{0};
    const bool blocked = n < 2500 ? n % 3 == 0 : n < 3500 && n % 5 == 0;
    b.blocked = static_cast<std::uint8_t>(blocked ? n % 8 : kFreeDof);
    b.v = draw(n, 11);
    s.bodies.add(b);
    f.push_back(draw(n, 13));
  }
  Config c = Config::fromString("[local_damper]\nalpha = 0.7\n", "test");
  Params p(c, "local_damper");
  LocalDamper damper(p);
  std::vector<Vec3> want = f;
  std::vector<double> power(f.size(), 0.0);
  for (std::size_t n = 0; n < f.size(); ++n) {
    if (s.bodies.group[n] == projectile) continue;
    Vec3 fd;
    for (int k = 0; k < 3; ++k) {
      const double v = s.bodies.v[n][k];
      fd[k] =
          (s.bodies.blocked[n] >> k & 1u) ? 0.0 : -0.7 * ((v > 0) - (v < 0)) * std::abs(f[n][k]);
    }
    want[n] += fd;
    power[n] = fd.dot(s.bodies.v[n]);
  }
  damper.addForces(s, State{s.bodies.x.data(), s.bodies.v.data(), 0.0}, f.data());
  for (std::size_t n = 0; n < f.size(); ++n)
    for (int k = 0; k < 3; ++k) {
      INFO("body " << n << " component " << k);
      REQUIRE(std::bit_cast<std::uint64_t>(f[n][k]) == std::bit_cast<std::uint64_t>(want[n][k]));
    }
  damper.acceptEvaluation(1.0);
  EnergyLedger l;
  damper.reportEnergy(s, l);
  // The sum: each 2048-body leaf of the deterministic reduce in body order, the leaves in its tree.
  const double sum = tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, f.size(), 2048), 0.0,
      [&](const auto& r, double p) {
        for (std::size_t n = r.begin(); n < r.end(); ++n) p += power[n];
        return p;
      },
      std::plus<>());
  CHECK(sum < 0);
  CHECK(std::bit_cast<std::uint64_t>(-l.dissipated.at("damping")) ==
        std::bit_cast<std::uint64_t>(sum));
}
