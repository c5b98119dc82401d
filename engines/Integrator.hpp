#pragma once
// Common part of the integrators: time step choice against the critical step estimate
// (criticalTimeStep, core/Stability.hpp; docs/model.md §6).
#include "core/Config.hpp"
#include "core/Engine.hpp"
#include "core/VectorClones.hpp"
#include <optional>

namespace spall {

// Component k of a body's acceleration, 0 where blocked: a blocked component keeps its velocity.
// A blend, not a branch, so that the integrators' loops vectorise (core/VectorClones.hpp).
inline double acceleration(double f, double m, std::uint8_t blocked, unsigned k) {
  return blend((blocked >> k) & 1u, 0.0, f / m);
}

class Integrator : public Engine {
public:
  explicit Integrator(Params& p);
  Stage stage() const override { return Stage::Integrate; }
  void setup(Scene& s) override;
  void reportSummary(const Scene& s, std::map<std::string, std::string>& out) const override;
  double criticalStep() const { return dtCrit_; }
  // The time step given in the configuration (nullopt for dt = auto); known before setup.
  std::optional<double> givenStep() const { return dtGiven_; }

private:
  std::optional<double> dtGiven_;
  double safety_;
  bool force_;
  double dtCrit_ = 0;
};

} // namespace spall
