#pragma once
// The per-body gather of central pair forces (bond force, Hertz law): the force on body n from
// pair p is coef[p] (x_other - x_n) whichever end n is; i[p] ^ j[p] ^ n is the other end. Each
// body sums its pairs in ascending p (core/Csr.hpp), so the forces do not depend on threading.
#include "core/Csr.hpp"
#include <cstddef>
#include <cstdint>
#include <vector>

namespace spall {

// The gather of one pair list. Bodies with 1..kSlots pairs (a lattice's Hertz candidates are its
// face neighbours, at most 6) go through fixed slots, so the loop has no data-dependent trip count
// and no index chain through the pair list: per slot, in 32 bits, the pair relative to the body's
// lowest pair and the other end relative to the body (a body whose pairs or neighbours lie too far
// apart for that, past about 114 x 114 sites per lattice plane, and a body with no or more than
// kSlots pairs sum over the CSR). A short list is padded with its last pair and the body itself as
// the other end: coef (x_n - x_n) = +0 or -0 for any finite coef, and a sum that starts at +0 and
// only adds is never -0, so the padding leaves every sum's bits as they are (a non-finite
// coefficient makes the sum non-finite with or without it).
class CentralGather {
public:
  static constexpr std::uint32_t kSlots = 6;
  // For the pair list (i, j) byBody was built from; call again whenever it changes.
  void build(const Csr& byBody, const Index* i, const Index* j);
  // f[n] += sum over n's pairs of coef[p] (x_other - x_n), for every body n < nBodies.
  void add(const Csr& byBody, const Index* i, const Index* j, const double* coef, const Vec3* x,
           Vec3* f, std::size_t nBodies) const;
  std::size_t memoryBytes() const { return 4 * (base_.capacity() + slot_.capacity()); }

private:
  std::vector<std::uint32_t> base_; // per body: its lowest pair, or kCsr
  std::vector<std::uint32_t> slot_; // kSlots per body: pair - base, 3 (other - body)
};

// The same sums for a pair list that few of the bodies have a pair in (HertzLaw's pairs that the
// lattice bond pass does not take): over the CSR of only those bodies, so there is neither an
// array nor a loop over every body.
class SparseGather {
public:
  // For the pair list (i, j) over nBodies bodies; call again whenever it changes.
  void build(std::size_t nBodies, const std::vector<Index>& i, const std::vector<Index>& j);
  // f[n] += sum over n's pairs of coef[p] (x_other - x_n), for every body n with a pair.
  void add(const Index* i, const Index* j, const double* coef, const Vec3* x, Vec3* f) const;
  std::size_t memoryBytes() const {
    return 4 * (bodies_.capacity() + byBody_.start.capacity() + byBody_.entry.capacity());
  }

private:
  std::vector<Index> bodies_; // the bodies with a pair, ascending
  Csr byBody_;                // by position in bodies_
};

// The same sum for a pair list without slots: every body through the CSR.
inline void gatherCentralForces(const Csr& byBody, const Index* i, const Index* j,
                                const double* coef, const Vec3* x, Vec3* f, std::size_t nBodies) {
  CentralGather().add(byBody, i, j, coef, x, f, nBodies);
}

} // namespace spall
