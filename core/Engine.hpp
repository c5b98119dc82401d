#pragma once
// Engine interfaces (docs/plugins.md, "Two kinds of engine, and stages").
//
// A step engine runs once per time step at its stage. A force engine adds forces for a given
// (possibly trial) state; the integrator evaluates all force engines, in list order within
// Stage::Force then Stage::AfterForce, at every stage of its scheme. Force engines also get a
// once-per-step call (commit) after the integrator, where history may change (bond rupture).
#include "core/Types.hpp"
#include <map>
#include <string>

namespace spall {

class Scene;
class StateReader;
class StateWriter;

enum class Stage : int {
  BeforeForce = 0, // collider
  Force = 1,       // bond force, Hertz law, external loads
  AfterForce = 2,  // damper: reads the summed force
  Integrate = 3,   // integrator
  AfterStep = 4,   // rupture commit, controllers
  Output = 5       // recorders
};
const char* stageName(Stage s);

// Energy terms by name; total = kinetic + potential - external + dissipated stays constant.
struct EnergyLedger {
  std::map<std::string, double> potential;    // stored: bond, contact
  std::map<std::string, double> dissipated;   // lost: damping, fracture
  std::map<std::string, double> externalWork; // done on the system by loads
};

// A view of the state at which forces are evaluated.
struct State {
  const Vec3* x;
  const Vec3* v;
  double t;
};

class Engine {
public:
  virtual ~Engine() = default;
  virtual Stage stage() const = 0;
  // Once, after all engines are in the scene and before the first step; in stage order.
  virtual void setup(Scene&) {}
  // Once per step at stage(); for force engines: after the integrator (Stage::AfterStep).
  virtual void step(Scene&) {}
  // Once at the end of the run (flush output).
  virtual void finish(Scene&) {}
  // Energy bookkeeping on the committed state.
  virtual void reportEnergy(const Scene&, EnergyLedger&) const {}
  // Results to merge into summary.json (key -> JSON value text).
  virtual void reportSummary(const Scene&, std::map<std::string, std::string>&) const {}
  // Lines for the run's report on stdout after the run ("  ..." each, ending in a newline).
  virtual std::string report(const Scene&) const { return ""; }
  // A few words for the progress line of a long run (e.g. load and depth).
  virtual std::string progress(const Scene&) const { return ""; }
  // Ends the run by itself (Scene::requestStop), so run.steps = until_stop may rely on it.
  virtual bool endsRun() const { return false; }
  // Reads the committed per-pair contact forces (Scene::contactForceOn), so a contact law must be
  // in the list.
  virtual bool readsContactForces() const { return false; }
  // A contact law: adds its per-pair forces at the committed state into `out` (aligned with
  // Scene::contacts), when Scene::pairForces() is first read after a step or a collider rebuild.
  virtual bool fillsContactForces() const { return false; }
  virtual void addCommittedPairForces(const Scene&, std::vector<Vec3>& out) { (void)out; }
  // Checkpoint/restart (docs/checkpoint.md): every member that changes after setup (counters,
  // accumulated work, controller state, output positions), so that a run resumed from a
  // checkpoint continues bit for bit. On resume, restoreState runs after setup on a scene
  // rebuilt from the same configuration. SPALL_ENGINE_STATE (core/StateIO.hpp) defines both from
  // one member list. The default: no state.
  virtual void saveState(StateWriter&) const {}
  virtual void restoreState(StateReader&) {}
  // True if this engine reads what `other` does in the same step (or at finish), so it must run
  // after it. Stages order most pairs; within a stage the step order is engines.list's, and
  // Scene::checkEngineOrder turns a wrong list order into one error line.
  virtual bool follows(const Engine& /*other*/) const { return false; }

  const std::string& label() const { return label_; }
  void setLabel(std::string l) { label_ = std::move(l); }

private:
  std::string label_;
};

class ForceEngine : public Engine {
public:
  Stage stage() const override { return Stage::AfterStep; }
  // Stage::Force or Stage::AfterForce.
  virtual Stage forceStage() const { return Stage::Force; }
  // Adds forces for state s into f (size = number of bodies). Must be a pure function of s and
  // per-step data, with a fixed summation order per body.
  virtual void addForces(const Scene& scene, const State& s, Vec3* f) = 0;
  // The integrator tells how much weight (seconds) the last evaluation carries in its update, so
  // power-like quantities (damping, external work) can be integrated consistently with the scheme.
  virtual void acceptEvaluation(double /*weightSeconds*/) {}
  // Adds an upper bound of this engine's stiffness to a Gershgorin row sum of M^-1/2 K M^-1/2
  // (units 1/s^2), used for the critical time step.
  virtual void addStiffness(const Scene&, std::vector<double>& /*rowSum*/) const {}
  // Adds an upper bound of this engine's velocity dependence, |dF/dv| / m per body (units 1/s),
  // e.g. c/m for a viscous drag F = -c v; it lowers the critical time step (core/Stability.hpp).
  virtual void addDampingRate(const Scene&, std::vector<double>& /*rate*/) const {}
};

} // namespace spall
