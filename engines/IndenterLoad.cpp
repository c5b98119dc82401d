#include "engines/IndenterLoad.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "engines/Integrator.hpp"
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
// convergence check recorded in scenes/presets/nanoindentation_default.ini: with all durations
// doubled, E_s and H change by less than 2 % (under both the pair_distance and atomic readings).
// docs/model.md §9: the indenter oscillates on its contact stiffness with a period of about 1.7 ns
// at 2 mN, and local damping removes about 60 % of the amplitude per half period, so each ramp is
// about one period and each hold about 1.5 periods.
IndenterLoad::IndenterLoad(Params& p) : IndenterDrive(p) {
  schedule_.pMax = p.real("p_max", 2e-3, Range::positive(), "maximum load P_max [N]");
  schedule_.increments = static_cast<int>(
      p.integer("increments", 4, Range::closed(1, 1e6), "loading increments to p_max"));
  schedule_.unloadIncrements = static_cast<int>(
      p.integer("unload_increments", 8, Range::closed(1, 1e6),
                "unloading increments to zero (small steps excite little oscillation in the "
                "stiffness fit window)"));
  const bool inSteps =
      p.choice("schedule", "time", {"time", "steps"},
               "durations of ramps and holds: time = in seconds (ramp_time, hold_time, "
               "max_hold_time; the converged default), steps = in time steps (ramp_steps, "
               "hold_steps, max_hold_steps; the thesis's procedure, needs a fixed dt)") == "steps";
  // Each duration has one key in the chosen unit; a key of the other unit is an error.
  const char* other[3][2] = {{"ramp_time", "ramp_steps"},
                             {"hold_time", "hold_steps"},
                             {"max_hold_time", "max_hold_steps"}};
  for (const auto& o : other)
    if (p.config().has(p.key(o[inSteps ? 0 : 1])))
      p.fail(o[inSteps ? 0 : 1], std::string("applies to schedule = ") +
                                     (inSteps ? "time; give " : "steps; give ") + o[inSteps]);
  if (inSteps) {
    steps_ = StepCounts{
        p.integer("ramp_steps", 1000, Range::closed(1, 1e12), "time steps of each linear ramp"),
        p.integer("hold_steps", 1500, Range::closed(0, 1e12),
                  "time steps of the hold after each increment"),
        p.integer("max_hold_steps", 2500, Range::closed(0, 1e12),
                  "time steps of the hold at p_max before unloading")};
  } else {
    schedule_.ramp =
        p.real("ramp_time", 1.6e-9, Range::positive(),
               "linear ramp of each increment [s] (docs/model.md §9: about an indenter period)");
    schedule_.hold =
        p.real("hold_time", 2.4e-9, Range::nonNegative(), "hold after each increment [s]");
    schedule_.maxHold =
        p.real("max_hold_time", 4e-9, Range::nonNegative(), "hold at p_max before unloading [s]");
  }
  const Vec3 d = p.vec3("direction", Vec3(0, 0, -1), "direction of the load (into the sample)");
  if (!(d.norm() > 0)) p.fail("direction", "must not be the zero vector");
  dir_ = d.normalized();
}

std::optional<std::int64_t> IndenterLoad::scheduleSteps() const {
  if (!steps_) return std::nullopt;
  const std::int64_t n = schedule_.increments, u = schedule_.unloadIncrements;
  return n * steps_->ramp + (n - 1) * steps_->hold + steps_->maxHold +
         u * (steps_->ramp + steps_->hold);
}

double IndenterLoad::load(const Scene& s) const {
  return load(s.time);
}

void IndenterLoad::setup(Scene& s) {
  indenterDrive(s, label()); // the only drive
  indenter_ = findIndenter(s, label());
  if (!steps_) return;
  const auto* integrator = s.find<Integrator>();
  const auto dt = integrator ? integrator->givenStep() : std::nullopt;
  if (!dt)
    throw ConfigError(label() + ".schedule = steps counts time steps of a fixed length: give the "
                                "integrator's dt (the thesis: below 1e-12 s), not dt = auto");
  schedule_.ramp = static_cast<double>(steps_->ramp) * *dt;
  schedule_.hold = static_cast<double>(steps_->hold) * *dt;
  schedule_.maxHold = static_cast<double>(steps_->maxHold) * *dt;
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
  out["indenter_mode"] = json::quote("force");
  out["load_p_max_N"] = json::number(schedule_.pMax);
  out["load_schedule"] = json::quote(steps_ ? "steps" : "time");
  if (steps_) out["load_schedule_steps"] = std::to_string(*scheduleSteps());
  // Rate of each loading ramp: p_max / increments over ramp_time (docs/model.md §9: grows with
  // p_max).
  out["load_ramp_rate_N_per_s"] =
      json::number(schedule_.pMax / schedule_.increments / schedule_.ramp);
  out["load_schedule_end_s"] = json::number(endTime());
  out["load_external_work_J"] = json::number(work_);
}

SPALL_REGISTER_ENGINE(IndenterLoad, "indenter_load",
                      "force-controlled nanoindentation load schedule P(t) (docs/model.md §9)");

} // namespace spall
