#include "engines/VelocityVerlet.hpp"
#include "core/Parallel.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"

namespace spall {

void VelocityVerlet::setup(Scene& s) {
  Integrator::setup(s);
  s.evaluateForces(State{s.bodies.x.data(), s.bodies.v.data(), s.time}, f_);
}

void VelocityVerlet::step(Scene& s) {
  Bodies& b = s.bodies;
  const double h = s.dt;
  b.f.swap(f_); // the output force; f_ is overwritten by the evaluation below
  const auto& fn = b.f;
  parallelFor(
      b.size(),
      [&](std::size_t i) {
        b.v[i] += 0.5 * h * acceleration(fn[i], b.m[i], b.blocked[i]);
        b.x[i] += h * b.v[i];
      },
      2048);
  s.evaluateForces(State{b.x.data(), b.v.data(), s.time + h}, f_);
  // The evaluation sees v_{n+1/2}, so weight h gives the midpoint rule: F.v_{n+1/2} h = F.dx.
  s.acceptEvaluation(h);
  parallelFor(
      b.size(),
      [&](std::size_t i) { b.v[i] += 0.5 * h * acceleration(f_[i], b.m[i], b.blocked[i]); }, 2048);
}

SPALL_REGISTER_ENGINE(VelocityVerlet, "velocity_verlet",
                      "velocity Verlet integrator (second order)");

} // namespace spall
