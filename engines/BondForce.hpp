#pragma once
// The bond_force engine: the sine law of engines/BondLaw.hpp on every bond of the scene, rupture
// committed at the end of the step (docs/model.md §3). The bonds of lattice blocks are evaluated
// per site (engines/LatticeBonds.hpp), every other bond through its stored pair (general path);
// both give bitwise the same forces.
#include "core/Config.hpp"
#include "core/Csr.hpp"
#include "core/Engine.hpp"
#include "core/StateIO.hpp"
#include "engines/BondLaw.hpp"
#include "engines/LatticeBonds.hpp"
#include <functional>
#include <vector>

namespace spall {

class BondForce : public ForceEngine {
public:
  explicit BondForce(Params& p);
  void setup(Scene& s) override;
  void addForces(const Scene& s, const State& st, Vec3* f) override;
  void step(Scene& s) override; // rupture commit
  void addStiffness(const Scene& s, std::vector<double>& rowSum) const override;
  void reportEnergy(const Scene& s, EnergyLedger& l) const override;
  void reportSummary(const Scene& s, std::map<std::string, std::string>& out) const override;
  const BondLaw& law(std::size_t bond) const { return lawIn(runOf(bond), bond); }
  std::size_t broken() const { return broken_; }
  BondReading reading() const { return reading_; }
  std::size_t latticeBonds() const; // bonds evaluated per site (the rest: general path)
  std::size_t memoryBytes() const;  // allocated by this engine's arrays
  // Call after editing s.bonds.intact outside this engine (the lattice path keeps its own bits).
  void readIntact(const Scene& s);
  // The coupling with a contact law (HertzLaw::setup): the lattice pass adds the contacts between
  // face neighbours of every lattice block whose bodies share one radius and material, with the
  // law lawOf(i, j) of such a pair, to its face bonds' coefficients (engines/LatticeBonds.hpp),
  // also for blocks set up after the call. Taken for one contact law only: false if another
  // took them. The law skips the pairs takesContact(i, j) in its force pass.
  using ContactLawOf = std::function<ContactLaw(Index i, Index j)>;
  bool takeFaceContacts(const Scene& s, ContactLawOf lawOf);
  bool takesContact(Index i, Index j) const;
  void saveState(StateWriter& w) const override { w.put(broken_, fractureEnergy_); }
  void restoreState(StateReader& r) override; // bond states are scene data

private:
  // The laws of the bonds [first, the next run's first): the general bonds' from gLaw_; a
  // lattice block's by bond length where each of its lengths has one law (one material and
  // radius: three entries), else per bond.
  struct LawRun {
    std::size_t first;
    bool general;       // laws_[gLaw_[offset + bond - first]]
    bool byLength;      // laws_[lawTable_[offset + b0 entry]], else [offset + bond - first]
    std::size_t offset; // into gLaw_ or lawTable_
  };
  const LawRun& runOf(std::size_t bond) const;
  std::uint32_t lawIndexIn(const LawRun& run, std::size_t bond) const {
    const std::uint32_t* table = run.general ? gLaw_.data() : lawTable_.data();
    return table[run.offset + (run.byLength ? bonds_->b0.entry(bond) : bond - run.first)];
  }
  const BondLaw& lawIn(const LawRun& run, std::size_t bond) const {
    return laws_[lawIndexIn(run, bond)];
  }
  // sum + the rupture energies of the bonds (ascending, from the given ranges), in their order.
  double addRuptureEnergies(double sum, const std::vector<std::uint32_t>& bonds,
                            const std::vector<std::pair<std::size_t, std::size_t>>& ranges) const;
  void addLatticeRun(const Bonds& b, std::size_t first, std::size_t end,
                     const std::vector<std::uint32_t>& lawOf);
  template <class F> void forEachLaw(F f) const; // f(bond, its law), ascending
  void passFaceContacts(const Scene& s);         // contactLawOf_'s to the blocks

  BondReading reading_;
  std::vector<BondLaw> laws_;           // distinct laws
  std::vector<LawRun> runs_;            // ascending first, from bond 0
  std::vector<std::uint32_t> lawTable_; // the lattice blocks' law indices
  std::vector<LatticeBonds> blocks_;    // lattice blocks evaluated per site
  std::vector<std::uint32_t> general_;  // the other bonds
  std::vector<Index> gi_, gj_;          // and their ends
  std::vector<double> gb0_;             // and their lengths
  std::vector<std::uint32_t> gLaw_;     // and their laws
  std::vector<double> coef_;            // F / |d| of each general bond at the last evaluation
  Csr byBody_;                          // over general_ positions
  const Bonds* bonds_ = nullptr;        // the scene's: restoreState, laws by length
  ContactLawOf contactLawOf_;           // of the contact law that took the face contacts
  std::size_t broken_ = 0;
  double fractureEnergy_ = 0;
};

} // namespace spall
