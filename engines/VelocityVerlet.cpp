#include "engines/VelocityVerlet.hpp"
#include "core/Parallel.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "core/VectorClones.hpp"

namespace spall {

namespace {
// v += half a over the bodies [0, n) (arrays of 3 n doubles), then with Drift x += h v; flat
// layouts: the bodies share the mass m[0], so the loop runs over the 3 n components alone
// (BodyChunks), with the same operations, the blocked bits taken from blocked3. A free function
// over restrict pointers, so that g++ vectorises it (core/VectorClones.hpp).
template <bool Drift, Layout L>
[[gnu::noinline, SPALL_VECTOR_CLONES]] void
kick(std::size_t n, double half, double h, const double* __restrict f, const double* __restrict m,
     const std::uint8_t* __restrict blocked, const std::uint8_t* __restrict blocked3,
     double* __restrict v, double* __restrict x) {
  auto update = [&](std::size_t j, double a) {
    v[j] += half * a;
    if constexpr (Drift) x[j] += h * v[j];
  };
  if constexpr (L == Layout::PerBody)
    for (std::size_t i = 0; i < n; ++i)
#pragma GCC unroll 3
      for (unsigned k = 0; k < 3; ++k)
        update(3 * i + k, acceleration(f[3 * i + k], m[i], blocked[i], k));
  else {
    const double mass = m[0];
    for (std::size_t j = 0; j < 3 * n; ++j) update(j, flatAcceleration<L>(f[j], mass, blocked3, j));
  }
}

// refresh: the step's first loop (BodyChunks::forEach).
template <bool Drift>
void kickAll(Bodies& b, BodyChunks& chunks, double h, const std::vector<Vec3>& f) {
  chunks.forEach(b, Drift, [&](std::size_t i, std::size_t n, auto layout, auto* bits) {
    kick<Drift, layout>(n, 0.5 * h, h, f[i].data(), &b.m[i], &b.blocked[i], bits, b.v[i].data(),
                        b.x[i].data());
  });
}
} // namespace

void VelocityVerlet::setup(Scene& s) {
  Integrator::setup(s);
  s.evaluateForces(State{s.bodies.x.data(), s.bodies.v.data(), s.time}, f_);
}

void VelocityVerlet::step(Scene& s) {
  Bodies& b = s.bodies;
  const double h = s.dt;
  b.f.swap(f_); // the output force; f_ is overwritten by the evaluation below
  kickAll<true>(b, chunks_, h, b.f);
  s.evaluateForces(State{b.x.data(), b.v.data(), s.time + h}, f_);
  // The evaluation sees v_{n+1/2}, so weight h gives the midpoint rule: F.v_{n+1/2} h = F.dx.
  s.acceptEvaluation(h);
  kickAll<false>(b, chunks_, h, f_);
}

SPALL_REGISTER_ENGINE(VelocityVerlet, "velocity_verlet",
                      "velocity Verlet integrator (second order)");

} // namespace spall
