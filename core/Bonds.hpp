#pragma once
// Cohesive bonds between particles (docs/model.md §3). A broken bond stays in the arrays as
// inactive (its break step is in the scene's rupture log); bonds are never erased, so bond indices
// are stable for output and logs.
#include "core/BondLengths.hpp"
#include "core/Types.hpp"
#include <array>
#include <vector>

namespace spall {

// The bonds [firstBond, firstBond + bonds) of a lattice block as core/Microstructure built them:
// bodies [firstBody, firstBody + particles) in site order with id = firstId + site
// (ix + nx (iy + ny iz)), per body its bonds to the present ones of the 13 forward neighbours
// (dz, dy, dx ascending lexicographically). BondForce evaluates such bonds per site.
struct BondLattice {
  std::array<int, 3> cells{}; // nx ny nz
  Index firstBody = 0;
  std::size_t particles = 0;
  BodyId firstId = 0;
  std::size_t firstBond = 0, bonds = 0;
};

struct Bonds {
  std::vector<Index> i, j;           // body indices, i < j
  BondLengths b0;                    // equilibrium length = initial centre distance [m]
  std::vector<std::uint8_t> intact;  // 1 intact, 0 broken
  std::vector<BondLattice> lattices; // lattice blocks among them (built, not checkpointed)

  std::size_t size() const { return i.size(); }
  void add(Index a, Index b, double length);
  void reserve(std::size_t n);
  std::size_t countBroken() const;
};

// Why a bond broke: ruptures.csv and checkpoints hold its name (ruptureCauseName).
enum class RuptureCause : std::uint8_t { Tension };
const char* ruptureCauseName(RuptureCause c);
bool ruptureCauseValid(std::uint8_t c);

// A committed bond rupture (docs/model.md §3): the bond, the midpoint of its two bodies at the
// commit, why; the bodies follow from the bond, the step and time from the commit (Ruptures). 32 B:
// a step may commit a third of a block's bonds.
struct RuptureEvent {
  RuptureEvent() {} // uninitialised: BondForce sizes the log for a step's events, then fills it
  RuptureEvent(std::uint32_t bond, const Vec3& midpoint, RuptureCause cause)
      : midpoint(midpoint), bond(bond), cause(cause) {}
  Vec3 midpoint;
  std::uint32_t bond;
  RuptureCause cause;
};
static_assert(sizeof(RuptureEvent) == 32);

// The scene's rupture log: the events in commit order, and the step and time of each commit (one
// per step that broke bonds), so that no event repeats them.
class Ruptures {
public:
  std::size_t size() const { return events_.size(); }
  bool empty() const { return events_.empty(); }
  const RuptureEvent& operator[](std::size_t e) const { return events_[e]; }
  std::vector<RuptureEvent>::const_iterator begin() const { return events_.begin(); }
  std::vector<RuptureEvent>::const_iterator end() const { return events_.end(); }
  std::int64_t step(std::size_t e) const { return commitOf(e).step; } // of event e's commit
  double time(std::size_t e) const { return commitOf(e).time; }
  // n more events committed at (step, time), left uninitialised: the first of them.
  RuptureEvent* append(std::size_t n, std::int64_t step, double time);
  void push_back(std::int64_t step, double time, const RuptureEvent& e) {
    *append(1, step, time) = e;
  }
  void clear() { events_.clear(), commits_.clear(); }

private:
  struct Commit {
    std::int64_t step;
    double time;
    std::size_t first; // event
  };
  const Commit& commitOf(std::size_t e) const;
  std::vector<RuptureEvent> events_;
  std::vector<Commit> commits_;
};

} // namespace spall
