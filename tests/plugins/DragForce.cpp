// Test plugin: viscous drag F = -rate m v on every free body, a velocity-dependent force. It
// reports its damping rate, so the critical time step includes it (core/Stability.hpp): velocity
// Verlet multiplies a drag-only velocity by (1 - rate dt) per step, stable for rate dt <= 2. Its
// dissipated energy gets its own energy.csv column ("drag").
#include "core/Config.hpp"
#include "core/Engine.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "core/StateIO.hpp"

namespace {

class DragForce : public spall::ForceEngine {
public:
  explicit DragForce(spall::Params& p)
      : rate_(p.real("rate", 1e6, spall::Range::positive(), "drag rate c/m [1/s]")) {}

  // Serial: a fixed summation order for the power.
  void addForces(const spall::Scene& s, const spall::State& st, spall::Vec3* f) override {
    lastPower_ = 0;
    for (std::size_t n = 0; n < s.bodies.size(); ++n) {
      const spall::Vec3 fd = -rate_ * s.bodies.m[n] * st.v[n];
      f[n] += fd;
      lastPower_ += fd.dot(st.v[n]);
    }
  }
  void acceptEvaluation(double weightSeconds) override {
    dissipated_ -= weightSeconds * lastPower_;
  }
  void addDampingRate(const spall::Scene& s, std::vector<double>& rate) const override {
    for (std::size_t n = 0; n < s.bodies.size(); ++n) rate[n] += rate_;
  }
  void reportEnergy(const spall::Scene&, spall::EnergyLedger& l) const override {
    l.dissipated["drag"] += dissipated_;
  }
  SPALL_ENGINE_STATE(dissipated_)

private:
  double rate_;
  double lastPower_ = 0, dissipated_ = 0;
};

} // namespace

SPALL_PLUGIN_EXPORT void spall_register_engines(spall::Registry& r) {
  r.add("drag", "viscous drag -rate m v on every body (test plugin)",
        [](spall::Params& p) { return std::make_unique<DragForce>(p); });
}
