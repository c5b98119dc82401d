#pragma once
// Common part of the integrators: time step choice and the critical step estimate (docs/model.md
// §6). The estimate bounds the highest angular frequency by Gershgorin's theorem on M^-1/2 K
// M^-1/2, summing every force engine's stiffness bound, and takes dt_crit = 2 / omega_max (the
// stability limit of velocity Verlet; RK4's is 2.83 / omega_max, so RK4 has extra margin).
#include "core/Config.hpp"
#include "core/Engine.hpp"
#include <optional>

namespace spall {

class Integrator : public Engine {
public:
  explicit Integrator(Params& p);
  Stage stage() const override { return Stage::Integrate; }
  void setup(Scene& s) override;
  void reportSummary(const Scene& s, std::map<std::string, std::string>& out) const override;
  double criticalStep() const { return dtCrit_; }
  // The time step given in the configuration (nullopt for dt = auto); known before setup.
  std::optional<double> givenStep() const { return dtGiven_; }

protected:
  // Acceleration with blocked components zeroed: a blocked component keeps its velocity.
  static Vec3 acceleration(const Vec3& f, double m, std::uint8_t blocked) {
    Vec3 a = f / m;
    for (int k = 0; k < 3; ++k)
      if (blocked & (1u << k)) a[k] = 0;
    return a;
  }

private:
  std::optional<double> dtGiven_;
  double safety_;
  bool force_;
  double dtCrit_ = 0;
};

// 2 / omega_max from the force engines' stiffness bounds over the free bodies (inf if no
// stiffness).
double criticalTimeStep(const Scene& s);

} // namespace spall
