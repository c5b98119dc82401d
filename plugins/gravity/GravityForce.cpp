// Example plugin: a constant body force F = m g on every body of the chosen groups.
//
// This file is the template to copy for your own engine (docs/plugins.md). It shows:
//   * a ForceEngine: addForces() adds forces for a given, possibly trial, state and must be a
//     pure function of that state (the integrator may call it several times per step);
//   * parameters read through Params (typed, documented, defaults; unknown keys are an error);
//   * energy bookkeeping consistent with the integrator (acceptEvaluation + reportEnergy);
//   * a thread-count independent reduction (tbb::parallel_deterministic_reduce);
//   * checkpoint state (SPALL_ENGINE_STATE);
//   * the entry point spall_register_engines that the runner calls after dlopen.
//
// Scene file:   [engines] list = gravity velocity_verlet ...
//               [gravity] g = 0 0 -9.81        ; [m/s^2]
//                         groups = particle    ; body groups that feel it
// Load it with `run.plugins = /path/libspall_gravity.so` or `spall-run --plugin /path/...so`.
#include "core/Config.hpp"
#include "core/Engine.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "core/StateIO.hpp"
#include <functional>
#include <memory>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <vector>

namespace {

// Hidden visibility (CMakeLists.txt): only the entry point at the bottom is exported.
class GravityForce : public spall::ForceEngine {
public:
  // Every parameter is read here, once, from this engine's own section ([gravity] by default,
  // [NAME] for `gravity:NAME` in engines.list).
  explicit GravityForce(spall::Params& p)
      : g_(p.vec3("g", spall::Vec3(0, 0, -9.81), "gravitational acceleration [m/s^2]")),
        acts_(p.groupSet("groups", "all", "body groups that feel gravity")) {} // checks the names

  // An external load: Stage::Force (the default), so the damper (AfterForce) sees it.
  // Forces go into f[n], each body written only by its own index: no races, no atomics.
  void addForces(const spall::Scene& s, const spall::State& st, spall::Vec3* f) override {
    const auto& b = s.bodies;
    // Power sum F.v at this state, for the external work. A deterministic reduce splits the
    // range the same way for any thread count, so the sum is bitwise reproducible.
    lastPower_ = tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::size_t>(0, b.size(), 2048), 0.0,
        [&](const tbb::blocked_range<std::size_t>& r, double power) {
          for (std::size_t n = r.begin(); n != r.end(); ++n) {
            if (!acts_[b.group[n]]) continue;
            const spall::Vec3 fg = b.m[n] * g_;
            f[n] += fg;
            // A blocked component ignores forces (it keeps its prescribed velocity), so gravity
            // does no work on it.
            for (int k = 0; k < 3; ++k)
              if (!(b.blocked[n] & (1u << k))) power += fg[k] * st.v[n][k];
          }
          return power;
        },
        std::plus<>());
  }

  // The integrator calls this after each evaluation with the weight (seconds) that evaluation
  // carries in its update (h for velocity Verlet, h/6, h/3, h/3, h/6 for RK4), so the work is
  // integrated with the integrator's own quadrature.
  void acceptEvaluation(double weightSeconds) override { work_ += weightSeconds * lastPower_; }

  // Work done on the system by this load [J]; the energy balance subtracts it.
  void reportEnergy(const spall::Scene&, spall::EnergyLedger& l) const override {
    l.externalWork["gravity"] += work_;
  }

  // A constant force has no stiffness: addStiffness() keeps its default (adds nothing), and it
  // does not depend on velocity: addDampingRate() keeps its default too.

  // State that changes during the run, saved in checkpoints so that --resume continues exactly.
  SPALL_ENGINE_STATE(work_)

private:
  spall::Vec3 g_;
  std::vector<std::uint8_t> acts_; // by GroupId (core/BodyGroups.hpp)
  double lastPower_ = 0;           // sum F.v of the last evaluation [W]
  double work_ = 0;                // integrated external work [J]
};

} // namespace

// The entry point: extern "C" with default visibility (SPALL_PLUGIN_EXPORT). Register each engine
// under the name used in engines.list; the factory receives the engine's Params.
SPALL_PLUGIN_EXPORT void spall_register_engines(spall::Registry& r) {
  r.add("gravity", "constant body force m g on chosen body groups (plugin example)",
        [](spall::Params& p) { return std::make_unique<GravityForce>(p); });
}
