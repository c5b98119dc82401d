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

// A committed bond rupture (step, time, pair, midpoint, cause; docs/model.md §3).
struct RuptureEvent {
  RuptureEvent() {} // uninitialised: BondForce sizes the log for a step's events, then fills it
  RuptureEvent(std::int64_t step, double time, std::size_t bond, BodyId a, BodyId b,
               const Vec3& midpoint, const char* cause)
      : step(step), time(time), bond(bond), a(a), b(b), midpoint(midpoint), cause(cause) {}
  std::int64_t step;
  double time;
  std::size_t bond;
  BodyId a, b;
  Vec3 midpoint;
  const char* cause;
};

} // namespace spall
