#include "core/Scene.hpp"
#include "core/Error.hpp"
#include "core/Parallel.hpp"
#include <algorithm>
#include <stdexcept>

namespace spall {

const char* stageName(Stage s) {
  switch (s) {
  case Stage::BeforeForce:
    return "before-force";
  case Stage::Force:
    return "force";
  case Stage::AfterForce:
    return "after-force";
  case Stage::Integrate:
    return "integrate";
  case Stage::AfterStep:
    return "after-step";
  case Stage::Output:
    return "output";
  }
  return "?";
}

void Scene::addEngine(std::unique_ptr<Engine> e) {
  if (isSetUp_) throw ConfigError("engines must be added before the scene is set up");
  engines_.push_back(std::move(e));
}

namespace {
// The user writes the thesis's order; stages make it unambiguous (stable within a stage). Within
// AfterStep, force engines' commits (bond rupture) come before controllers, so what a controller
// records in a step already includes that step's ruptures.
std::vector<Engine*> stepOrderOf(const std::vector<std::unique_ptr<Engine>>& engines) {
  std::vector<Engine*> order;
  for (auto& e : engines) order.push_back(e.get());
  auto rank = [](Engine* e) {
    return 2 * static_cast<int>(e->stage()) + (dynamic_cast<ForceEngine*>(e) ? 0 : 1);
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](Engine* a, Engine* b) { return rank(a) < rank(b); });
  return order;
}
} // namespace

void Scene::checkEngineOrder() const {
  const auto order = stepOrderOf(engines_);
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size(); ++j)
      if (order[i]->follows(*order[j]))
        throw ConfigError("engines.list: " + order[i]->label() + " reads " + order[j]->label() +
                          "'s results, so it must run after it: list it after " +
                          order[j]->label());
}

void Scene::setup() {
  checkEngineOrder();
  stepOrder_ = stepOrderOf(engines_);
  forceEngines_.clear();
  for (auto& e : engines_)
    if (auto* fe = dynamic_cast<ForceEngine*>(e.get())) forceEngines_.push_back(fe);
  std::stable_sort(forceEngines_.begin(), forceEngines_.end(),
                   [](auto* a, auto* b) { return a->forceStage() < b->forceStage(); });
  const auto integrators = std::count_if(stepOrder_.begin(), stepOrder_.end(),
                                         [](Engine* e) { return e->stage() == Stage::Integrate; });
  if (integrators != 1)
    throw ConfigError("engines.list needs exactly one integrator (rk4 or velocity_verlet), found " +
                      std::to_string(integrators));
  const Engine* reader = nullptr;
  bool filled = false;
  for (auto* e : stepOrder_) {
    if (e->readsContactForces() && !reader) reader = e;
    filled |= e->fillsContactForces();
  }
  if (reader && !filled)
    throw ConfigError(reader->label() + " reads the contact forces: add a contact law (hertz_law) "
                                        "to engines.list");
  // Setup in an order where engines can rely on earlier stages: collider before integrator.
  std::vector<Engine*> setupOrder = stepOrder_;
  std::stable_sort(setupOrder.begin(), setupOrder.end(), [](Engine* a, Engine* b) {
    auto key = [](Engine* e) {
      auto* fe = dynamic_cast<ForceEngine*>(e);
      return fe ? fe->forceStage() : e->stage();
    };
    return key(a) < key(b);
  });
  for (auto* e : setupOrder) e->setup(*this);
  isSetUp_ = true;
}

void Scene::step() {
  auto it = stepOrder_.begin();
  for (; it != stepOrder_.end() && (*it)->stage() <= Stage::Integrate; ++it) (*it)->step(*this);
  ++stepIndex;
  time += dt;
  for (; it != stepOrder_.end(); ++it) (*it)->step(*this);
}

void Scene::finish() {
  for (auto* e : stepOrder_) e->finish(*this);
}

void Scene::evaluateForces(const State& s, std::vector<Vec3>& f) {
  // Zeroed in parallel: a serial fill (2.4 MB at 100k bodies) was a serial part of every
  // evaluation that the second thread waited through.
  f.resize(bodies.size());
  parallelFor(
      f.size(), [&](std::size_t n) { f[n] = Vec3::Zero(); }, 4096);
  for (auto* e : forceEngines_) e->addForces(*this, s, f.data());
}

void Scene::acceptEvaluation(double weightSeconds) {
  for (auto* e : forceEngines_) e->acceptEvaluation(weightSeconds);
}

// The cache belongs to one (step, collider rebuild); the contact laws add into zeros. Within a
// step the committed state does not change after the integrator (AfterStep engines commit bonds
// and plastic history, not positions), so filling on the first read gives the forces a fill
// right after the step would.
const std::vector<Vec3>& Scene::pairForces() const {
  const std::pair of{stepIndex, contacts.rebuilds};
  if (pairForcesOf_ == of && pairForces_.size() == contacts.size()) return pairForces_;
  pairForces_.resize(contacts.size());
  parallelFor(
      pairForces_.size(), [&](std::size_t p) { pairForces_[p] = Vec3::Zero(); }, 4096);
  for (auto& e : engines_)
    if (e->fillsContactForces()) e->addCommittedPairForces(*this, pairForces_);
  pairForcesOf_ = of;
  return pairForces_;
}

Vec3 Scene::contactForceOn(Index body) const {
  const auto& f = pairForces();
  return contacts.byBody.sum(body, [&](std::uint32_t p, double sign) { return sign * f[p]; });
}

std::size_t Scene::contactsOf(Index body) const {
  const auto& f = pairForces();
  const Csr& g = contacts.byBody;
  std::size_t n = 0;
  for (auto e = g.start[body]; e < g.start[body + 1]; ++e)
    n += f[Csr::interaction(g.entry[e])].squaredNorm() > 0;
  return n;
}

double Scene::kineticEnergy() const {
  double k = 0; // serial: a fixed summation order, so energies are thread-count independent
  for (std::size_t n = 0; n < bodies.size(); ++n)
    k += 0.5 * bodies.m[n] * bodies.v[n].squaredNorm();
  return k;
}

EnergyLedger Scene::energy() const {
  EnergyLedger l;
  l.potential["kinetic"] = kineticEnergy();
  for (auto& e : engines_) e->reportEnergy(*this, l);
  return l;
}

const Material& Scene::material(std::int32_t id) const {
  if (id < 0 || static_cast<std::size_t>(id) >= materials.size())
    throw ConfigError("material id " + std::to_string(id) + " is not defined");
  return materials[static_cast<std::size_t>(id)];
}

} // namespace spall
