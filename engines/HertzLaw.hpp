#pragma once
// Frictionless Hertz contact, docs/model.md §4 (thesis 4.2.1, eq. 4.6), for every overlapping pair
// of the collider's candidate list, bonded or not:
//   F = 4/3 E* sqrt(R*) d^(3/2),  d = r_i + r_j - |x_j - x_i| > 0, repulsive along the centre line,
//   1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j,  1/R* = 1/r_i + 1/r_j.
// The option contact = elastic_plastic (engines/ElasticPlasticContact.hpp) replaces eq. 4.6 past a
// yield pressure and keeps the per-pair history it needs.
// Once per step, at the committed state, its validity monitor (engines/HertzValidity.hpp) tracks
// the largest overlap / R* per contact class; a run past 0.1 ends with a warning on stderr.
#include "core/CentralForces.hpp"
#include "core/Config.hpp"
#include "core/Engine.hpp"
#include "core/StateIO.hpp"
#include "engines/ElasticPlasticContact.hpp"
#include "engines/HertzValidity.hpp"
#include <utility>
#include <vector>

namespace spall {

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

  struct PairLaw { // eq. 4.6 of a candidate pair
    double reach;  // r_i + r_j
    double coef;   // 4/3 E* sqrt(R*)
  };
  std::size_t memoryBytes() const; // allocated by the per-pair arrays

private:
  PairLaw pairLaw(const Scene& s, std::size_t pair) const;
  double eStar(const Scene& s, std::size_t pair) const;
  // laws_, lawOf_ and gather_ for the current contact list (if it changed since the last call).
  void indexContacts(const Scene& s);
  void fillHertzCoefficients(const Scene& s, const State& st); // eq. 4.6 into coef_
  double stiffnessOverlap_; // overlap / R* assumed for the time-step estimate
  std::size_t nMat_ = 0;
  std::vector<double> eStarTable_;
  // The distinct laws of the candidate pairs and each pair's (none if there is one law), for the
  // contact list indexed_: a lattice has one or two (and one per tool), so 4 B per pair instead of
  // two doubles (polydisperse packings: one law per pair).
  std::vector<PairLaw> laws_;
  std::vector<std::uint32_t> lawOf_;
  std::vector<double> coef_; // force / distance of each pair at the last evaluation
  CentralGather gather_;     // coef_ into forces per body
  // Contacts::rebuilds and size when laws_, lawOf_ and gather_ were filled.
  std::pair<std::int64_t, std::size_t> indexed_{-1, 0};
  HertzValidity validity_;
  ElasticPlasticContact plastic_;
};

} // namespace spall
