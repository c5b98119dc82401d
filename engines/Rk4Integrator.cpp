#include "engines/Rk4Integrator.hpp"
#include "core/Parallel.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include <type_traits>

namespace spall {

void Rk4Integrator::step(Scene& s) {
  Bodies& b = s.bodies;
  const std::size_t n = b.size();
  const double h = s.dt, t = s.time, h6 = h / 6;
  xt_.resize(n), vt_.resize(n), dx_.resize(n), dv_.resize(n), f_.resize(n);
  // Stage k: evaluate at (x_k, v_k, t + c_k h); weight w_k into the sums; next stage at c_{k+1}.
  // Stage 1 is the committed state itself and its force is the step's output force (b.f), so
  // nothing is copied; its sums start from its slopes (exact: 0 + 1 y = y); stage 4 commits
  // without storing its sums. The stage is a template argument: no per-body branch on it.
  constexpr double c[4] = {0, 0.5, 0.5, 1}, w[4] = {1, 2, 2, 1};
  auto stage = [&](auto stageIndex) {
    constexpr int k = decltype(stageIndex)::value;
    const Vec3* v = k ? vt_.data() : b.v.data();
    std::vector<Vec3>& f = k ? f_ : b.f;
    s.evaluateForces(State{k ? xt_.data() : b.x.data(), v, t + c[k] * h}, f);
    s.acceptEvaluation(w[k] * h / 6);
    const double next = k < 3 ? c[k + 1] * h : 0.0;
    parallelFor(
        n,
        [&](std::size_t i) {
          const Vec3 a = acceleration(f[i], b.m[i], b.blocked[i]), vk = v[i];
          if constexpr (k == 3) { // commit
            b.x[i] += h6 * (dx_[i] + w[k] * vk);
            b.v[i] += h6 * (dv_[i] + w[k] * a);
          } else {
            if constexpr (k == 0)
              dx_[i] = vk, dv_[i] = a;
            else
              dx_[i] += w[k] * vk, dv_[i] += w[k] * a;
            xt_[i] = b.x[i] + next * vk; // uses this stage's velocity before it is replaced
            vt_[i] = b.v[i] + next * a;
          }
        },
        2048);
  };
  stage(std::integral_constant<int, 0>{}), stage(std::integral_constant<int, 1>{});
  stage(std::integral_constant<int, 2>{}), stage(std::integral_constant<int, 3>{});
}

SPALL_REGISTER_ENGINE(Rk4Integrator, "rk4",
                      "classic fourth-order Runge-Kutta integrator (docs/model.md §6)");

} // namespace spall
