#pragma once
// Energy bookkeeping every `interval` steps into energy.csv: kinetic, stored (bond, contact),
// dissipated (damping, fracture), external work of the loads (external) and the balance
//   total = kinetic + stored + dissipated - external,
// which stays constant up to the integrator's error. Terms of other engines (plugins) get their
// own columns after these: a stored or dissipated term under its name (e.g. drag), external work
// as external_NAME (e.g. external_gravity), so the columns add up to total with the external
// ones subtracted.
#include "core/Config.hpp"
#include "core/CsvSeries.hpp"
#include "core/PeriodicRecorder.hpp"

namespace spall {

class EnergyTracker : public PeriodicRecorder {
public:
  explicit EnergyTracker(Params& p);
  void reportSummary(const Scene& s, std::map<std::string, std::string>& out) const override;
  SPALL_ENGINE_STATE(csv_, initial_, last_, maxDrift_, lastStep_)

private:
  using Terms = std::map<std::string, double> EnergyLedger::*;
  struct Column {
    Terms terms; // potential, dissipated or externalWork
    std::string key;
  };
  bool hasColumn(Terms terms, const std::string& key) const;
  void open(Scene& s) override;
  void record(const Scene& s) override;
  void close(Scene&) override { csv_.close(); }
  std::vector<Column> columns_; // fixed at setup
  CsvSeries csv_;
  double initial_ = 0, last_ = 0, maxDrift_ = 0;
};

} // namespace spall
