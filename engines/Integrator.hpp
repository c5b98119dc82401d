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

// True if the bodies [0, n) all have the mass m[0] (the same bits) and no blocked component.
bool oneFreeMass(std::size_t n, const double* m, const std::uint8_t* blocked);

// The integrators' per-body loops by chunks of kChunk bodies. A chunk whose bodies share one mass
// and have no blocked component (almost every chunk of a lattice) can run as one flat loop over
// its 3 n components: without the per-body mass broadcast and blocked masks, whose interleaving
// with the x y z components costs more than the arithmetic, that loop is about twice as fast.
class BodyChunks {
public:
  static constexpr std::size_t kChunk = 512;
  // f(first, n, flat) over the chunks [first, first + n) covering [0, b.size()), in parallel;
  // flat: oneFreeMass holds for the chunk. refresh: find flat anew (the first loop of a step;
  // masses and blocked bits change only between steps), else reuse the last refresh's.
  template <class F> void forEach(const Bodies& b, bool refresh, F&& f) {
    const std::size_t n = b.size();
    if (refresh) flat_.resize((n + kChunk - 1) / kChunk);
    parallelRanges(
        flat_.size(),
        [&](std::size_t c, std::size_t end) {
          for (; c < end; ++c) {
            const std::size_t first = c * kChunk, size = std::min(kChunk, n - first);
            if (refresh) flat_[c] = oneFreeMass(size, &b.m[first], &b.blocked[first]);
            f(first, size, flat_[c] != 0);
          }
        },
        4);
  }

private:
  std::vector<std::uint8_t> flat_;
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
