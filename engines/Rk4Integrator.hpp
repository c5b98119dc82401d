#pragma once
// Classic fourth-order Runge-Kutta for (x, v), docs/model.md §6 (thesis 4.3, eqs. 4.19-4.23): the
// force engines are evaluated at four stage states; x and v advance by h/6 (k1 + 2k2 + 2k3 + k4).
#include "engines/Integrator.hpp"
#include <vector>

namespace spall {

class Rk4Integrator : public Integrator {
public:
  explicit Rk4Integrator(Params& p) : Integrator(p) {}
  void step(Scene& s) override;

private:
  std::vector<Vec3> xt_, vt_, dx_, dv_, f_; // stage state, weighted slope sums, stage force
  BodyChunks chunks_;                       // refreshed by stage 0
};

} // namespace spall
