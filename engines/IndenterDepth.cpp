#include "engines/IndenterDepth.hpp"
#include "core/Json.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include <algorithm>

namespace spall {

IndenterDepth::IndenterDepth(Params& p)
    : IndenterDrive(p),
      depthMax_(p.real("depth_max", 20e-9, Range::positive(), "maximum depth [m]")),
      rate_(p.real("rate", 1.0, Range::positive(), "indentation and retraction rate [m/s]")),
      maxHold_(p.real("max_hold_time", 4e-9, Range::nonNegative(), "hold at depth_max [s]")),
      dir_(p.vec3("direction", Vec3(0, 0, -1), "indentation direction, along an axis")) {
  if (p.config().has(p.key("hold_time")))
    p.fail("hold_time", "the hold at depth_max is max_hold_time (as indenter_load's hold at "
                        "p_max; its hold_time is the hold after each increment)");
  const Vec3 a = dir_.cwiseAbs();
  if (a.maxCoeff(&axis_) <= 0 || a.sum() != a[axis_])
    p.fail("direction", "depth control blocks one axis: give +-x, +-y or +-z");
  dir_.normalize();
}

void IndenterDepth::setup(Scene& s) {
  indenterDrive(s, label()); // the only drive
  ind_ = findIndenter(s, label());
  s.bodies.blocked[ind_] |= static_cast<std::uint8_t>(1u << axis_);
  prescribeVelocity(s);
}

double IndenterDepth::schedule(double t) const {
  const double tIn = depthMax_ / rate_;
  if (t <= 0) return 0;
  if (t < tIn) return rate_ * t;
  if (t < tIn + maxHold_) return depthMax_;
  return std::max(0.0, depthMax_ - rate_ * (t - tIn - maxHold_));
}

void IndenterDepth::prescribeVelocity(Scene& s) {
  // The blocked component keeps its velocity through the integrator's step, so this velocity
  // lands the indenter on h(t + dt) exactly, without drift.
  Bodies& b = s.bodies;
  const double vOld = b.v[ind_][axis_];
  const double vNew = dir_[axis_] * (schedule(s.time + s.dt) - depth(s)) / s.dt;
  work_ += 0.5 * b.m[ind_] * (vNew * vNew - vOld * vOld);
  b.v[ind_][axis_] = vNew;
}

void IndenterDepth::step(Scene& s) {
  if (held_) return;
  const Bodies& b = s.bodies;
  work_ -= b.f[ind_][axis_] * b.v[ind_][axis_] * s.dt; // of the prescribed motion, last step
  prescribeVelocity(s);
}

void IndenterDepth::hold(Scene& s) {
  IndenterDrive::hold(s);
  held_ = true;
}

void IndenterDepth::reportSummary(const Scene&, std::map<std::string, std::string>& out) const {
  out["indenter_mode"] = json::quote("depth");
}

SPALL_REGISTER_ENGINE(IndenterDepth, "indenter_depth",
                      "depth-controlled nanoindentation schedule h(t) (docs/model.md §9)");

} // namespace spall
