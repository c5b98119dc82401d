#pragma once
// Local non-viscous damping, docs/model.md §5 (thesis 4.2.3, eq. 4.18): after all other forces on a
// body are summed, per component k: F_D,k = -alpha sign(v_k) |F_k|, sign(0) = 0. Applies to the
// body groups listed in `groups` (default: particles and the indenter; a projectile is undamped).
#include "core/Config.hpp"
#include "core/Engine.hpp"
#include "core/StateIO.hpp"
#include <vector>

namespace spall {

class LocalDamper : public ForceEngine {
public:
  explicit LocalDamper(Params& p);
  Stage forceStage() const override { return Stage::AfterForce; }
  void setup(Scene& s) override;
  void addForces(const Scene& s, const State& st, Vec3* f) override;
  void acceptEvaluation(double weightSeconds) override {
    dissipated_ -= weightSeconds * lastPower_;
  }
  void reportEnergy(const Scene&, EnergyLedger& l) const override {
    l.dissipated["damping"] += dissipated_;
  }
  SPALL_ENGINE_STATE(dissipated_)

private:
  double alpha_;
  std::vector<double> damps_; // by GroupId: 1 damped, 0 not (doubles: the vector pass gathers)
  double lastPower_ = 0;      // sum F_D . v of the last evaluation (<= 0)
  double dissipated_ = 0;     // integrated with the integrator's weights [J]
};

} // namespace spall
