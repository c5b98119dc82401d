#include "engines/EnergyTracker.hpp"
#include "core/Json.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include <cmath>

namespace spall {

namespace {
double get(const std::map<std::string, double>& m, const char* k) {
  const auto it = m.find(k);
  return it == m.end() ? 0.0 : it->second;
}
} // namespace

EnergyTracker::EnergyTracker(Params& p)
    : interval_(
          p.integer("interval", 100, Range::closed(1, 1e12), "steps between rows of energy.csv")) {}

double EnergyTracker::total(const EnergyLedger& l) {
  double t = 0;
  for (const auto& [k, v] : l.potential) t += v;
  for (const auto& [k, v] : l.dissipated) t += v;
  for (const auto& [k, v] : l.externalWork) t -= v;
  return t;
}

void EnergyTracker::setup(Scene& s) {
  csv_.open(s.outputDir + "/energy.csv", {"step", "time", "kinetic", "bond", "contact", "damping",
                                          "fracture", "external", "total"});
  initial_ = total(s.energy());
  record(s);
}

void EnergyTracker::record(const Scene& s) {
  const EnergyLedger l = s.energy();
  last_ = total(l);
  maxDrift_ = std::max(maxDrift_, std::abs(last_ - initial_));
  double externalTotal = 0; // every load's work (indenter, plugins such as gravity)
  for (const auto& [k, v] : l.externalWork) externalTotal += v;
  csv_.row({static_cast<double>(s.stepIndex), s.time, get(l.potential, "kinetic"),
            get(l.potential, "bond"), get(l.potential, "contact"), get(l.dissipated, "damping"),
            get(l.dissipated, "fracture"), externalTotal, last_});
  lastStep_ = s.stepIndex;
}

void EnergyTracker::step(Scene& s) {
  if (s.stepIndex % interval_ == 0) record(s);
}

void EnergyTracker::finish(Scene& s) {
  if (lastStep_ != s.stepIndex) record(s);
  csv_.close();
}

void EnergyTracker::reportSummary(const Scene&, std::map<std::string, std::string>& out) const {
  out["energy_initial_J"] = json::number(initial_);
  out["energy_final_J"] = json::number(last_);
  out["energy_max_drift_J"] = json::number(maxDrift_);
}

SPALL_REGISTER_ENGINE(EnergyTracker, "energy_tracker", "energy balance time series (energy.csv)");

} // namespace spall
