#include "engines/IndenterLoad.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include "core/Scene.hpp"
#include <algorithm>
#include <cmath>

namespace spall {

double LoadSchedule::load(double t) const {
  if (t <= 0) return 0;
  const double step = ramp + hold;
  // Level k of n as p_max * (k / n), so the top level is p_max exactly (k / n == 1).
  auto level = [&](int k, int n) { return pMax * (static_cast<double>(k) / n); };
  // Clamped, so that rounding never lifts a ramp above p_max: the analysis finds the hold at
  // p_max by equality.
  auto ramped = [&](double from, double to, double into) {
    if (into >= ramp) return to;
    return std::clamp(from + (to - from) * (into / ramp), std::min(from, to), std::max(from, to));
  };
  const double tu = unloadStart();
  if (t < tu) {
    const int k = std::min(static_cast<int>(t / step), increments - 1);
    return ramped(level(k, increments), level(k + 1, increments), t - k * step);
  }
  if (t >= endTime()) return 0;
  const int j = std::min(static_cast<int>((t - tu) / step), unloadIncrements - 1);
  return ramped(level(unloadIncrements - j, unloadIncrements),
                level(unloadIncrements - j - 1, unloadIncrements), t - tu - j * step);
}

// Defaults: 2 mN, inside the thesis's 1-5 mN (Fig. 6.9), and a schedule chosen by the
// convergence check recorded in scenes/presets/nanoindentation_default.ini (made with the former
// bond reading lambda = atomic): with all durations doubled, E_s and H changed by less than 2 %.
// MODEL §9: the indenter oscillates on its contact stiffness with a period of about 1.7 ns at 2 mN,
// and local damping removes about 60 % of the amplitude per half period, so each ramp is about one
// period and each hold about 1.5 periods.
IndenterLoad::IndenterLoad(Params& p) {
  schedule_.pMax = p.real("p_max", 2e-3, Range::positive(), "maximum load P_max [N]");
  schedule_.increments = static_cast<int>(
      p.integer("increments", 4, Range::closed(1, 1e6), "loading increments to p_max"));
  schedule_.ramp = p.real("ramp_time", 1.6e-9, Range::positive(),
                          "linear ramp of each increment [s] (MODEL §9: about an indenter period)");
  schedule_.hold =
      p.real("hold_time", 2.4e-9, Range::nonNegative(), "hold after each increment [s]");
  schedule_.maxHold =
      p.real("max_hold_time", 4e-9, Range::nonNegative(), "hold at p_max before unloading [s]");
  schedule_.unloadIncrements = static_cast<int>(
      p.integer("unload_increments", 8, Range::closed(1, 1e6),
                "unloading increments to zero (small steps excite little oscillation in the "
                "stiffness fit window)"));
  const Vec3 d = p.vec3("direction", Vec3(0, 0, -1), "direction of the load (into the sample)");
  if (!(d.norm() > 0)) p.fail("direction", "must not be the zero vector");
  dir_ = d.normalized();
}

void IndenterLoad::setup(Scene& s) {
  indenter_ = s.bodies.unique(BodyGroup::Indenter, label());
}

void IndenterLoad::addForces(const Scene& s, const State& st, Vec3* f) {
  const Vec3 force = schedule_.load(st.t) * dir_;
  f[indenter_] += force;
  // A blocked component ignores forces, so the load does no work along it.
  lastPower_ = 0;
  for (int k = 0; k < 3; ++k)
    if (!(s.bodies.blocked[indenter_] & (1u << k))) lastPower_ += force[k] * st.v[indenter_][k];
}

void IndenterLoad::reportSummary(const Scene&, std::map<std::string, std::string>& out) const {
  out["load_p_max_N"] = json::number(schedule_.pMax);
  out["load_schedule_end_s"] = json::number(endTime());
  out["load_external_work_J"] = json::number(work_);
}

} // namespace spall
