// The integrators' vectorised per-body loops (engines/Integrator.hpp: chunks of one mass as one
// flat loop over their components, with or without blocked components; other chunks body by body)
// against the steps written out per body and component in the same operations (docs/model.md
// §6): bit for bit, on a lattice with a chunk of each layout.
#include "TestScene.hpp"
#include "core/Rng.hpp"
#include "engines/Collider.hpp"
#include <bit>
#include <catch2/catch.hpp>

using namespace spall;

namespace {
std::unique_ptr<Scene> block(const std::string& integrator) {
  auto s = test::sceneFromIni(R"(
[lattice]
size = 1392e-9 1392e-9 1044e-9
radius = 58e-9
[engines]
list = collider bond_force hertz_law local_damper )" +
                                  integrator + "\n",
                              false);
  Bodies& b = s->bodies;
  REQUIRE(b.size() > 1200);
  Rng rng(5);
  for (std::size_t n = 0; n < b.size(); ++n)
    for (int k = 0; k < 3; ++k) {
      b.x[n][k] += 2e-10 * (2 * rng.uniform() - 1);
      b.v[n][k] = 2 * rng.uniform() - 1;
    }
  for (std::size_t n = 600; n < 640; ++n) b.blocked[n] = static_cast<std::uint8_t>(n % 8);
  b.m[1100] *= 1.5;
  s->setup();
  return s;
}

// Component k of body n's acceleration, 0 where blocked (engines/Integrator.hpp).
double acceleration(const Bodies& b, const std::vector<Vec3>& f, std::size_t n, int k) {
  return (b.blocked[n] >> k & 1u) ? 0.0 : f[n][k] / b.m[n];
}

void requireSame(const std::vector<Vec3>& got, const std::vector<Vec3>& want) {
  for (std::size_t n = 0; n < got.size(); ++n)
    for (int k = 0; k < 3; ++k) {
      INFO("body " << n << " component " << k);
      REQUIRE(std::bit_cast<std::uint64_t>(got[n][k]) == std::bit_cast<std::uint64_t>(want[n][k]));
    }
}
} // namespace

TEST_CASE("RK4 step: the stage loops compute the classic RK4 sums per component, bitwise") {
  auto engine = block("rk4"), manual = block("rk4");
  engine->step();
  Scene& s = *manual;
  s.find<Collider>()->step(s);
  const Bodies& b = s.bodies;
  const std::size_t n = b.size();
  const double h = s.dt, t = s.time, c[4] = {0, 0.5, 0.5, 1};
  std::vector<Vec3> x = b.x, v = b.v, xt = x, vt = v, dx(n), dv(n), f;
  for (int stage = 0; stage < 4; ++stage) {
    s.evaluateForces(State{xt.data(), vt.data(), t + c[stage] * h}, f);
    const double next = stage < 3 ? c[stage + 1] * h : 0.0;
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        const double a = acceleration(b, f, i, k), vk = vt[i][k];
        if (stage == 0) dx[i][k] = v[i][k], dv[i][k] = a;
        if (stage == 1 || stage == 2) dx[i][k] += 2 * vk, dv[i][k] += 2 * a;
        if (stage == 3) {
          x[i][k] += h / 6 * (dx[i][k] + vk);
          v[i][k] += h / 6 * (dv[i][k] + a);
        } else {
          xt[i][k] = x[i][k] + next * vk;
          vt[i][k] = v[i][k] + next * a;
        }
      }
  }
  requireSame(engine->bodies.x, x);
  requireSame(engine->bodies.v, v);
}

TEST_CASE("velocity Verlet step: the kick loops compute kick-drift-kick per component, bitwise") {
  auto engine = block("velocity_verlet"), manual = block("velocity_verlet");
  engine->step();
  Scene& s = *manual;
  std::vector<Vec3> f;
  s.evaluateForces(State{s.bodies.x.data(), s.bodies.v.data(), s.time}, f); // as setup did
  s.find<Collider>()->step(s);
  Bodies& b = s.bodies;
  const double h = s.dt;
  auto kick = [&](bool drift) {
    for (std::size_t i = 0; i < b.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        b.v[i][k] += 0.5 * h * acceleration(b, f, i, k);
        if (drift) b.x[i][k] += h * b.v[i][k];
      }
  };
  kick(true);
  s.evaluateForces(State{b.x.data(), b.v.data(), s.time + h}, f);
  kick(false);
  requireSame(engine->bodies.x, b.x);
  requireSame(engine->bodies.v, b.v);
}
