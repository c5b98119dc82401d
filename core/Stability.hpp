#pragma once
// Instability guard (the run stops instead of producing garbage or exhausting memory on exploded
// coordinates):
//   * firstNonFinite: the lowest body index whose position, velocity or force has a NaN or
//     infinite component (also used by input validation);
//   * KineticRunaway: kinetic energy growing without bound. An explicit scheme past its stability
//     limit amplifies a mode by a fixed factor per step, so the kinetic energy grows
//     geometrically. Sampled every `window` steps, a window counts as growing when the energy at
//     least doubled; the run is declared unstable after at least three consecutive growing
//     windows that, leaving out the first (which may be a jump from rest, e.g. a prescribed
//     motion starting), multiplied it by more than `factor` (1e8: a factor 1e4 in velocity).
//     Physical growth from rest is polynomial, E ~ t^p, and consecutive doubling windows of it
//     can multiply E by at most (1 / (1 - 2^(-1/p)))^p (6e5 for p = 6; a ramped load from rest
//     gives p = 4, 1.6e3). A window starting below kRest of the run's largest kinetic energy so
//     far counts as a start from rest too (a run can come to rest and move again).
//   * EnergyCreation: energy made from nothing. The balance total = kinetic + stored + dissipated
//     - external work stays constant up to the integrator's error (4e-6 of the indenter's work in
//     the default nanoindentation). A step far past the limit can create energy in one burst and
//     then stay bounded (every bond breaks in the first steps, the fragments fly apart freely):
//     the kinetic energy stops growing, so KineticRunaway misses it (10x the critical step on a
//     bonded block). Checked every `window` steps (the Runner also checks before a checkpoint):
//     unstable when the balance rose above its value
//     at the start by more than `factor` times the energy the run was given, |total at the start|
//     plus each load's largest |external work| so far, plus kFloor times the elastic energy scale
//     (a block at rest holds only rounding-level energies, which its rounding noise outgrows). Only
//     a rise counts: an engine whose dissipation is not in the ledger makes the balance fall, never
//     rise.
#include "core/Bodies.hpp"
#include "core/Engine.hpp"
#include "core/StateIO.hpp"
#include <optional>

namespace spall {

class Scene;

// Critical time step (docs/model.md §6). Per free body, omega^2 bounds the highest angular
// frequency by Gershgorin's theorem on M^-1/2 K M^-1/2 (every force engine's addStiffness) and r is
// the damping rate of velocity-dependent forces (addDampingRate, d|F|/d|v| / m [1/s]). The step is
//   dt_i = 2 / (r/2 + sqrt(omega^2 + r^2/4)),
// the stability limit of the central-difference (velocity Verlet) scheme for a damped oscillator,
// 2/omega (sqrt(1 + z^2) - z) with z = r / (2 omega): 2/omega without damping, 2/r without
// stiffness. RK4's limit is larger (2.83/omega), so it has extra margin. The minimum over the free
// bodies; inf if nothing is stiff or damped.
double criticalTimeStep(const Scene& s);

std::optional<Index> firstNonFinite(const Bodies& b);

class KineticRunaway {
public:
  static constexpr std::int64_t window = 10;
  static constexpr double factor = 1e8;
  static constexpr double kRest = 1e-6; // below this fraction of the peak: at rest
  // Feeds the kinetic energy after step `step`; true once it ran away.
  // Whether check() looks at this step (so the kinetic energy, a serial sum, is summed only then).
  static bool due(std::int64_t step) { return step % window == 0; }
  bool check(std::int64_t step, double kinetic);
  double growth() const { return growth_; }     // over the current growing windows
  std::int64_t since() const { return since_; } // step where they began
  friend void write(StateWriter& w, const KineticRunaway& k) {
    w.put(k.last_, k.growth_, k.first_, k.since_, k.windows_, k.peak_);
  }
  friend void read(StateReader& r, KineticRunaway& k) {
    r.get(k.last_, k.growth_, k.first_, k.since_, k.windows_, k.peak_);
  }

private:
  double last_ = -1;              // kinetic energy at the last window end (-1: none yet)
  double growth_ = 1, first_ = 1; // product over the growing windows; the first one's factor
  std::int64_t since_ = 0, windows_ = 0;
  double peak_ = 0; // largest kinetic energy at a window end
};

// total = kinetic + stored + dissipated - external work (the balance of energy.csv).
double energyBalance(const EnergyLedger& l);
// Sum over the free bodies of 1/2 m omega^2 r^2 (omega^2 the Gershgorin bound of criticalTimeStep):
// the elastic energy of moving every body by its own radius against its neighbours [J].
double elasticEnergyScale(const Scene& s);

class EnergyCreation {
public:
  static constexpr std::int64_t window = 100;
  static constexpr double factor = 1;
  static constexpr double kFloor = 1e-9; // of elasticEnergyScale
  void start(const EnergyLedger& l, double scale);
  bool check(const EnergyLedger& l);          // true once energy was created
  double created() const { return created_; } // balance rise [J] at the last check
  double given() const;                       // energy given to the run so far [J]
  friend void write(StateWriter& w, const EnergyCreation& e) {
    w.put(e.initial_, e.floor_, e.loads_);
  }
  friend void read(StateReader& r, EnergyCreation& e) { r.get(e.initial_, e.floor_, e.loads_); }

private:
  void observeLoads(const EnergyLedger& l); // each load's largest |external work| into loads_
  double initial_ = 0, floor_ = 0;
  double created_ = 0; // of the last check (read only right after it: not saved)
  std::vector<std::pair<std::string, double>> loads_; // largest |external work| per load
};

} // namespace spall
