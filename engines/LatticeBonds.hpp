#pragma once
// The bonds of one lattice block (core/Bonds BondLattice) evaluated per site instead of per stored
// bond: the positions copied onto the block's site grid padded by one layer (structure of
// arrays), per site one intact bit for each of the 13 forward neighbour directions, per direction
// one length b0 and one law (engines/BondLaw.hpp). No bond indices, lengths or per-bond forces
// are read. Each site sums its own 26 bonds in ascending bond index (backward directions first,
// then forward), the order in which BondForce's general path sums a body's bonds: both paths give
// bitwise the same forces, for any thread count, without atomics.
// On request (BondForce::takeFaceContacts) the pass also adds the Hertz contacts between face
// neighbour sites, each pair's coefficient added to its face bond's, instead of HertzLaw's pass.
#include "core/AlignedVector.hpp"
#include "core/Bonds.hpp"
#include "engines/BondLaw.hpp"
#include "engines/HertzContact.hpp"
#include <array>
#include <cstddef>
#include <tbb/enumerable_thread_specific.h>
#include <vector>

namespace spall {

class Scene;

class LatticeBonds {
public:
  static constexpr int kForward = 13;
  // Takes over the block's bonds if they are still its 26-neighbour bonds in build order with one
  // law per direction (lawOf / laws as BondForce found them); false leaves them to the general
  // path (bonds edited or reordered after the build, mixed radii or materials).
  bool setup(const Scene& s, const BondLattice& block, const std::vector<std::uint32_t>& lawOf,
             const std::vector<BondLaw>& laws);
  std::size_t firstBond() const { return firstBond_; }
  std::size_t endBond() const { return firstBond_ + bondCount_; }
  Index firstBody() const { return firstBody_; }
  std::size_t bodies() const { return site_.size(); }
  // Reads the intact bits from the scene's bond flags (after setup, a restore, or an edit).
  void readIntact(const Bonds& b);
  // From now on addForces adds, for every pair of bodies on face neighbour sites, bonded or not,
  // the Hertz force of eq. 4.6 with the given law (the block's one radius and material).
  void takeFaceContacts(const ContactLaw& law) { contact_ = law, contacts_ = true; }
  // Whether addForces adds the contact of bodies i and j (any order).
  bool takesContact(Index i, Index j) const;
  // Adds the block's bond forces (and face contacts) at positions x to f (both indexed by body).
  void addForces(const Vec3* x, Vec3* f);
  // Whether an intact bond of the block is past delta at positions x: one vectorised pass over
  // the sites, so that BondForce::step looks for the block's ruptures only in steps that have one.
  bool anyPastDelta(const Vec3* x);
  // Breaks the intact bonds past delta at the positions of the last anyPastDelta (BondForce::step's
  // rupture commit): clears their bits and appends their bond indices to broken, ascending.
  void breakPastDelta(std::vector<std::uint32_t>& broken);
  std::size_t memoryBytes() const; // allocated by the arrays

private:
  void scatter(const Vec3* x);                  // positions onto the site grid
  bool isFace(std::ptrdiff_t siteOffset) const; // between face neighbour sites
  std::array<int, 3> cells_{};
  std::ptrdiff_t row_ = 0, plane_ = 0; // padded row and plane lengths (plane_ a multiple of 8)
  std::ptrdiff_t firstSite_ = 0;       // of a plane (ix = iy = 0), from its start: a multiple of 8
  std::array<std::ptrdiff_t, kForward> offset_{}, dz_{}; // forward neighbour: site offset, dz
  std::array<BondLaw, kForward> law_{};
  std::array<double, kForward> b0_{};
  std::array<double, kForward> held_{}; // largest squared length that holds (RuptureLimit.hpp)
  ContactLaw contact_{};                // of the face contacts, if contacts_
  bool contacts_ = false;
  Index firstBody_ = 0;
  std::size_t firstBond_ = 0, bondCount_ = 0;
  std::vector<std::uint32_t> site_;      // padded site of each body of the block
  std::vector<std::uint32_t> bondStart_; // first bond of each body, relative to firstBond_
  std::vector<std::uint32_t> rowStart_;  // first body of each (iy, iz) row, and the end
  std::vector<std::uint16_t> built_;     // per padded site: forward bonds built
  std::vector<std::uint16_t> intact_;    // per padded site: forward bonds intact
  std::vector<std::uint16_t> past_;      // per in-plane site: anyPastDelta's past-delta bonds
  std::vector<std::size_t> pastCount_;   // and their number per plane (from index 1)
  AlignedVector<double> xs_, ys_, zs_;   // positions per padded site (far where no body)
  tbb::enumerable_thread_specific<AlignedVector<double>> window_; // coefficients of two planes
};

} // namespace spall
