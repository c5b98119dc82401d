#pragma once
// Energy bookkeeping every `interval` steps into energy.csv: kinetic, stored (bond, contact),
// dissipated (damping, fracture), external work and the balance
//   total = kinetic + stored + dissipated - external,
// which stays constant up to the integrator's error.
#include "core/Config.hpp"
#include "core/CsvSeries.hpp"
#include "core/Engine.hpp"

namespace spall {

class EnergyTracker : public Engine {
public:
  explicit EnergyTracker(Params& p);
  Stage stage() const override { return Stage::Output; }
  void setup(Scene& s) override;
  void step(Scene& s) override;
  void finish(Scene& s) override;
  void reportSummary(const Scene& s, std::map<std::string, std::string>& out) const override;
  static double total(const EnergyLedger& l);
  SPALL_ENGINE_STATE(csv_, initial_, last_, maxDrift_, lastStep_)

private:
  void record(const Scene& s);
  std::int64_t interval_;
  CsvSeries csv_;
  double initial_ = 0, last_ = 0, maxDrift_ = 0;
  std::int64_t lastStep_ = -1;
};

} // namespace spall
