#pragma once
// Velocity Verlet (kick-drift-kick), second order, one force evaluation per step. The force at
// the end of a step is reused at the start of the next. Damping sees the half-step velocity.
#include "core/StateIO.hpp"
#include "engines/Integrator.hpp"
#include <vector>

namespace spall {

class VelocityVerlet : public Integrator {
public:
  explicit VelocityVerlet(Params& p) : Integrator(p) {}
  void setup(Scene& s) override;
  void step(Scene& s) override;
  SPALL_ENGINE_STATE(f_)

private:
  std::vector<Vec3> f_; // force at the current committed state
  BodyChunks chunks_;   // refreshed by the first kick
};

} // namespace spall
