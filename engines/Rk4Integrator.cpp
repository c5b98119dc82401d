#include "engines/Rk4Integrator.hpp"
#include "core/Parallel.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"

namespace spall {

void Rk4Integrator::step(Scene& s) {
  Bodies& b = s.bodies;
  const std::size_t n = b.size();
  const double h = s.dt, t = s.time;
  xt_ = b.x, vt_ = b.v;
  dx_.assign(n, Vec3::Zero()), dv_.assign(n, Vec3::Zero());
  // Stage k: evaluate at (xt, vt, t + c_k h); weight w_k into the sums; next stage at c_{k+1}.
  constexpr double c[4] = {0, 0.5, 0.5, 1}, w[4] = {1, 2, 2, 1};
  for (int k = 0; k < 4; ++k) {
    s.evaluateForces(State{xt_.data(), vt_.data(), t + c[k] * h}, f_);
    s.acceptEvaluation(w[k] * h / 6);
    if (k == 0) b.f = f_;
    const double next = k < 3 ? c[k + 1] * h : 0.0;
    parallelFor(
        n,
        [&](std::size_t i) {
          const Vec3 a = acceleration(f_[i], b.m[i], b.blocked[i]);
          dx_[i] += w[k] * vt_[i];
          dv_[i] += w[k] * a;
          if (k == 3) return;              // no next stage
          xt_[i] = b.x[i] + next * vt_[i]; // uses this stage's velocity before it is replaced
          vt_[i] = b.v[i] + next * a;
        },
        2048);
  }
  parallelFor(
      n,
      [&](std::size_t i) {
        b.x[i] += h / 6 * dx_[i];
        b.v[i] += h / 6 * dv_[i];
      },
      2048);
}

SPALL_REGISTER_ENGINE(Rk4Integrator, "rk4",
                      "classic fourth-order Runge-Kutta integrator (MODEL §6)");

} // namespace spall
