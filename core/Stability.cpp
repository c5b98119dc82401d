#include "core/Stability.hpp"
#include "core/Scene.hpp"
#include <algorithm>
#include <cmath>
#include <limits>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

namespace spall {

std::optional<Index> firstNonFinite(const Bodies& b) {
  constexpr Index none = std::numeric_limits<Index>::max();
  // The minimum is the same whatever the split, so the reported body is thread-count independent.
  const Index first = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, b.size(), 4096), none,
      [&](const auto& r, Index m) {
        for (std::size_t k = r.begin(); k != r.end() && static_cast<Index>(k) < m; ++k)
          if (!(b.x[k].allFinite() && b.v[k].allFinite() && b.f[k].allFinite()))
            return static_cast<Index>(k);
        return m;
      },
      [](Index a, Index c) { return std::min(a, c); });
  if (first == none) return std::nullopt;
  return first;
}

namespace {
// Per body the Gershgorin row sum of M^-1/2 K M^-1/2 [1/s^2] and the damping rate [1/s].
void stiffnessRows(const Scene& s, std::vector<double>& rowSum, std::vector<double>& rate) {
  rowSum.assign(s.bodies.size(), 0.0);
  rate.assign(s.bodies.size(), 0.0);
  for (const auto* e : s.forceEngines()) {
    e->addStiffness(s, rowSum);
    e->addDampingRate(s, rate);
  }
}
} // namespace

double elasticEnergyScale(const Scene& s) {
  std::vector<double> rowSum, rate;
  stiffnessRows(s, rowSum, rate);
  const Bodies& b = s.bodies;
  double e = 0;
  for (std::size_t n = 0; n < rowSum.size(); ++n)
    if (b.blocked[n] != kBlockAll) e += 0.5 * b.m[n] * rowSum[n] * b.r[n] * b.r[n];
  return e;
}

double criticalTimeStep(const Scene& s) {
  std::vector<double> rowSum, rate;
  stiffnessRows(s, rowSum, rate);
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t n = 0; n < rowSum.size(); ++n) {
    if (s.bodies.blocked[n] == kBlockAll || (rowSum[n] <= 0 && rate[n] <= 0)) continue;
    const double half = 0.5 * rate[n];
    dt = std::min(dt, 2 / (half + std::sqrt(rowSum[n] + half * half)));
  }
  return dt;
}

bool KineticRunaway::check(std::int64_t step, double kinetic) {
  if (!due(step)) return false;
  if (last_ > 0 && kinetic >= 2 * last_) {
    // From rest (an elastic-plastic contact comes to a perfect rest under a held load, and the
    // unloading then sets it moving): a window that starts below kRest of the run's largest
    // kinetic energy starts a new run of windows, its jump left out like the first one's.
    if (last_ < kRest * peak_) growth_ = 1, since_ = step - window, windows_ = 0;
    if (windows_++ == 0) first_ = kinetic / last_;
    growth_ *= kinetic / last_;
  } else {
    growth_ = first_ = 1, since_ = step, windows_ = 0;
  }
  last_ = kinetic;
  peak_ = std::max(peak_, kinetic);
  return windows_ >= 3 && growth_ / first_ > factor;
}

double energyBalance(const EnergyLedger& l) {
  double t = 0;
  for (const auto& [k, v] : l.potential) t += v;
  for (const auto& [k, v] : l.dissipated) t += v;
  for (const auto& [k, v] : l.externalWork) t -= v;
  return t;
}

void EnergyCreation::start(const EnergyLedger& l, double scale) {
  initial_ = energyBalance(l);
  floor_ = kFloor * scale;
  loads_.clear();
  created_ = 0;
  observeLoads(l);
}

void EnergyCreation::observeLoads(const EnergyLedger& l) {
  for (const auto& [name, work] : l.externalWork) {
    auto it =
        std::find_if(loads_.begin(), loads_.end(), [&](const auto& p) { return p.first == name; });
    if (it == loads_.end()) it = loads_.insert(loads_.end(), {name, 0.0});
    it->second = std::max(it->second, std::abs(work));
  }
}

double EnergyCreation::given() const {
  double sum = std::abs(initial_) + floor_;
  for (const auto& [name, largest] : loads_) sum += largest;
  return sum;
}

bool EnergyCreation::check(const EnergyLedger& l) {
  observeLoads(l);
  created_ = energyBalance(l) - initial_;
  return created_ > factor * given();
}

} // namespace spall
