#include "engines/Rk4Integrator.hpp"
#include "core/Parallel.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "core/VectorClones.hpp"

namespace spall {

namespace {
// The loop after stage K's evaluation over the bodies [0, n) (arrays of 3 n doubles, x y z per
// body), a = f / m the stage's acceleration, (xt, vt) the stage state, (dx, dv) the weighted sums:
// stages 0-2 set the next stage's state (x, v) + next (v_K, a); stage 1 starts the sums with
// stage 0's slopes (v, a0 from f0, the step's output force, unchanged since; exact as the former
// sums that started at (v, a0)), stage 2 adds to them, both with weight 2; stage 3 commits (x, v)
// += h/6 (sums + (vt, a)). The operations of the former per-body Eigen loop, in its order; stage
// 0 writes no sums (6 of its 16 arrays' traffic). Flat layouts: the bodies share the mass m[0],
// so the loop runs over the 3 n components alone (BodyChunks), with the same operations, the
// blocked bits taken from blocked3. A free function over restrict pointers, so that g++
// vectorises it (core/VectorClones.hpp).
template <int K, Layout L>
[[gnu::noinline, SPALL_VECTOR_CLONES]] void
stageLoop(std::size_t n, double next, double h6, const double* __restrict f0,
          const double* __restrict f, const double* __restrict m,
          const std::uint8_t* __restrict blocked, const std::uint8_t* __restrict blocked3,
          double* __restrict x, double* __restrict v, double* __restrict dx, double* __restrict dv,
          double* __restrict xt, double* __restrict vt) {
  auto update = [&](std::size_t j, auto acceleration) {
    const double a = acceleration(f[j]), vk = K == 0 ? v[j] : vt[j];
    if constexpr (K == 3) {
      x[j] += h6 * (dx[j] + vk);
      v[j] += h6 * (dv[j] + a);
    } else {
      if constexpr (K == 1)
        dx[j] = v[j] + 2 * vk, dv[j] = acceleration(f0[j]) + 2 * a;
      else if constexpr (K == 2)
        dx[j] += 2 * vk, dv[j] += 2 * a;
      xt[j] = x[j] + next * vk;
      vt[j] = v[j] + next * a;
    }
  };
  if constexpr (L == Layout::PerBody)
    for (std::size_t i = 0; i < n; ++i)
#pragma GCC unroll 3
      for (unsigned k = 0; k < 3; ++k)
        update(3 * i + k, [=](double fj) { return acceleration(fj, m[i], blocked[i], k); });
  else {
    const double mass = m[0];
    for (std::size_t j = 0; j < 3 * n; ++j)
      update(j, [=](double fj) { return flatAcceleration<L>(fj, mass, blocked3, j); });
  }
}
} // namespace

void Rk4Integrator::step(Scene& s) {
  Bodies& b = s.bodies;
  const std::size_t n = b.size();
  const double h = s.dt, t = s.time, h6 = h / 6;
  xt_.resize(n), vt_.resize(n), dx_.resize(n), dv_.resize(n), f_.resize(n);
  // Stage k: evaluate at (x_k, v_k, t + c_k h); weight w_k into the sums; next stage at c_{k+1}.
  // Stage 0 is the committed state itself and its force is the step's output force (b.f), so
  // nothing is copied. The stage is a template argument: no per-body branch on it.
  constexpr double c[4] = {0, 0.5, 0.5, 1}, w[4] = {1, 2, 2, 1};
  auto stage = [&](auto stageIndex) {
    constexpr int k = decltype(stageIndex)::value;
    std::vector<Vec3>& f = k ? f_ : b.f;
    s.evaluateForces(State{k ? xt_.data() : b.x.data(), k ? vt_.data() : b.v.data(), t + c[k] * h},
                     f);
    s.acceptEvaluation(w[k] * h / 6);
    const double next = k < 3 ? c[k + 1] * h : 0.0;
    auto at = [](std::vector<Vec3>& a, std::size_t i) { return a[i].data(); };
    chunks_.forEach(b, k == 0, [&](std::size_t i, std::size_t count, auto layout, auto* bits) {
      stageLoop<k, layout>(count, next, h6, at(b.f, i), at(f, i), &b.m[i], &b.blocked[i], bits,
                           at(b.x, i), at(b.v, i), at(dx_, i), at(dv_, i), at(xt_, i), at(vt_, i));
    });
  };
  stage(std::integral_constant<int, 0>{}), stage(std::integral_constant<int, 1>{});
  stage(std::integral_constant<int, 2>{}), stage(std::integral_constant<int, 3>{});
}

SPALL_REGISTER_ENGINE(Rk4Integrator, "rk4",
                      "classic fourth-order Runge-Kutta integrator (docs/model.md §6)");

} // namespace spall
