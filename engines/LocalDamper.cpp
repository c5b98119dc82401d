#include "engines/LocalDamper.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

namespace spall {

LocalDamper::LocalDamper(Params& p)
    : alpha_(p.real("alpha", 0.7, Range::halfOpen(0, 1), "damping coefficient alpha [-]")),
      damps_(p.groupSet("groups", "particle indenter", "body groups that are damped")) {}

void LocalDamper::addForces(const Scene& s, const State& st, Vec3* f) {
  const auto& group = s.bodies.group;
  const auto& blocked = s.bodies.blocked;
  auto sign = [](double v) { return (v > 0) - (v < 0); };
  // Deterministic reduce: fixed splitting, so the power sum does not depend on the thread count.
  lastPower_ = tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, s.bodies.size(), 2048), 0.0,
      [&](const auto& r, double power) {
        for (std::size_t n = r.begin(); n != r.end(); ++n) {
          if (!damps_[group[n]]) continue;
          Vec3 fd;
          // A blocked component has a prescribed velocity: no damping force, no fictitious power.
          for (int k = 0; k < 3; ++k)
            fd[k] = (blocked[n] >> k & 1u) ? 0.0 : -alpha_ * sign(st.v[n][k]) * std::abs(f[n][k]);
          f[n] += fd;
          power += fd.dot(st.v[n]);
        }
        return power;
      },
      std::plus<>());
}

SPALL_REGISTER_ENGINE(LocalDamper, "local_damper", "local non-viscous damping (docs/model.md §5)");

} // namespace spall
