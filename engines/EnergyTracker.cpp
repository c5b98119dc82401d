#include "engines/EnergyTracker.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "core/Stability.hpp"
#include <algorithm>
#include <cmath>

namespace spall {

namespace {
double get(const std::map<std::string, double>& m, const std::string& k) {
  const auto it = m.find(k);
  return it == m.end() ? 0.0 : it->second;
}
} // namespace

EnergyTracker::EnergyTracker(Params& p) : PeriodicRecorder(p, 100, "rows of energy.csv") {}

bool EnergyTracker::hasColumn(const Terms terms, const std::string& key) const {
  return std::any_of(columns_.begin(), columns_.end(),
                     [&](const Column& c) { return c.terms == terms && c.key == key; });
}

void EnergyTracker::open(Scene& s) {
  using L = EnergyLedger;
  columns_ = {{&L::potential, "kinetic"},   {&L::potential, "bond"},
              {&L::potential, "contact"},   {&L::dissipated, "damping"},
              {&L::dissipated, "fracture"}, {&L::externalWork, "external"}};
  const EnergyLedger l = s.energy();
  for (auto terms : {&L::potential, &L::dissipated, &L::externalWork})
    for (const auto& [k, v] : l.*terms)
      if (!hasColumn(terms, k)) columns_.push_back({terms, k});
  std::vector<std::string> names{"step", "time"};
  for (const Column& c : columns_)
    names.push_back(c.terms == &L::externalWork && c.key != "external" ? "external_" + c.key
                                                                       : c.key);
  names.push_back("total");
  csv_.open(s.outputDir + "/energy.csv", names);
  initial_ = energyBalance(l);
}

void EnergyTracker::record(const Scene& s) {
  const EnergyLedger l = s.energy();
  last_ = energyBalance(l);
  maxDrift_ = std::max(maxDrift_, std::abs(last_ - initial_));
  std::vector<double> row{static_cast<double>(s.stepIndex), s.time};
  for (const Column& c : columns_) row.push_back(get(l.*c.terms, c.key));
  row.push_back(last_);
  for (auto terms :
       {&EnergyLedger::potential, &EnergyLedger::dissipated, &EnergyLedger::externalWork})
    for (const auto& [k, v] : l.*terms)
      if (!hasColumn(terms, k))
        throw RunError(label() + ": energy term '" + k +
                       "' appeared after setup; an engine "
                       "must report all its terms (zero at first) from the start");
  csv_.row(row);
}

void EnergyTracker::reportSummary(const Scene&, std::map<std::string, std::string>& out) const {
  out["energy_initial_J"] = json::number(initial_);
  out["energy_final_J"] = json::number(last_);
  out["energy_max_drift_J"] = json::number(maxDrift_);
}

SPALL_REGISTER_ENGINE(EnergyTracker, "energy_tracker", "energy balance time series (energy.csv)");

} // namespace spall
