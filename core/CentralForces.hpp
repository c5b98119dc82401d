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
// face neighbours, at most 6) go through fixed slots: kSlots pair indices per body, the list
// padded with its last pair flagged, whose coefficient is masked to +0. The loop then has no
// data-dependent trip count and no branch (1.5x faster for the 49^3 block's Hertz candidates). A
// padded term is +0 or -0, and a sum that starts at +0 and only adds is never -0, so the padding
// leaves every sum's bits as they are; the other bodies sum over the CSR as before.
class CentralGather {
public:
  static constexpr std::uint32_t kSlots = 6;
  // For the pair list byBody was built from; call again whenever it changes.
  void build(const Csr& byBody);
  // f[n] += sum over n's pairs of coef[p] (x_other - x_n), for every body n < nBodies.
  void add(const Csr& byBody, const Index* i, const Index* j, const double* coef, const Vec3* x,
           Vec3* f, std::size_t nBodies) const;
  std::size_t memoryBytes() const { return 4 * slot_.capacity(); }

private:
  std::vector<std::uint32_t> slot_; // kSlots per body: pair | kPad, or kCsr in the first slot
};

// The same sum for a pair list without slots: every body through the CSR.
inline void gatherCentralForces(const Csr& byBody, const Index* i, const Index* j,
                                const double* coef, const Vec3* x, Vec3* f, std::size_t nBodies) {
  CentralGather().add(byBody, i, j, coef, x, f, nBodies);
}

} // namespace spall
