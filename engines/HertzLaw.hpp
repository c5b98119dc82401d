#pragma once
// Frictionless Hertz contact, docs/model.md §4 (thesis 4.2.1, eq. 4.6), for every overlapping pair
// of the collider's candidate list, bonded or not:
//   F = 4/3 E* sqrt(R*) d^(3/2),  d = r_i + r_j - |x_j - x_i| > 0, repulsive along the centre line,
//   1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j,  1/R* = 1/r_i + 1/r_j.
// The option contact = elastic_plastic (engines/ElasticPlasticContact.hpp) replaces eq. 4.6 past a
// yield pressure and keeps the per-pair history it needs.
// Once per step, at the committed state, its validity monitor (engines/HertzValidity.hpp) tracks
// the largest overlap / R* per contact class; a run past 0.1 ends with a warning on stderr.
// With bond_force in the scene, the elastic law hands the contacts between face neighbours of its
// lattice blocks to the lattice bond pass (BondForce::takeFaceContacts), which adds them in the
// same per-site sums; addForces then evaluates only the other candidate pairs. Everything else
// (committed pair forces, energy, stiffness, the monitor) still reads every candidate pair.
#include "core/CentralForces.hpp"
#include "core/Config.hpp"
#include "core/Engine.hpp"
#include "core/StateIO.hpp"
#include "engines/ElasticPlasticContact.hpp"
#include "engines/HertzContact.hpp"
#include "engines/HertzValidity.hpp"
#include <utility>
#include <vector>

namespace spall {

class BondForce;

class HertzLaw : public ForceEngine {
public:
  explicit HertzLaw(Params& p);
  void setup(Scene& s) override;
  void addForces(const Scene& s, const State& st, Vec3* f) override;
  // Commit: the plastic history and the validity monitor.
  void step(Scene& s) override {
    if (plastic_.enabled()) plastic_.commit(s);
    validity_.observe(s);
  }
  void finish(Scene& s) override;
  void reportSummary(const Scene& s, std::map<std::string, std::string>& out) const override;
  void addStiffness(const Scene& s, std::vector<double>& rowSum) const override;
  void reportEnergy(const Scene& s, EnergyLedger& l) const override;
  // The validity monitor, of the committed state.
  const HertzValidity& validity() const { return validity_; }
  bool fillsContactForces() const override { return true; }
  // The pair forces at the committed state, through the vectorised pass (Scene::pairForces).
  void addCommittedPairForces(const Scene& s, std::vector<Vec3>& out) override;
  const ElasticPlasticContact& plastic() const { return plastic_; }
  // The validity monitor's peaks and the plastic history; the per-pair caches are refilled (a
  // restored contact list may carry the rebuild count they were filled for).
  void saveState(StateWriter& w) const override { w.put(validity_, plastic_); }
  void restoreState(StateReader& r) override {
    r.get(validity_, plastic_);
    indexed_ = {-1, 0};
  }

  std::size_t memoryBytes() const; // allocated by the per-pair arrays
  // The candidate pairs addForces evaluates (all but those the lattice bond pass takes), of the
  // contact list it last evaluated.
  std::size_t evaluatedPairs() const { return rest_.active ? rest_.i.size() : indexed_.second; }

private:
  ContactLaw lawOf(const Scene& s, Index i, Index j) const; // eq. 4.6 of bodies i and j
  double eStar(const Scene& s, Index i, Index j) const;     // of bodies i and j
  double eStar(const Scene& s, std::size_t pair) const;     // of a candidate pair
  // laws_, lawOf_, gather_ or rest_ for the current contact list (if it changed since the last
  // call).
  void indexContacts(const Scene& s);
  void indexLaws(const Scene& s);
  void indexRest(const Scene& s); // rest_, if the lattice pass takes some of the pairs
  // eq. 4.6 into coef for the pairs (i, j), of laws lawOf (empty: one law) at the state st.
  void fillHertzCoefficients(const State& st, const std::vector<Index>& i,
                             const std::vector<Index>& j, const std::vector<std::uint32_t>& lawOf,
                             std::vector<double>& coef) const;
  double stiffnessOverlap_; // overlap / R* assumed for the time-step estimate
  std::size_t nMat_ = 0;
  std::vector<double> eStarTable_;
  // The distinct laws of the candidate pairs and each pair's (none if there is one law), for the
  // contact list indexed_: a lattice has one or two (and one per tool), so 4 B per pair instead of
  // two doubles (polydisperse packings: one law per pair).
  std::vector<ContactLaw> laws_;
  std::vector<std::uint32_t> lawOf_;
  std::vector<double> coef_; // force / distance of each pair at the last evaluation
  CentralGather gather_;     // coef_ into forces per body
  // The bond force whose lattice pass took the face contacts, or null.
  const BondForce* faceTaker_ = nullptr;
  // With faceTaker_: the pairs it does not take (ascending), their laws (if lawOf_ is used),
  // coefficients and gather. Active if it takes some: then gather_ and coef_ are not built for
  // addForces (memory: few bodies have such a pair).
  struct Rest {
    bool active = false;
    std::vector<Index> i, j;
    std::vector<std::uint32_t> lawOf;
    std::vector<double> coef;
    SparseGather gather;
  } rest_;
  // Contacts::rebuilds and size when laws_, lawOf_ and gather_ were filled.
  std::pair<std::int64_t, std::size_t> indexed_{-1, 0};
  HertzValidity validity_;
  ElasticPlasticContact plastic_;
};

} // namespace spall
