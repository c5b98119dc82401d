#pragma once
// Common part of the integrators: time step choice against the critical step estimate
// (criticalTimeStep, core/Stability.hpp; docs/model.md §6).
#include "core/Bodies.hpp"
#include "core/Config.hpp"
#include "core/Engine.hpp"
#include "core/Parallel.hpp"
#include "core/VectorClones.hpp"
#include <algorithm>
#include <optional>
#include <vector>

namespace spall {

// Component k of a body's acceleration, 0 where blocked: a blocked component keeps its velocity.
// A blend, not a branch, so that the integrators' loops vectorise (core/VectorClones.hpp).
inline double acceleration(double f, double m, std::uint8_t blocked, unsigned k) {
  return blend((blocked >> k) & 1u, 0.0, f / m);
}

// How the integrators' loops run over a chunk of bodies (BodyChunks).
enum class Layout : std::uint8_t {
  PerBody,    // body by body (the masses differ)
  Flat,       // over the 3 n components as one array: one mass, no blocked component
  FlatBlocked // the same with each component's blocked bit from blocked3[3 i + k]
};

// The acceleration of component j of a flat chunk (BodyChunks) whose bodies have the mass `mass`:
// acceleration()'s operations with the blocked bit from blocked3[j] (FlatBlocked).
template <Layout L>
inline double flatAcceleration(double f, double mass, const std::uint8_t* blocked3, std::size_t j) {
  return L == Layout::Flat ? f / mass : acceleration(f, mass, blocked3[j], 0);
}

// The layout of the bodies [0, n): flat if all have the mass m[0] (the same bits); for
// FlatBlocked, fills blocked3[3 i + k] = bit k of blocked[i].
Layout chunkLayout(std::size_t n, const double* m, const std::uint8_t* blocked,
                   std::uint8_t* blocked3);

// The integrators' per-body loops by chunks of kChunk bodies. A chunk whose bodies share one mass
// (almost every chunk of a lattice) runs as one flat loop over its 3 n components: without the
// per-body mass broadcast and blocked masks, whose interleaving with the x y z components costs
// more than the arithmetic, that loop is about twice as fast. Blocked components (a lattice's
// fixed sides) are masked per component from a byte array made when the layouts are found.
class BodyChunks {
public:
  static constexpr std::size_t kChunk = 512;
  // f(first, n, layout, blocked3) over the chunks [first, first + n) covering [0, b.size()), in
  // parallel; layout is a std::integral_constant<Layout, ...>, blocked3 the chunk's component
  // bits (FlatBlocked). refresh: find the layouts anew (the first loop of a step; masses and
  // blocked bits change only between steps), else reuse the last refresh's.
  template <class F> void forEach(const Bodies& b, bool refresh, F&& f) {
    const std::size_t n = b.size();
    if (refresh) layout_.resize((n + kChunk - 1) / kChunk), blocked3_.resize(3 * n);
    parallelRanges(
        layout_.size(),
        [&](std::size_t c, std::size_t end) {
          for (; c < end; ++c) {
            const std::size_t first = c * kChunk, size = std::min(kChunk, n - first);
            std::uint8_t* bits = blocked3_.data() + 3 * first;
            if (refresh) layout_[c] = chunkLayout(size, &b.m[first], &b.blocked[first], bits);
            using L = Layout;
            if (layout_[c] == L::Flat)
              f(first, size, std::integral_constant<L, L::Flat>{}, bits);
            else if (layout_[c] == L::FlatBlocked)
              f(first, size, std::integral_constant<L, L::FlatBlocked>{}, bits);
            else
              f(first, size, std::integral_constant<L, L::PerBody>{}, bits);
          }
        },
        4);
  }

private:
  std::vector<Layout> layout_;
  std::vector<std::uint8_t> blocked3_;
};

class Integrator : public Engine {
public:
  explicit Integrator(Params& p);
  Stage stage() const override { return Stage::Integrate; }
  void setup(Scene& s) override;
  void reportSummary(const Scene& s, std::map<std::string, std::string>& out) const override;
  double criticalStep() const { return dtCrit_; }
  // The time step given in the configuration (nullopt for dt = auto); known before setup.
  std::optional<double> givenStep() const { return dtGiven_; }

private:
  std::optional<double> dtGiven_;
  double safety_;
  bool force_;
  double dtCrit_ = 0;
};

} // namespace spall
