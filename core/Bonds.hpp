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

// A committed bond rupture (step, time, bond, midpoint, cause; docs/model.md §3); the two bodies
// follow from the bond. 48 B: a step may commit a third of a block's bonds.
struct RuptureEvent {
  RuptureEvent() {} // uninitialised: BondForce sizes the log for a step's events, then fills it
  RuptureEvent(std::int64_t step, double time, std::uint32_t bond, const Vec3& midpoint,
               RuptureCause cause)
      : step(step), time(time), midpoint(midpoint), bond(bond), cause(cause) {}
  std::int64_t step;
  double time;
  Vec3 midpoint;
  std::uint32_t bond;
  RuptureCause cause;
};
static_assert(sizeof(RuptureEvent) == 48);

} // namespace spall
