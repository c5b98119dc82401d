#include "engines/Collider.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include "core/Parallel.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "core/SpatialHash.hpp"
#include <algorithm>
#include <cmath>
#include <tbb/blocked_range.h>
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
    if (!b.isTool(static_cast<Index>(k)))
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

  // Cells of size 2 rmax + skin hold every candidate pair; only occupied cells are stored.
  if (!particles.empty()) {
    Vec3 lo = b.x[particles[0]];
    for (Index k : particles) {
      if (!b.x[k].allFinite())
        throw RunError("collider: body " + std::to_string(b.id[k]) +
                       " has a non-finite position at step " + std::to_string(s.stepIndex) +
                       " (the run is unstable: reduce run.dt)");
      lo = lo.cwiseMin(b.x[k]);
    }
    const double cell = 2 * rmax + skin_;
    std::vector<SpatialHash::Cell> cells(particles.size());
    parallelFor(
        particles.size(), [&](std::size_t p) { cells[p] = cellOf(b.x[particles[p]], lo, cell); },
        4096);
    SpatialHash grid;
    grid.build(cells);
    occupiedCells_ = grid.occupiedCells(), tableSlots_ = grid.tableSlots();
    // One pass over chunks of particles, each listing its pairs (i, j) with j > i in particle
    // order with its own neighbourhood (the last particle's 27 cells: the next one is usually one
    // cell further), then the lists in chunk order: pairs ordered by i whatever the thread count.
    // (A count pass and a fill pass looked up every neighbourhood twice: the lookups, random
    // accesses into the hash table, are most of a rebuild.)
    constexpr std::size_t kChunk = 256;
    std::vector<std::vector<Index>> found((particles.size() + kChunk - 1) / kChunk);
    const double sk = skin_;
    parallelFor(
        found.size(),
        [&](std::size_t chunk) {
          std::vector<Index>& pairs = found[chunk];
          pairs.reserve(6 * kChunk); // a lattice: about 2.5 pairs per particle
          SpatialHash::Neighbourhood around(grid);
          const std::size_t end = std::min(particles.size(), (chunk + 1) * kChunk);
          for (std::size_t p = chunk * kChunk; p < end; ++p) {
            const Index i = particles[p];
            around.forEach(cells[p], [&](std::uint32_t m) {
              const Index j = particles[m];
              const double cut = b.r[i] + b.r[j] + sk;
              if (j > i && (b.x[j] - b.x[i]).squaredNorm() < cut * cut)
                pairs.push_back(i), pairs.push_back(j);
            });
          }
        },
        1);
    std::vector<std::size_t> at(found.size() + 1, 0); // each chunk's first pair
    for (std::size_t k = 0; k < found.size(); ++k) at[k + 1] = at[k] + found[k].size() / 2;
    c.i.resize(at.back()), c.j.resize(at.back());
    parallelFor(
        found.size(),
        [&](std::size_t k) {
          for (std::size_t q = 0; q < found[k].size() / 2; ++q)
            c.i[at[k] + q] = found[k][2 * q], c.j[at[k] + q] = found[k][2 * q + 1];
          std::vector<Index>().swap(found[k]);
        },
        1);
  }
  // Large bodies: a direct test against every other body (once per rebuild, O(N) each).
  for (Index t : tools)
    for (std::size_t k = 0; k < n; ++k) {
      const auto o = static_cast<Index>(k);
      if (o == t || (b.isTool(o) && o < t)) continue;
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
  out["collider_occupied_cells"] = std::to_string(occupiedCells_);
}

SPALL_REGISTER_ENGINE(Collider, "collider", "cell-list contact candidates with a Verlet skin");

} // namespace spall
