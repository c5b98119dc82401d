#pragma once
// Porous bonded microstructures (docs/model.md §1-3, §7; thesis 4.1): particles on a primitive
// cubic lattice, porosity by nested seeded deletion, 26-neighbour bonds. Boundary layers are fixed
// by the boundary_conditions engine (engines/BoundaryConditions).
#include "core/Scene.hpp"
#include <array>
#include <string>
#include <vector>

namespace spall {

struct LatticeSpec {
  Vec3 origin = Vec3::Zero();         // lower corner of the box [m]
  Vec3 size = Vec3(1e-6, 1e-6, 1e-6); // Lx Ly Lz [m]
  std::int64_t count = 0;             // target particle count of the dense box, or
  double radius = 0;                  // particle radius [m] (used when count == 0)
  double porosity = 0;                // fraction of lattice sites deleted, [0, 1)
  std::uint64_t seed = 1;             // deletion permutation seed
  std::int32_t material = 0;
  bool bonds = true;
  GroupId group = 0; // of every particle
};

struct LatticeReport {
  std::array<int, 3> cells{}; // nx ny nz
  double spacing = 0, radius = 0;
  std::size_t sites = 0, particles = 0, deleted = 0;
  double porosity = 0;                       // achieved: deleted / sites
  std::array<std::size_t, 3> bondsByClass{}; // face, edge, corner neighbours
  std::size_t firstBody = 0;                 // index of the first particle in the scene
  std::size_t bonds() const { return bondsByClass[0] + bondsByClass[1] + bondsByClass[2]; }
};

// Sites above this are refused (the deletion permutation is 32-bit; memory long before that).
inline constexpr std::size_t kMaxLatticeSites = 50'000'000;

// Spacing, radius, cells and sites of the box without building it; throws ConfigError for a bad
// specification or a count above kMaxLatticeSites.
LatticeReport latticeGeometry(const LatticeSpec& spec);

// Appends the block to the scene (bodies and bonds). Body ids are lattice site numbers
// (ix + nx (iy + ny iz)) offset by firstId, so one seed gives nested microstructures with
// matching ids. Throws ConfigError for a bad specification.
LatticeReport buildLattice(Scene& scene, const LatticeSpec& spec, BodyId firstId = 0);

} // namespace spall
