// The built-in engines, registered by name (the names used in engines.list).
#include "core/Registry.hpp"
#include "engines/BondForce.hpp"
#include "engines/BoundaryConditions.hpp"
#include "engines/Collider.hpp"
#include "engines/EnergyTracker.hpp"
#include "engines/HertzLaw.hpp"
#include "engines/ImpactRecorder.hpp"
#include "engines/IndenterController.hpp"
#include "engines/LocalDamper.hpp"
#include "engines/Rk4Integrator.hpp"
#include "engines/RuptureLog.hpp"
#include "engines/VelocityVerlet.hpp"
#include "engines/VtkRecorder.hpp"

namespace spall {

namespace {
template <class T> EngineFactory make() {
  return [](Params& p) { return std::make_unique<T>(p); };
}
} // namespace

void registerBuiltinEngines(Registry& r) {
  r.add("collider", "cell-list contact candidates with a Verlet skin", make<Collider>());
  r.add("bond_force", "sine-law cohesive bonds with rupture (docs/model.md §3)", make<BondForce>());
  r.add("hertz_law", "frictionless Hertz contact (docs/model.md §4)", make<HertzLaw>());
  r.add("local_damper", "local non-viscous damping (docs/model.md §5)", make<LocalDamper>());
  r.add("rk4", "classic fourth-order Runge-Kutta integrator (docs/model.md §6)",
        make<Rk4Integrator>());
  r.add("velocity_verlet", "velocity Verlet integrator (second order)", make<VelocityVerlet>());
  r.add("boundary_conditions", "fix the outer particle layer of chosen faces (docs/model.md §7)",
        make<BoundaryConditions>());
  r.add("energy_tracker", "energy balance time series (energy.csv)", make<EnergyTracker>());
  r.add("rupture_log", "bond ruptures as they happen (ruptures.csv)", make<RuptureLog>());
  registerVtkRecorder(r);
  registerImpactEngines(r);
  registerIndentationEngines(r);
}

} // namespace spall
