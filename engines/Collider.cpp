#include "engines/Collider.hpp"
#include "core/Json.hpp"
#include "core/Parallel.hpp"
#include "core/Scene.hpp"
#include <algorithm>
#include <cmath>
#include <tbb/parallel_reduce.h>

namespace spall {

Collider::Collider(Params& p)
    : skinFactor_(p.real("skin", 0.2, Range::positive(),
                         "Verlet skin as a fraction of the largest particle radius [-]")) {}

void Collider::step(Scene& s) {
  const auto& x = s.bodies.x;
  const double maxMove2 = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, x.size(), 4096), 0.0,
      [&](const auto& r, double m) {
        for (std::size_t k = r.begin(); k != r.end(); ++k)
          m = std::max(m, (x[k] - xAtBuild_[k]).squaredNorm());
        return m;
      },
      [](double a, double b) { return std::max(a, b); });
  if (maxMove2 > 0.25 * skin_ * skin_) rebuild(s);
}

void Collider::rebuild(Scene& s) {
  const Bodies& b = s.bodies;
  const std::size_t n = b.size();
  std::vector<Index> particles, tools;
  double rmax = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (b.group[k] == BodyGroup::Particle)
      particles.push_back(static_cast<Index>(k)), rmax = std::max(rmax, b.r[k]);
    else
      tools.push_back(static_cast<Index>(k));
  }
  if (rmax == 0)
    for (Index t : tools) rmax = std::max(rmax, b.r[t]);
  skin_ = skinFactor_ * rmax;
  xAtBuild_ = b.x;
  auto& c = s.contacts;
  c.i.clear(), c.j.clear();

  // Cell list over the particles; cells of size 2 rmax + skin hold every candidate pair.
  if (!particles.empty()) {
    Vec3 lo = b.x[particles[0]], hi = lo;
    for (Index k : particles) lo = lo.cwiseMin(b.x[k]), hi = hi.cwiseMax(b.x[k]);
    const double cell = 2 * rmax + skin_;
    Eigen::Array3i dims = ((hi - lo) / cell).array().floor().cast<int>() + 1;
    const std::size_t nCells = static_cast<std::size_t>(dims.x()) * dims.y() * dims.z();
    auto cellCoord = [&](Index k) {
      return ((b.x[k] - lo) / cell).array().floor().cast<int>().min(dims - 1).eval();
    };
    auto cellIndex = [&](const Eigen::Array3i& q) {
      return static_cast<std::size_t>(q.x()) +
             dims.x() * (q.y() + static_cast<std::size_t>(dims.y()) * q.z());
    };
    // Counting sort of particles by cell (ascending body index within a cell).
    std::vector<std::uint32_t> start(nCells + 1, 0), members(particles.size());
    std::vector<std::size_t> cellOf(particles.size());
    for (std::size_t p = 0; p < particles.size(); ++p)
      ++start[(cellOf[p] = cellIndex(cellCoord(particles[p]))) + 1];
    for (std::size_t q = 0; q < nCells; ++q) start[q + 1] += start[q];
    {
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      for (std::size_t p = 0; p < particles.size(); ++p)
        members[fill[cellOf[p]]++] = static_cast<std::uint32_t>(particles[p]);
    }
    // Two passes (count, then fill) so pairs come out ordered by i whatever the thread count.
    const double sk = skin_;
    auto visit = [&](std::size_t p, auto&& emit) {
      const Index i = particles[p];
      const Eigen::Array3i q = cellCoord(i);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const Eigen::Array3i o = q + Eigen::Array3i(dx, dy, dz);
            if ((o < 0).any() || (o >= dims).any()) continue;
            const std::size_t ci = cellIndex(o);
            for (std::uint32_t m = start[ci]; m < start[ci + 1]; ++m) {
              const auto j = static_cast<Index>(members[m]);
              const double cut = b.r[i] + b.r[j] + sk;
              if (j > i && (b.x[j] - b.x[i]).squaredNorm() < cut * cut) emit(j);
            }
          }
    };
    std::vector<std::uint32_t> count(particles.size() + 1, 0);
    parallelFor(
        particles.size(), [&](std::size_t p) { visit(p, [&](Index) { ++count[p + 1]; }); }, 256);
    for (std::size_t p = 0; p < particles.size(); ++p) count[p + 1] += count[p];
    c.i.resize(count.back()), c.j.resize(count.back());
    parallelFor(
        particles.size(),
        [&](std::size_t p) {
          std::uint32_t w = count[p];
          visit(p, [&](Index j) { c.i[w] = particles[p], c.j[w] = j, ++w; });
        },
        256);
  }
  // Large bodies: a direct test against every other body (once per rebuild, O(N) each).
  for (Index t : tools)
    for (std::size_t k = 0; k < n; ++k) {
      const auto o = static_cast<Index>(k);
      if (o == t || (b.group[k] != BodyGroup::Particle && o < t)) continue;
      const double cut = b.r[t] + b.r[k] + skin_;
      if ((b.x[k] - b.x[t]).squaredNorm() < cut * cut)
        c.i.push_back(std::min(o, t)), c.j.push_back(std::max(o, t));
    }
  c.byBody.build(n, c.i, c.j);
  ++c.rebuilds;
}

void Collider::reportSummary(const Scene& s, std::map<std::string, std::string>& out) const {
  out["collider_rebuilds"] = std::to_string(s.contacts.rebuilds);
  out["collider_skin_m"] = json::number(skin_);
}

} // namespace spall
