#include "engines/LatticeBonds.hpp"
#include "core/Parallel.hpp"
#include "core/Scene.hpp"
#include "core/VectorClones.hpp"
#include "engines/RuptureLimit.hpp"
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <utility>

namespace spall {

namespace {
// Where no body is: far from every body, so a bond to it has F = 0 (u > delta) and 0 / |d| = 0,
// and a face contact with it no overlap.
constexpr double kFar = 1e100;

// Unaligned loads and stores of Lanes (core/VectorClones.hpp) through a vector type of 8-byte
// alignment; by reference (a function returning a 64-byte vector changes the ABI in the baseline
// clone).
using UnalignedLanes = double __attribute__((vector_size(64), aligned(8), may_alias));
inline const Lanes& load(Lanes& v, const double* p) {
  v = *reinterpret_cast<const UnalignedLanes*>(p);
  return v;
}
inline void store(double* p, const Lanes& v) {
  *reinterpret_cast<UnalignedLanes*>(p) = v;
}

// eq. 4.7: u = |xj - xi| - b0; a broken bond: 0 (a bit select, branch-free). Of doubles or Lanes.
template <class T, class Intact>
[[gnu::always_inline]] inline T coefficient(const BondLaw& law, double b0, T len, Intact intact) {
  return blend(intact, law.force<T>(len - b0), T{}) / len;
}

// G directions of one bondCoefficients loop: site offset, bit in the intact bits, law, b0 and
// where the plane's coefficients go.
template <int G> struct Directions {
  std::array<std::ptrdiff_t, G> offset;
  std::array<int, G> bit;
  std::array<BondLaw, G> law;
  std::array<double, G> b0;
  std::array<double*, G> coef;
};

// coef[g][i] = intact F(u) / |d| of the bond from site i to site i + offset[g], for the sites
// [0, n) of a plane (n a multiple of 8) and G directions, the first C of them face directions of a
// block that takes its face contacts: plus the pair's Hertz coefficient, HertzLaw's to the bit
// (engines/HertzContact.hpp: the same |d|). The force on i is coef (x_j - x_i). The arithmetic is
// the general path's (BondForce.cpp bondCoefficients) operation for operation, written with
// explicit Lanes (g++'s own vectorisation of the loop took 32 slots per iteration, from the 16-bit
// intact bits, and spilled). The G directions share the own sites' loads and bits. In chunks of
// sites, each iteration computes the law and division of 8 slots and the square roots of the 8
// slots one chunk ahead: short independent chains, so that the divider (square roots and
// divisions) and the other units work at once. A free function over restrict pointers kept out of
// line, cloned per vector width (core/VectorClones.hpp). Two sites without a body give 0 / 0: only
// sites without a body read that coefficient.
template <int G, int C>
[[gnu::noinline, SPALL_VECTOR_CLONES]] void
bondCoefficients(int n, const double* __restrict x, const double* __restrict y,
                 const double* __restrict z, const std::uint16_t* __restrict bits,
                 Directions<G> dir, ContactLaw contact) {
  constexpr int kChunk = 128;
  alignas(64) double lengths[2][G][kChunk];
  auto measure = [&](int i, double(*len)[kChunk], int at) {
    Lanes xi, yi, zi, xj, yj, zj;
    load(xi, x + i), load(yi, y + i), load(zi, z + i);
    for (int g = 0; g < G; ++g) {
      const std::ptrdiff_t o = dir.offset[g] + i;
      store(len[g] + at,
            bondLength<Lanes>(load(xj, x + o) - xi, load(yj, y + o) - yi, load(zj, z + o) - zi));
    }
  };
  auto coefficients = [&](int i, double(*len)[kChunk], int at) {
    LaneMask b;
    for (int l = 0; l < kLanes; ++l) b[l] = bits[i + l];
    for (int g = 0; g < G; ++g) {
      Lanes l;
      load(l, len[g] + at);
      Lanes c = coefficient(dir.law[g], dir.b0[g], l, (b & std::int64_t{1} << dir.bit[g]) != 0);
      if (g < C) c += hertzCoefficient<Lanes>(l, contact.reach, contact.coef);
      store(dir.coef[g] + i, c);
    }
  };
  for (int i = 0; i < std::min(kChunk, n); i += kLanes) measure(i, lengths[0], i);
  for (int c = 0, p = 0; c < n; c += kChunk, p ^= 1) {
    const int m = std::min(kChunk, n - c), ahead = std::clamp(n - c - kChunk, 0, kChunk);
    int i = 0;
    for (; i < ahead; i += kLanes)
      measure(c + kChunk + i, lengths[p ^ 1], i), coefficients(c + i, lengths[p], i);
    for (; i < m; i += kLanes) coefficients(c + i, lengths[p], i);
  }
}

// bondCoefficients for the directions ds[0, G), the first C with the face contact law.
template <int G, int C>
void directionCoefficients(int n, const double* x, const double* y, const double* z,
                           const std::uint16_t* bits, const int* ds, const std::ptrdiff_t* offset,
                           const BondLaw* law, const double* b0, const ContactLaw& contact,
                           double* const* coef) {
  Directions<G> dir;
  for (int g = 0; g < G; ++g) {
    const int d = ds[g];
    dir.offset[g] = offset[d], dir.bit[g] = d, dir.law[g] = law[d], dir.b0[g] = b0[d];
    dir.coef[g] = coef[d];
  }
  bondCoefficients<G, C>(n, x, y, z, bits, dir, contact);
}

// coef[d][i] = bondCoefficients' coefficient of direction d, for the sites [0, n) of a plane and
// the directions d in the bit set dirs, those in faces with the face contact law. Two directions
// per loop: each face direction with a plain one, then the plain ones. Measured in a driver over
// the 49^3 bench block's grid against one direction per loop (in tiles of 256 sites x 13
// directions): 0.88-0.90x; the face directions paired with each other 0.90, three directions per
// loop 0.92, six and seven 0.95, all 13 1.03; chunks of 256 / 512 sites 1.015 / 1.05x those of 128.
void planeCoefficients(int n, const double* x, const double* y, const double* z,
                       const std::ptrdiff_t* offset, const std::uint16_t* bits, unsigned dirs,
                       unsigned faces, const BondLaw* law, const double* b0,
                       const ContactLaw& contact, double* const* coef) {
  std::array<int, LatticeBonds::kForward> face, plain, order;
  int faceCount = 0, plainCount = 0, count = 0;
  for (int d = 0; d < LatticeBonds::kForward; ++d)
    if ((dirs >> d) & 1u) ((faces >> d) & 1u ? face[faceCount++] : plain[plainCount++]) = d;
  for (int k = 0; k < std::max(faceCount, plainCount); ++k) { // the face ones first in a pair
    if (k < faceCount) order[count++] = face[k];
    if (k < plainCount) order[count++] = plain[k];
  }
  for (int k = 0; k < count; k += 2) {
    auto isFace = [&](int j) { return j < count && ((faces >> order[j]) & 1u); };
    const int withFace = isFace(k) + isFace(k + 1);
    const auto run = k + 1 == count
                         ? (withFace ? directionCoefficients<1, 1> : directionCoefficients<1, 0>)
                     : withFace == 2 ? directionCoefficients<2, 2>
                     : withFace      ? directionCoefficients<2, 1>
                                     : directionCoefficients<2, 0>;
    run(n, x, y, z, bits, order.data() + k, offset, law, b0, contact, coef);
  }
}

// out = the 8 doubles from lane k (0 <= k <= 8) of the 16 in a and b: an unaligned vector taken
// from two aligned ones.
template <int k>
[[gnu::always_inline]] inline void shifted(Lanes& out, const Lanes& a, const Lanes& b) {
  using Index = std::int64_t __attribute__((vector_size(64)));
  if constexpr (k == 0)
    out = a;
  else if constexpr (k == 8)
    out = b;
  else
    out = __builtin_shuffle(a, b, Index{k, k + 1, k + 2, k + 3, k + 4, k + 5, k + 6, k + 7});
}

// s[k] += coef[e][i..] (p[k][j..] - own[k]) for the sites i..i+7 (i a multiple of 8 from the
// plane's cache-line-aligned first site) and their neighbours j = i + dx + dy row + dz plane of one
// row (dy, dz), dx = -1, 0, 1 (the site itself left out), e counting the 26 neighbours in ascending
// offset. The row's positions come from two aligned loads and shifts: unaligned loads of them
// straddled two cache lines and took a third of the sums' time. In a row that starts on a line
// dx = -1 stays an unaligned load (a third aligned vector per coordinate made g++ spill: rows of
// a length 0 mod 8 ran 1.3x slower than before). q, the row's offset mod 8, follows from
// kRowMod8 = row mod 8 (plane is a multiple of 8).
template <int kRowMod8, int dy, int dz>
[[gnu::always_inline]] inline void
addRow(const double* const* p, std::ptrdiff_t i, std::ptrdiff_t row, std::ptrdiff_t plane,
       const double* const* __restrict coef, const Lanes* own, Lanes* s) {
  constexpr int q = ((kRowMod8 * dy) % 8 + 8) % 8;
  constexpr int rank = (dz + 1) * 3 + dy + 1;              // of the row, 0..8
  constexpr int e0 = rank <= 4 ? 3 * rank : 3 * rank - 1;  // its first neighbour
  constexpr int e1 = dy == 0 && dz == 0 ? e0 + 1 : e0 + 2; // its last
  std::ptrdiff_t a = i + dy * row + dz * plane - q, after = a + kLanes;
  asm("" : "+r"(a), "+r"(after)); // else g++ merges the loads into unaligned ones
  Lanes v1[3], v2[3], c, xj;
  for (int k = 0; k < 3; ++k) load(v1[k], p[k] + a), load(v2[k], p[k] + after);
  auto term = [&](int e, auto shift) __attribute__((always_inline)) {
    load(c, coef[e] + i);
    for (int k = 0; k < 3; ++k) {
      if constexpr (decltype(shift)::value < 0) // a row on a line: dx = -1 from the line before
        load(xj, p[k] + a - 1);
      else
        shifted<decltype(shift)::value>(xj, v1[k], v2[k]);
      s[k] += c * (xj - own[k]);
    }
  };
  term(e0, std::integral_constant<int, q - 1>{});
  if constexpr (dy != 0 || dz != 0) term(e0 + 1, std::integral_constant<int, q>{});
  term(e1, std::integral_constant<int, q + 1>{});
  // Keeps g++ from building each sum as one expression of all 26 terms (TER), which loaded all 9
  // rows first and spilled them (0.73x time of the sums with it).
  asm volatile("" ::: "memory");
}

// The blocks of 8 sites of sumBonds for row mod 8 = kRowMod8; returns the first site left.
template <int kRowMod8>
[[gnu::always_inline]] inline int
sumBlocks(int n, const double* const* p, std::ptrdiff_t row, std::ptrdiff_t plane,
          const double* const* __restrict coef, double* const* f) {
  int i = 0;
  for (; i + kLanes <= n; i += kLanes) {
    Lanes own[3], s[3] = {};
    for (int k = 0; k < 3; ++k) load(own[k], p[k] + i);
    // The rows in ascending offset.
    addRow<kRowMod8, -1, -1>(p, i, row, plane, coef, own, s);
    addRow<kRowMod8, 0, -1>(p, i, row, plane, coef, own, s);
    addRow<kRowMod8, 1, -1>(p, i, row, plane, coef, own, s);
    addRow<kRowMod8, -1, 0>(p, i, row, plane, coef, own, s);
    addRow<kRowMod8, 0, 0>(p, i, row, plane, coef, own, s);
    addRow<kRowMod8, 1, 0>(p, i, row, plane, coef, own, s);
    addRow<kRowMod8, -1, 1>(p, i, row, plane, coef, own, s);
    addRow<kRowMod8, 0, 1>(p, i, row, plane, coef, own, s);
    addRow<kRowMod8, 1, 1>(p, i, row, plane, coef, own, s);
    for (int k = 0; k < 3; ++k) store(f[k] + i, s[k]);
  }
  return i;
}

// f[k][i] = sum over the 26 neighbours j of site i in ascending offset e (the order of its bonds'
// indices: bonds from backward neighbours, held by the neighbour, the farthest first, then its own
// forward bonds) of coef[e][i] (p[k][j] - p[k][i]), for the sites [0, n) of a plane (p: x, y, z
// from its first site, on a cache line): the general path's per-body gather, operation for
// operation. Each block of 8 sites keeps its sums in registers over its 26 bonds.
[[gnu::noinline, SPALL_VECTOR_CLONES]] void
sumBonds(int n, const double* __restrict x, const double* __restrict y, const double* __restrict z,
         std::ptrdiff_t row, std::ptrdiff_t plane, const double* const* __restrict coef,
         double* __restrict fx, double* __restrict fy, double* __restrict fz) {
  const double* p[3] = {x, y, z};
  double* f[3] = {fx, fy, fz};
  int i = 0;
  // One copy of the block loop per row mod 8, so that the shifts are constants.
  [&]<int... kRowMod8>(std::integer_sequence<int, kRowMod8...>) __attribute__((always_inline)) {
    ((row % 8 == kRowMod8 && (i = sumBlocks<kRowMod8>(n, p, row, plane, coef, f), true)) || ...);
  }
  (std::make_integer_sequence<int, 8>{});
  for (; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      double sum = 0;
      int e = 0;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if (dx || dy || dz)
              sum += coef[e++][i] * (p[k][i + dx + dy * row + dz * plane] - p[k][i]);
      f[k][i] = sum;
    }
}

// past[i] = the directions d whose intact bond from site i to site i + offset[d], i in [0, n), is
// past its rupture stretch (BondForce::step's criterion u > delta, as s > held:
// engines/RuptureLimit.hpp; a broken bond's comparison masked off by its bit). Blocks of 8 sites
// keep their mask in a register over the 13 directions (as sumBonds): one pass per direction
// converted each direction's 64-bit comparison lanes to 16 bits and merged them into past, and
// streamed the plane's positions 13 times.
[[gnu::noinline, SPALL_VECTOR_CLONES]] void
markPastDelta(int n, const double* __restrict x, const double* __restrict y,
              const double* __restrict z, const std::ptrdiff_t* __restrict offset,
              const double* __restrict held, const std::uint16_t* __restrict bits,
              std::uint16_t* __restrict past) {
  using Mask = std::int64_t __attribute__((vector_size(64)));
  int i = 0;
  for (; i + kLanes <= n; i += kLanes) {
    Lanes xi, yi, zi, xj, yj, zj;
    load(xi, x + i), load(yi, y + i), load(zi, z + i);
    Mask m = {};
    for (int d = 0; d < LatticeBonds::kForward; ++d) {
      const std::ptrdiff_t o = offset[d] + i;
      const Lanes dx = load(xj, x + o) - xi, dy = load(yj, y + o) - yi, dz = load(zj, z + o) - zi;
      m |= (dx * dx + dy * dy + dz * dz > held[d]) & (std::int64_t{1} << d);
    }
    for (int l = 0; l < kLanes; ++l) past[i + l] = static_cast<std::uint16_t>(m[l] & bits[i + l]);
  }
  for (; i < n; ++i) {
    unsigned m = 0;
    for (int d = 0; d < LatticeBonds::kForward; ++d) {
      const std::ptrdiff_t o = offset[d] + i;
      const double dx = x[o] - x[i], dy = y[o] - y[i], dz = z[o] - z[i];
      m |= static_cast<unsigned>(dx * dx + dy * dy + dz * dz > held[d]) << d;
    }
    past[i] = static_cast<std::uint16_t>(m & bits[i]);
  }
}

// The number of bits set in each past[i], i in [0, n), summed (integer lanes: vectorised).
[[gnu::noinline, SPALL_VECTOR_CLONES]] std::uint32_t
countBits(int n, const std::uint16_t* __restrict past) {
  std::uint32_t count = 0;
  for (int i = 0; i < n; ++i) {
    std::uint32_t v = past[i];
    v = v - ((v >> 1) & 0x5555u);
    v = (v & 0x3333u) + ((v >> 2) & 0x3333u);
    v = (v + (v >> 4)) & 0x0f0fu;
    count += (v + (v >> 8)) & 0x1fu;
  }
  return count;
}

// For the bodies q in [q0, q1) at sites site[q] (past bits past[site - s0]): writes the indices
// of their past-delta bonds, ascending, to out (room up to end) and clears them in intact; returns
// the end of what it wrote. A body's forward bonds are consecutive from firstBond + bondStart[q],
// in direction order. Where there is room, each direction's index is stored and kept by advancing
// out by its bit (no branch on how many of a body's bonds break, which mispredicted about once
// per body in a mass rupture).
[[gnu::noinline]] std::uint32_t*
listPastDelta(std::uint32_t q0, std::uint32_t q1, const std::uint32_t* __restrict site,
              const std::uint32_t* __restrict bondStart, const std::uint16_t* __restrict built,
              const std::uint16_t* __restrict past, std::ptrdiff_t s0, std::uint32_t firstBond,
              std::uint16_t* __restrict intact, std::uint32_t* __restrict out,
              const std::uint32_t* end) {
  for (std::uint32_t q = q0; q < q1; ++q) {
    const std::ptrdiff_t p = site[q];
    const unsigned m = past[p - s0], b = built[p];
    if (!m) continue;
    intact[p] &= static_cast<std::uint16_t>(~m);
    std::uint32_t k = firstBond + bondStart[q];
    const bool room = end - out >= LatticeBonds::kForward;
    for (int d = 0; d < LatticeBonds::kForward; ++d) {
      if (room)
        *out = k, out += (m >> d) & 1u;
      else if ((m >> d) & 1u)
        *out++ = k;
      k += (b >> d) & 1u;
    }
  }
  return out;
}
} // namespace

bool LatticeBonds::setup(const Scene& s, const BondLattice& block,
                         const std::vector<std::uint32_t>& lawOf,
                         const std::vector<BondLaw>& laws) {
  const Bodies& bd = s.bodies;
  const Bonds& b = s.bonds;
  const auto [nx, ny, nz] = block.cells;
  const std::size_t sites = static_cast<std::size_t>(nx) * ny * nz, np = block.particles;
  if (block.firstBody + np > bd.size() || block.firstBond + block.bonds > b.size()) return false;
  cells_ = block.cells;
  firstBody_ = block.firstBody;
  firstBond_ = block.firstBond;
  bondCount_ = block.bonds;
  row_ = nx + 2;
  // Each plane's first site (ix = iy = 0) on a cache line, after up to 7 unused sites, so that the
  // plane's loops load and store whole lines from it (addForces).
  firstSite_ = (row_ + 1 + 7) / 8 * 8;
  plane_ = (firstSite_ - row_ - 1 + row_ * (ny + 2) + 7) / 8 * 8;
  const std::size_t padded = static_cast<std::size_t>(plane_) * (nz + 2);
  int d = 0; // the forward directions in build order (core/Microstructure.cpp)
  for (int dz = 0; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dz > 0 || (dz == 0 && (dy > 0 || (dy == 0 && dx > 0))))
          dz_[d] = dz, offset_[d++] = dx + row_ * dy + plane_ * dz;

  // Sites of the bodies: ids ascending in site order, as built.
  std::vector<Index> bodyAt(padded, -1);
  site_.resize(np);
  std::int64_t last = -1;
  for (std::size_t q = 0; q < np; ++q) {
    const Index n = firstBody_ + static_cast<Index>(q);
    const std::int64_t site = bd.id[n] - block.firstId;
    if (site <= last || site >= static_cast<std::int64_t>(sites)) return false;
    last = site;
    const std::int64_t ix = site % nx, iy = site / nx % ny, iz = site / nx / ny;
    site_[q] = static_cast<std::uint32_t>(firstSite_ + ix + row_ * iy + plane_ * (iz + 1));
    bodyAt[site_[q]] = n;
  }
  // The bonds: per body its forward neighbours' bonds in direction order, one law and b0 each.
  std::array<std::int64_t, kForward> lawIndex;
  lawIndex.fill(-1);
  built_.assign(padded, 0);
  bondStart_.resize(np);
  std::size_t k = firstBond_;
  for (std::size_t q = 0; q < np; ++q) {
    bondStart_[q] = static_cast<std::uint32_t>(k - firstBond_);
    for (d = 0; d < kForward; ++d) {
      const Index other = bodyAt[site_[q] + offset_[d]];
      if (other < 0) continue;
      if (k == endBond() || b.i[k] != firstBody_ + static_cast<Index>(q) || b.j[k] != other)
        return false;
      if (lawIndex[d] < 0) lawIndex[d] = lawOf[k], b0_[d] = b.b0[k];
      if (lawOf[k] != lawIndex[d] || b.b0[k] != b0_[d]) return false;
      built_[site_[q]] |= static_cast<std::uint16_t>(1u << d);
      ++k;
    }
  }
  if (k != endBond()) return false;
  // A direction without a bond (a block one site thick) gets a law of zero force: the default
  // one, delta = 0, gives 0 x sin(inf x 0) = NaN, which the zero intact bits do not clear.
  for (d = 0; d < kForward; ++d)
    law_[d] = lawIndex[d] >= 0 ? laws[static_cast<std::size_t>(lawIndex[d])] : BondLaw{0, 1, 0};
  for (d = 0; d < kForward; ++d) held_[d] = heldSquaredLength(b0_[d], law_[d].delta);
  rowStart_.assign(static_cast<std::size_t>(ny) * nz + 1, 0);
  for (std::size_t q = 0; q < np; ++q)
    ++rowStart_[static_cast<std::size_t>(bd.id[firstBody_ + static_cast<Index>(q)] -
                                         block.firstId) /
                    nx +
                1];
  std::partial_sum(rowStart_.begin(), rowStart_.end(), rowStart_.begin());
  // One row and a site beyond the top plane (the coefficient pass reads that far ahead), and one
  // vector more (the sums load whole lines).
  const std::size_t tail = padded + static_cast<std::size_t>(row_) + 1 + kLanes;
  xs_.assign(tail, kFar), ys_.assign(tail, kFar), zs_.assign(tail, kFar);
  intact_.assign(tail, 0);
  readIntact(b);
  return true;
}

bool LatticeBonds::isFace(std::ptrdiff_t siteOffset) const {
  const std::ptrdiff_t o = std::abs(siteOffset);
  return o == 1 || o == row_ || o == plane_;
}

bool LatticeBonds::takesContact(Index i, Index j) const {
  const auto qi = static_cast<std::size_t>(i - firstBody_),
             qj = static_cast<std::size_t>(j - firstBody_);
  return contacts_ && i != j && qi < site_.size() && qj < site_.size() &&
         isFace(static_cast<std::ptrdiff_t>(site_[qj]) - site_[qi]);
}

void LatticeBonds::readIntact(const Bonds& b) {
  std::size_t k = firstBond_;
  for (const std::uint32_t p : site_) {
    std::uint16_t bits = 0;
    for (int d = 0; d < kForward; ++d)
      if ((built_[p] >> d) & 1u) bits |= static_cast<std::uint16_t>((b.intact[k++] ? 1u : 0u) << d);
    intact_[p] = bits;
  }
}

std::size_t LatticeBonds::memoryBytes() const {
  std::size_t n = 4 * (site_.capacity() + bondStart_.capacity() + rowStart_.capacity()) +
                  2 * (built_.capacity() + intact_.capacity() + past_.capacity()) +
                  8 * pastCount_.capacity() +
                  8 * (xs_.capacity() + ys_.capacity() + zs_.capacity());
  for (const auto& w : window_) n += 8 * w.capacity();
  return n;
}

void LatticeBonds::scatter(const Vec3* x) {
  parallelFor(
      site_.size(),
      [&](std::size_t q) {
        const Vec3& xq = x[firstBody_ + static_cast<Index>(q)];
        xs_[site_[q]] = xq.x(), ys_[site_[q]] = xq.y(), zs_[site_[q]] = xq.z();
      },
      4096);
}

bool LatticeBonds::anyPastDelta(const Vec3* x) {
  // Per plane the past-delta bits of its sites and their count, kept for breakPastDelta.
  scatter(x);
  const auto [nx, ny, nz] = cells_;
  const std::ptrdiff_t firstSite = firstSite_, planeSites = row_ * (ny - 1) + nx;
  past_.resize(static_cast<std::size_t>(nz * planeSites));
  pastCount_.assign(static_cast<std::size_t>(nz) + 1, 0);
  parallelFor(
      static_cast<std::size_t>(nz),
      [&](std::size_t iz) {
        const std::ptrdiff_t s0 = static_cast<std::ptrdiff_t>(iz + 1) * plane_ + firstSite;
        std::uint16_t* bits = past_.data() + static_cast<std::ptrdiff_t>(iz) * planeSites;
        markPastDelta(static_cast<int>(planeSites), xs_.data() + s0, ys_.data() + s0,
                      zs_.data() + s0, offset_.data(), held_.data(), intact_.data() + s0, bits);
        pastCount_[iz + 1] = countBits(static_cast<int>(planeSites), bits);
      },
      4);
  return std::any_of(pastCount_.begin(), pastCount_.end(), [](std::size_t n) { return n > 0; });
}

void LatticeBonds::breakPastDelta(std::vector<std::uint32_t>& broken) {
  // Each plane lists the bonds of anyPastDelta's bits at its own place in broken (bodies in body
  // order).
  const auto [nx, ny, nz] = cells_;
  const std::ptrdiff_t firstSite = firstSite_, planeSites = row_ * (ny - 1) + nx;
  std::vector<std::size_t> at(pastCount_); // each plane's first, in broken
  at[0] = broken.size();
  std::partial_sum(at.begin(), at.end(), at.begin());
  broken.resize(at.back());
  parallelFor(
      static_cast<std::size_t>(nz),
      [&](std::size_t iz) {
        const std::ptrdiff_t s0 = static_cast<std::ptrdiff_t>(iz + 1) * plane_ + firstSite;
        const std::size_t rows = static_cast<std::size_t>(ny) * iz;
        listPastDelta(rowStart_[rows], rowStart_[rows + static_cast<std::size_t>(ny)], site_.data(),
                      bondStart_.data(), built_.data(),
                      past_.data() + static_cast<std::ptrdiff_t>(iz) * planeSites, s0,
                      static_cast<std::uint32_t>(firstBond_), intact_.data(),
                      broken.data() + at[iz], broken.data() + at[iz + 1]);
      },
      1);
}

void LatticeBonds::addForces(const Vec3* x, Vec3* f) {
  scatter(x);
  const auto [nx, ny, nz] = cells_;
  const double *xs = xs_.data(), *ys = ys_.data(), *zs = zs_.data();
  const std::uint16_t* bits = intact_.data();
  const std::uint32_t* site = site_.data();
  const std::ptrdiff_t plane = plane_, row = row_;
  unsigned faces = 0;  // the directions whose coefficients add the contacts
  unsigned upward = 0; // the directions that reach the plane above
  for (int d = 0; d < kForward; ++d) {
    if (contacts_ && isFace(offset_[d])) faces |= 1u << d;
    if (dz_[d]) upward |= 1u << d;
  }
  // Slabs of planes: each computes the coefficients of its planes and those of the plane below
  // that reach up into the slab (every bond once, those twice), two planes at a time, then sums
  // its sites' bonds.
  // Coefficients do not depend on the split, so neither do the forces: slabs follow the threads.
  // Per plane only the sites from row 0 to row ny - 1 are computed (the coefficients up to 7 halo
  // sites further, on whole vectors: slots, 0 where the other end is a body): the halo rows before
  // and after them, and the halo plane below the block, hold only bonds without a body, F / |d| =
  // 0 (the rows stay as the window was allocated, zero; the plane is zero-filled). A plane's loops
  // start at its first site, on a cache line (firstSite_; the arrays 64-byte aligned).
  const std::ptrdiff_t firstSite = firstSite_, planeSites = row * (ny - 1) + nx;
  const std::ptrdiff_t slots = (planeSites + kLanes - 1) / kLanes * kLanes;
  const int slabs = std::min(nz, 2 * ThreadLimit::active());
  parallelFor(
      static_cast<std::size_t>(slabs),
      [&](std::size_t slab) {
        const int z0 = static_cast<int>(nz * slab / slabs),
                  z1 = static_cast<int>(nz * (slab + 1) / slabs);
        // [plane parity][direction][in-plane site], then the plane's sums fx, fy, fz
        AlignedVector<double>& window = window_.local();
        window.resize(static_cast<std::size_t>((2 * kForward + 3) * plane));
        auto coefOf = [&](std::ptrdiff_t zPadded, int d) {
          return window.data() + ((zPadded & 1) * kForward + d) * plane;
        };
        double* fx = window.data() + 2 * kForward * plane;
        double *fy = fx + plane, *fz = fy + plane;
        for (std::ptrdiff_t Z = z0; Z <= z1; ++Z) { // padded plane Z holds iz = Z - 1
          const std::ptrdiff_t s0 = Z * plane + firstSite;
          // The plane above reads only the bonds that reach it.
          const unsigned dirs = Z == z0 ? upward : (1u << kForward) - 1;
          std::array<double*, kForward> out;
          for (int d = 0; d < kForward; ++d) out[d] = coefOf(Z, d) + firstSite;
          if (Z == 0) {
            for (int d = 0; d < kForward; ++d)
              if ((dirs >> d) & 1u) std::fill_n(out[d], slots, 0.0);
          } else {
            planeCoefficients(static_cast<int>(slots), xs + s0, ys + s0, zs + s0, offset_.data(),
                              bits + s0, dirs, faces, law_.data(), b0_.data(), contact_,
                              out.data());
          }
          if (Z == z0) continue;
          // All sites from the plane's first to its last, the halo columns between its rows
          // included (their sums are not read). Ascending bond index per site: bonds from
          // backward neighbours (held by the neighbour, the farthest first), then the site's own
          // forward bonds.
          std::array<const double*, 2 * kForward> coef;
          for (int d = 0; d < kForward; ++d) {
            const std::ptrdiff_t dz = dz_[d]; // 1: held by the plane below
            coef[kForward - 1 - d] = coefOf(Z - dz, d) + firstSite - (offset_[d] - dz * plane);
            coef[kForward + d] = coefOf(Z, d) + firstSite;
          }
          sumBonds(static_cast<int>(planeSites), xs + s0, ys + s0, zs + s0, row, plane, coef.data(),
                   fx, fy, fz);
          // The plane's bodies (bounds and sites held locally: f's stores could alias members).
          const std::size_t rows = static_cast<std::size_t>(ny * (Z - 1));
          const std::uint32_t qEnd = rowStart_[rows + static_cast<std::size_t>(ny)];
          Vec3* fq = f + firstBody_;
          for (auto q = rowStart_[rows]; q < qEnd; ++q) {
            const std::ptrdiff_t i = static_cast<std::ptrdiff_t>(site[q]) - s0;
            fq[q] += Vec3(fx[i], fy[i], fz[i]);
          }
        }
      },
      1);
}

} // namespace spall
