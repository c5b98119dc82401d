#include "core/CentralForces.hpp"
#include "core/Parallel.hpp"
#include <bit>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace spall {

namespace {
constexpr std::uint32_t kPad = std::uint32_t{1} << 31; // a padding slot: its term is masked
constexpr std::uint32_t kCsr = ~std::uint32_t{0};      // first slot: the body sums over the CSR

// The gather of bodies [begin, end) over restrict pointers (x, f: flat positions and forces), out
// of line so that the restricts hold. slot: CentralGather's, or null (every body over the CSR).
[[gnu::noinline]] void gatherRange(std::size_t begin, std::size_t end,
                                   const std::uint32_t* __restrict slot,
                                   const std::uint32_t* __restrict start,
                                   const std::uint32_t* __restrict entry, const Index* __restrict i,
                                   const Index* __restrict j, const double* __restrict coef,
                                   const double* __restrict x, double* __restrict f) {
  constexpr std::uint32_t kSlots = CentralGather::kSlots;
  for (std::size_t n = begin; n < end; ++n) {
    const auto self = static_cast<Index>(n);
    const double xn = x[3 * n], yn = x[3 * n + 1], zn = x[3 * n + 2];
    double sx = 0, sy = 0, sz = 0;
    // keep: all ones, or 0 for a padding slot (coefficient +0, exactly).
    auto add = [&](std::uint32_t p, std::uint64_t keep) {
      const double c = std::bit_cast<double>(std::bit_cast<std::uint64_t>(coef[p]) & keep);
      const std::size_t o = 3 * static_cast<std::size_t>(i[p] ^ j[p] ^ self);
      sx += c * (x[o] - xn), sy += c * (x[o + 1] - yn), sz += c * (x[o + 2] - zn);
    };
    if (slot && slot[kSlots * n] != kCsr) {
#pragma GCC unroll 6
      for (std::uint32_t k = 0; k < kSlots; ++k) {
        const std::uint32_t v = slot[kSlots * n + k];
        add(v & ~kPad, std::uint64_t{v >> 31} - 1);
      }
    } else {
      for (auto e = start[n]; e < start[n + 1]; ++e) add(Csr::interaction(entry[e]), ~0ull);
    }
    f[3 * n] += sx, f[3 * n + 1] += sy, f[3 * n + 2] += sz;
  }
}
} // namespace

void CentralGather::build(const Csr& byBody) {
  const std::size_t nBodies = byBody.start.empty() ? 0 : byBody.start.size() - 1;
  slot_.resize(kSlots * nBodies);
  parallelFor(nBodies, [&](std::size_t n) {
    const std::uint32_t first = byBody.start[n], count = byBody.start[n + 1] - first;
    std::uint32_t* s = slot_.data() + kSlots * n;
    if (count == 0 || count > kSlots) {
      s[0] = kCsr;
      return;
    }
    for (std::uint32_t k = 0; k < kSlots; ++k)
      s[k] = k < count ? Csr::interaction(byBody.entry[first + k])
                       : Csr::interaction(byBody.entry[first + count - 1]) | kPad;
  });
}

void CentralGather::add(const Csr& byBody, const Index* i, const Index* j, const double* coef,
                        const Vec3* x, Vec3* f, std::size_t nBodies) const {
  const std::uint32_t* slot = slot_.size() == kSlots * nBodies ? slot_.data() : nullptr;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nBodies, 1024), [&](const auto& r) {
    gatherRange(r.begin(), r.end(), slot, byBody.start.data(), byBody.entry.data(), i, j, coef,
                x->data(), f->data());
  });
}

} // namespace spall
