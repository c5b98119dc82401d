#include "engines/VelocityVerlet.hpp"
#include "core/Parallel.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "core/VectorClones.hpp"

namespace spall {

namespace {
// v += half a over the bodies [0, n) (arrays of 3 n doubles), then with Drift x += h v: a free
// function over restrict pointers, so that g++ vectorises it (core/VectorClones.hpp).
template <bool Drift>
[[gnu::noinline, SPALL_VECTOR_CLONES]] void
kick(std::size_t n, double half, double h, const double* __restrict f, const double* __restrict m,
     const std::uint8_t* __restrict blocked, double* __restrict v, double* __restrict x) {
  for (std::size_t i = 0; i < n; ++i)
#pragma GCC unroll 3
    for (unsigned k = 0; k < 3; ++k) {
      const std::size_t j = 3 * i + k;
      v[j] += half * acceleration(f[j], m[i], blocked[i], k);
      if constexpr (Drift) x[j] += h * v[j];
    }
}

template <bool Drift> void kickAll(Bodies& b, double h, const std::vector<Vec3>& f) {
  parallelRanges(
      b.size(),
      [&](std::size_t i, std::size_t end) {
        kick<Drift>(end - i, 0.5 * h, h, f[i].data(), &b.m[i], &b.blocked[i], b.v[i].data(),
                    b.x[i].data());
      },
      2048);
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
  kickAll<true>(b, h, b.f);
  s.evaluateForces(State{b.x.data(), b.v.data(), s.time + h}, f_);
  // The evaluation sees v_{n+1/2}, so weight h gives the midpoint rule: F.v_{n+1/2} h = F.dx.
  s.acceptEvaluation(h);
  kickAll<false>(b, h, f_);
}

SPALL_REGISTER_ENGINE(VelocityVerlet, "velocity_verlet",
                      "velocity Verlet integrator (second order)");

} // namespace spall
