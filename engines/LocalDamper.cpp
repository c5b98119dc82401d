#include "engines/LocalDamper.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "core/VectorClones.hpp"
#include <algorithm>
#include <cmath>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

namespace spall {

namespace {
constexpr std::size_t kBlock = 2048; // bodies per reduce leaf (the power sum's order)
constexpr std::size_t kChunk = 512;  // bodies per damp or dampAll call

// F_D of one component: -alpha sign(v) |F| (docs/model.md §5, thesis eq. 4.18), branch-free.
[[gnu::always_inline]] inline double dampingForce(double alpha, double v, double f) {
  const double sign = static_cast<double>(v > 0) - static_cast<double>(v < 0);
  return -alpha * sign * std::abs(f);
}

// For the bodies [0, n): f += F_D, power[i] = F_D . v of body i (0 if undamped), F_D,k = -alpha
// sign(v_k) |F_k| on the damped components (damped[group[i]] = 1 and k not blocked), 0 on the
// others. Operation for operation the former scalar loop (F_D . v left to right, as Eigen's dot),
// with blends instead of branches: the signs of the velocity are random, so branches mispredict.
// A free function over restrict pointers, so that g++ vectorises it (core/VectorClones.hpp; the
// AVX2 and AVX-512 clones: the SSE2 one stays scalar, g++ 12 does not emulate the group gather).
[[gnu::noinline, SPALL_VECTOR_CLONES]] void
damp(std::size_t n, double alpha, const double* __restrict damped, const GroupId* __restrict group,
     const std::uint8_t* __restrict blocked, const double* __restrict v, double* __restrict f,
     double* __restrict power) {
  for (std::size_t i = 0; i < n; ++i) {
    const double on = damped[group[i]]; // 1 or 0
    const unsigned blockedBits = blocked[i];
    double p = 0;
#pragma GCC unroll 3
    for (unsigned k = 0; k < 3; ++k) {
      const double vk = v[3 * i + k], fk = f[3 * i + k];
      const bool active = ((blockedBits >> k) & 1u) == 0 && on != 0;
      const double fd = blend(active, dampingForce(alpha, vk, fk), 0.0);
      f[3 * i + k] = blend(on != 0, fk + fd, fk);
      p = k == 0 ? fd * vk : p + fd * vk;
    }
    power[i] = blend(on != 0, p, 0.0);
  }
}

// Bit 0: the bodies [0, n) are not all of group[0]; bit 1: one of them has a blocked component
// (byte compares, no table gather). The caller checks that group[0] is damped: a chunk of one
// damped group, the usual one, goes through dampAll.
[[gnu::noinline, SPALL_VECTOR_CLONES]] unsigned
chunkKind(std::size_t n, const GroupId* __restrict group, const std::uint8_t* __restrict blocked) {
  unsigned other = 0, anyBlocked = 0;
  for (std::size_t i = 0; i < n; ++i)
    other |= static_cast<unsigned>(group[i] ^ group[0]), anyBlocked |= blocked[i];
  return static_cast<unsigned>(other != 0) | static_cast<unsigned>(anyBlocked != 0) << 1;
}

// damp's operations where every body is damped, over the 3 n components as one flat array:
// prod[j] = F_D,j v_j; with Blocked, F_D,j = 0 where bits[j] (expandBlocked). Without the per-body
// masks, whose interleaving with the x y z components costs more than the arithmetic, the loop is
// twice as fast as damp.
template <bool Blocked>
[[gnu::noinline, SPALL_VECTOR_CLONES]] void
dampAll(std::size_t n3, double alpha, const std::uint8_t* __restrict bits,
        const double* __restrict v, double* __restrict f, double* __restrict prod) {
  for (std::size_t j = 0; j < n3; ++j) {
    const double vk = v[j], fk = f[j];
    const double fd = Blocked ? blend(bits[j] == 0, dampingForce(alpha, vk, fk), 0.0)
                              : dampingForce(alpha, vk, fk);
    f[j] = fk + fd;
    prod[j] = fd * vk;
  }
}

// f += F_D and power + F_D . v of the bodies [begin, end), in body order, by chunks of kChunk: a
// chunk of one damped group through dampAll (F_D . v summed per body as damp sums it), the
// others through damp.
double dampRange(std::size_t begin, std::size_t end, double alpha, const double* damped,
                 const Bodies& b, const Vec3* v, Vec3* f, double power) {
  double buf[3 * kChunk];
  std::uint8_t bits[3 * kChunk];
  for (std::size_t first = begin; first < end; first += kChunk) {
    const std::size_t n = std::min(kChunk, end - first);
    const GroupId* group = b.group.data() + first;
    const std::uint8_t* blocked = b.blocked.data() + first;
    const unsigned kind = damped[group[0]] == 1 ? chunkKind(n, group, blocked) : 1u;
    if (kind == 0)
      dampAll<false>(3 * n, alpha, bits, v[first].data(), f[first].data(), buf);
    else if (kind == 2) {
      expandBlocked(n, blocked, bits);
      dampAll<true>(3 * n, alpha, bits, v[first].data(), f[first].data(), buf);
    } else {
      damp(n, alpha, damped, group, blocked, v[first].data(), f[first].data(), buf);
      for (std::size_t i = 0; i < n; ++i) power += buf[i]; // an undamped body adds 0: no change
      continue;
    }
    for (std::size_t i = 0; i < n; ++i) power += (buf[3 * i] + buf[3 * i + 1]) + buf[3 * i + 2];
  }
  return power;
}
} // namespace

LocalDamper::LocalDamper(Params& p)
    : alpha_(p.real("alpha", 0.7, Range::halfOpen(0, 1), "damping coefficient alpha [-]")) {
  const auto groups = p.groupSet("groups", "particle indenter", "body groups that are damped");
  damps_.assign(groups.begin(), groups.end());
}

void LocalDamper::setup(Scene& s) {
  s.bodies.requireAny(std::vector<std::uint8_t>(damps_.begin(), damps_.end()), label() + ".groups",
                      "nothing is damped (remove local_damper from engines.list to run undamped)");
}

void LocalDamper::addForces(const Scene& s, const State& st, Vec3* f) {
  const Bodies& b = s.bodies;
  // Deterministic reduce: fixed splitting, so the power sum does not depend on the thread count.
  // Each leaf sums its bodies' powers in body order.
  lastPower_ = tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, b.size(), kBlock), 0.0,
      [&](const auto& r, double power) {
        return dampRange(r.begin(), r.end(), alpha_, damps_.data(), b, st.v, f, power);
      },
      std::plus<>());
}

SPALL_REGISTER_ENGINE(LocalDamper, "local_damper", "local non-viscous damping (docs/model.md §5)");

} // namespace spall
