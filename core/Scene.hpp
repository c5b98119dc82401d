#pragma once
// The scene: bodies, interactions, materials, clock and the ordered engine list (docs/plugins.md).
#include "core/Bodies.hpp"
#include "core/Bonds.hpp"
#include "core/Contacts.hpp"
#include "core/Engine.hpp"
#include "core/Material.hpp"
#include "core/Rng.hpp"
#include <memory>
#include <vector>

namespace spall {

class Scene {
public:
  Bodies bodies;
  Bonds bonds;
  Contacts contacts;
  MaterialTable materials{Material{}};
  std::vector<RuptureEvent> ruptures;
  Rng rng{0};
  std::string outputDir = "."; // run directory for recorders

  std::int64_t stepIndex = 0; // completed steps
  double time = 0;            // [s]
  double dt = 0;              // [s], set by the integrator at setup
  double dtCritical = 0;      // [s], the integrator's critical step estimate at setup

  void addEngine(std::unique_ptr<Engine> e);
  const std::vector<std::unique_ptr<Engine>>& engines() const { return engines_; }
  template <class T> T* find() const {
    for (auto& e : engines_)
      if (auto* p = dynamic_cast<T*>(e.get())) return p;
    return nullptr;
  }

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

  EnergyLedger energy() const; // includes kinetic under potential["kinetic"]
  double kineticEnergy() const;
  const Material& material(std::int32_t id) const;

private:
  std::vector<std::unique_ptr<Engine>> engines_;
  std::vector<Engine*> stepOrder_;
  std::vector<ForceEngine*> forceEngines_;
  std::string stopReason_;
  bool isSetUp_ = false;
};

} // namespace spall
