#include "core/CentralForces.hpp"
#include "core/Parallel.hpp"
#include <algorithm>
#include <cstdint>

namespace spall {

namespace {
constexpr std::uint32_t kCsr = ~std::uint32_t{0}; // base: the body sums over the CSR
// A slot: the pair relative to the body's lowest pair in the low 15 bits, 3 (other - body), the
// offset into the flat positions, as a signed number in the high 17.
constexpr int kPairBits = 15;
constexpr std::uint32_t kPairMask = (std::uint32_t{1} << kPairBits) - 1;
constexpr std::int64_t kOffsetMax = (std::int64_t{1} << (31 - kPairBits)) - 1;

// The gather of bodies n = k, k in [begin, end), or n = bodies[k] (with the CSR by k), over
// restrict pointers (x, f: flat positions and forces), out of line so that the restricts hold.
// base, slot: CentralGather's, or null (every body over the CSR).
[[gnu::noinline]] void
gatherRange(std::size_t begin, std::size_t end, const Index* __restrict bodies,
            const std::uint32_t* __restrict base, const std::uint32_t* __restrict slot,
            const std::uint32_t* __restrict start, const std::uint32_t* __restrict entry,
            const Index* __restrict i, const Index* __restrict j, const double* __restrict coef,
            const double* __restrict x, double* __restrict f) {
  constexpr std::uint32_t kSlots = CentralGather::kSlots;
  for (std::size_t k = begin; k < end; ++k) {
    const std::size_t n = bodies ? static_cast<std::size_t>(bodies[k]) : k;
    const double xn = x[3 * n], yn = x[3 * n + 1], zn = x[3 * n + 2];
    double sx = 0, sy = 0, sz = 0;
    auto add = [&](double c, const double* xo) {
      sx += c * (xo[0] - xn), sy += c * (xo[1] - yn), sz += c * (xo[2] - zn);
    };
    if (base && base[n] != kCsr) {
      const double* cn = coef + base[n];
      const double* xo = x + 3 * n;
#pragma GCC unroll 6
      for (std::uint32_t k = 0; k < kSlots; ++k) {
        const std::uint32_t v = slot[kSlots * n + k];
        const std::int32_t o = static_cast<std::int32_t>(v) >> kPairBits; // 3 (other - n)
        add(cn[v & kPairMask], xo + o);
      }
    } else {
      for (auto e = start[k]; e < start[k + 1]; ++e) {
        const auto p = Csr::interaction(entry[e]);
        add(coef[p], x + 3 * static_cast<std::size_t>(i[p] ^ j[p] ^ static_cast<Index>(n)));
      }
    }
    f[3 * n] += sx, f[3 * n + 1] += sy, f[3 * n + 2] += sz;
  }
}
} // namespace

void CentralGather::build(const Csr& byBody, const Index* i, const Index* j) {
  const std::size_t nBodies = byBody.start.empty() ? 0 : byBody.start.size() - 1;
  base_.resize(nBodies), slot_.resize(kSlots * nBodies);
  parallelFor(nBodies, [&](std::size_t n) {
    const std::uint32_t first = byBody.start[n], count = byBody.start[n + 1] - first;
    base_[n] = kCsr;
    if (count == 0 || count > kSlots) return;
    const auto self = static_cast<Index>(n);
    const std::uint32_t low = Csr::interaction(byBody.entry[first]); // the body's lowest pair
    std::uint32_t packed[kSlots];
    for (std::uint32_t k = 0; k < kSlots; ++k) {
      const std::uint32_t p = Csr::interaction(byBody.entry[first + std::min(k, count - 1)]);
      const std::int64_t off = k < count ? 3 * std::int64_t{(i[p] ^ j[p] ^ self) - self} : 0;
      if (p - low > kPairMask || off < -kOffsetMax - 1 || off > kOffsetMax) return; // too far
      packed[k] = (p - low) | static_cast<std::uint32_t>(off) << kPairBits;
    }
    std::copy(packed, packed + kSlots, slot_.data() + kSlots * n);
    base_[n] = low;
  });
}

void CentralGather::add(const Csr& byBody, const Index* i, const Index* j, const double* coef,
                        const Vec3* x, Vec3* f, std::size_t nBodies) const {
  const bool slots = base_.size() == nBodies;
  parallelRanges(nBodies, [&](std::size_t begin, std::size_t end) {
    gatherRange(begin, end, nullptr, slots ? base_.data() : nullptr, slot_.data(),
                byBody.start.data(), byBody.entry.data(), i, j, coef, x->data(), f->data());
  });
}

void SparseGather::build(std::size_t nBodies, const std::vector<Index>& i,
                         const std::vector<Index>& j) {
  Csr all;
  all.build(nBodies, i, j);
  bodies_.clear(), byBody_.start.assign(1, 0);
  for (std::size_t n = 0; n < nBodies; ++n)
    if (all.start[n + 1] > all.start[n]) {
      bodies_.push_back(static_cast<Index>(n));
      byBody_.start.push_back(all.start[n + 1]);
    }
  byBody_.entry = std::move(all.entry);
}

void SparseGather::add(const Index* i, const Index* j, const double* coef, const Vec3* x,
                       Vec3* f) const {
  parallelRanges(bodies_.size(), [&](std::size_t begin, std::size_t end) {
    gatherRange(begin, end, bodies_.data(), nullptr, nullptr, byBody_.start.data(),
                byBody_.entry.data(), i, j, coef, x->data(), f->data());
  });
}

} // namespace spall
