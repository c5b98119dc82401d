#pragma once
// Common part of the integrators: time step choice against the critical step estimate
// (criticalTimeStep, core/Stability.hpp; docs/model.md §6).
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

} // namespace spall
