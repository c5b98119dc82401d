#pragma once
// The scene: bodies, interactions, materials, clock and the ordered engine list (docs/plugins.md).
#include "core/Bodies.hpp"
#include "core/Bonds.hpp"
#include "core/Contacts.hpp"
#include "core/Engine.hpp"
#include "core/Material.hpp"
#include "core/Rng.hpp"
#include <memory>
#include <utility>
#include <vector>

namespace spall {

class Scene {
public:
  Bodies bodies;
  Bonds bonds;
  Contacts contacts;
  OverlapMonitor overlapMonitor;
  MaterialTable materials{Material{}};
  Ruptures ruptures;
  Rng rng{0};
  std::string outputDir = "."; // run directory for recorders

  std::int64_t stepIndex = 0; // completed steps
  double time = 0;            // [s]
  double dt = 0;              // [s], set by the integrator at setup
  double dtCritical = 0;      // [s], the integrator's critical step estimate at setup

  void addEngine(std::unique_ptr<Engine> e);
  const std::vector<std::unique_ptr<Engine>>& engines() const { return engines_; }
  // The engine of type T labelled `label` (its engines.list label, "type:label"), or with an
  // empty label the first engine of type T; nullptr if there is none.
  template <class T = Engine> T* find(const std::string& label = "") const {
    for (auto& e : engines_)
      if (auto* p = dynamic_cast<T*>(e.get()); p && (label.empty() || e->label() == label))
        return p;
    return nullptr;
  }

  // ConfigError if an engine runs before one it follows (Engine::follows); setup() checks it too.
  void checkEngineOrder() const;
  void setup();  // once, before the first step
  void step();   // one full time step through all engines
  void finish(); // end of run
  // Evaluates every force engine at state s into f (zeroed first), in list order.
  void evaluateForces(const State& s, std::vector<Vec3>& f);
  const std::vector<ForceEngine*>& forceEngines() const { return forceEngines_; }
  // Tells force engines the weight the last evaluation carries in the integrator update.
  void acceptEvaluation(double weightSeconds);

  // Controllers may end the run early (e.g. indenter lost contact after unloading).
  void requestStop(std::string reason) { stopReason_ = std::move(reason); }
  bool stopRequested() const { return !stopReason_.empty(); }
  const std::string& stopReason() const { return stopReason_; }
  // A controller marks the current step as an event (the indenter's contact loss): recorders that
  // follow it (ph_recorder) take a record then, beside their interval.
  void markEvent() { eventStep_ = stepIndex; }
  bool eventNow() const { return eventStep_ == stepIndex; }

  // Contact forces at the committed state: per candidate pair (force on the pair's i, aligned
  // with `contacts`), filled by the contact laws (Engine::addCommittedPairForces) when first read
  // in a step (or after a collider rebuild): a run whose readers need them every 50th step
  // (ph_recorder) computes them every 50th step, not after every step.
  const std::vector<Vec3>& pairForces() const;
  Vec3 contactForceOn(Index body) const;    // sum over the body's pairs [N]
  std::size_t contactsOf(Index body) const; // the body's pairs with a nonzero force

  EnergyLedger energy() const; // includes kinetic under potential["kinetic"]
  double kineticEnergy() const;
  const Material& material(std::int32_t id) const;

private:
  std::vector<std::unique_ptr<Engine>> engines_;
  std::vector<Engine*> stepOrder_;
  std::vector<ForceEngine*> forceEngines_;
  std::string stopReason_;
  std::int64_t eventStep_ = -1;
  bool isSetUp_ = false;
  mutable std::vector<Vec3> pairForces_; // a cache of the committed state's
  mutable std::pair<std::int64_t, std::int64_t> pairForcesOf_{-1, -1}; // (step, contacts.rebuilds)
};

} // namespace spall
