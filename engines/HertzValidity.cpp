#include "engines/HertzValidity.hpp"
#include "core/Json.hpp"
#include "core/Parallel.hpp"
#include "core/Scene.hpp"
#include "core/VectorClones.hpp"
#include "engines/BondLaw.hpp"
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>

namespace spall {

const char* contactClassName(ContactClass c) {
  return c == ContactClass::ParticleParticle ? "particle_particle" : "tool_particle";
}

namespace {
struct Best {
  double ratio = 0;
  std::size_t pair = 0;
};

// d / R* of a pair from the offset of its centres and its radii, 0 without overlap (clamped, not
// branched; also 0 for NaN): overlapRatio's operations for an overlapping pair, in every path.
inline double ratioOf(double dx, double dy, double dz, double ri, double rj) {
  const double reach = ri + rj, d = reach - bondLength(dx, dy, dz); // HertzLaw's |d|
  return blend(d > 0, d, 0.0) * reach / (ri * rj);
}

// ratio[p - begin] = d / R* of the pairs [begin, end); returns the largest of them. With Uniform
// every body of the pairs has the radius `radius` (a lattice without tools: no radius gathers). A
// free function over restrict pointers, like the Hertz force pass, so that g++ vectorises it at
// the CPU's width; the largest is a maximum of bit patterns (of doubles >= 0, ordered as their
// values), which g++ vectorises where a maximum of doubles would need -ffast-math.
template <bool Uniform>
[[gnu::noinline, SPALL_VECTOR_CLONES]] double
overlapRatios(std::size_t begin, std::size_t end, const double* __restrict x,
              const double* __restrict r, double radius, const Index* __restrict ci,
              const Index* __restrict cj, double* __restrict ratio) {
  std::int64_t largest = 0;
  for (std::size_t p = begin; p < end; ++p) {
    const Index i = 3 * ci[p], j = 3 * cj[p];
    const double q = ratioOf(x[j] - x[i], x[j + 1] - x[i + 1], x[j + 2] - x[i + 2],
                             Uniform ? radius : r[ci[p]], Uniform ? radius : r[cj[p]]);
    ratio[p - begin] = q;
    largest = std::max(largest, std::bit_cast<std::int64_t>(q));
  }
  return std::bit_cast<double>(largest);
}

// d / R* of candidate pair p at the committed positions (0 without overlap).
double overlapRatio(const Bodies& b, const Contacts& c, std::size_t p) {
  const Index i = c.i[p], j = c.j[p];
  const Vec3 d = b.x[j] - b.x[i];
  return ratioOf(d.x(), d.y(), d.z(), b.r[i], b.r[j]);
}

// The largest d / R* of each class over the pairs [begin, end) and its first pair; toolPairs
// (ascending) are the pairs with a tool in them, `radius` > 0 the radius of every other body.
std::array<Best, kContactClasses> largestOverlaps(std::size_t begin, std::size_t end,
                                                  const Bodies& b, const Contacts& c,
                                                  const std::vector<std::size_t>& toolPairs,
                                                  double radius) {
  Best pp, tp;
  auto tool = std::lower_bound(toolPairs.begin(), toolPairs.end(), begin);
  constexpr std::size_t block = 512;
  double ratio[block];
  const double* x = b.x.data()->data();
  for (std::size_t first = begin; first < end; first += block) {
    const std::size_t n = std::min(block, end - first);
    const double top = radius > 0 ? overlapRatios<true>(first, first + n, x, b.r.data(), radius,
                                                        c.i.data(), c.j.data(), ratio)
                                  : overlapRatios<false>(first, first + n, x, b.r.data(), 0,
                                                         c.i.data(), c.j.data(), ratio);
    const bool tools = tool != toolPairs.end() && *tool < first + n;
    for (; tool != toolPairs.end() && *tool < first + n; ++tool) {
      const double q = overlapRatio(b, c, *tool);
      if (q > tp.ratio) tp = {q, *tool};
      ratio[*tool - first] = 0;
    }
    if (tools) { // the block's largest may be a tool pair's: scan what is left
      for (std::size_t q = 0; q < n; ++q)
        if (ratio[q] > pp.ratio) pp = {ratio[q], first + q};
    } else if (top > pp.ratio) { // the first pair of the block's largest
      std::size_t q = 0;
      while (ratio[q] != top) ++q;
      pp = {top, first + q};
    }
  }
  std::array<Best, kContactClasses> out;
  out[static_cast<std::size_t>(ContactClass::ParticleParticle)] = pp;
  out[static_cast<std::size_t>(ContactClass::ToolParticle)] = tp;
  return out;
}

// The radius of every body that is not a tool, or 0 if they differ (or there is none).
double commonRadius(const Bodies& b) {
  double r = -1;
  for (std::size_t n = 0; n < b.size(); ++n)
    if (!b.isTool(static_cast<Index>(n))) {
      if (r >= 0 && b.r[n] != r) return 0;
      r = b.r[n];
    }
  return std::max(r, 0.0);
}
} // namespace

void HertzValidity::observe(Scene& s) {
  const Bodies& b = s.bodies;
  const Contacts& c = s.contacts;
  if (toolPairsOf_ != std::pair{c.rebuilds, c.size()}) {
    toolPairs_.clear();
    for (std::size_t p = 0; p < c.size(); ++p)
      if (b.isTool(c.i[p]) || b.isTool(c.j[p])) toolPairs_.push_back(p);
    toolPairsOf_ = {c.rebuilds, c.size()};
    radius_ = commonRadius(b);
  }
  // Fixed chunks, combined in order with a strict '>': the first largest pair wins, as serially.
  constexpr std::size_t chunk = 8192;
  const std::size_t nChunks = (c.size() + chunk - 1) / chunk;
  std::vector<std::array<Best, kContactClasses>> found(nChunks);
  parallelFor(
      nChunks,
      [&](std::size_t k) {
        found[k] = largestOverlaps(k * chunk, std::min(c.size(), (k + 1) * chunk), b, c, toolPairs_,
                                   radius_);
      },
      1);
  std::array<Best, kContactClasses> best{};
  for (const auto& f : found)
    for (std::size_t k = 0; k < kContactClasses; ++k)
      if (f[k].ratio > best[k].ratio) best[k] = f[k];
  for (std::size_t k = 0; k < kContactClasses; ++k) {
    current_[k] = best[k].ratio;
    if (!(best[k].ratio > peak_[k].ratio)) continue;
    const Index i = c.i[best[k].pair], j = c.j[best[k].pair];
    const Vec3 d = b.x[j] - b.x[i];
    const double dist = d.norm(), overlap = b.r[i] + b.r[j] - dist;
    peak_[k] = {
        best[k].ratio, overlap, b.r[i] * b.r[j] / (b.r[i] + b.r[j]),       s.stepIndex, s.time,
        b.id[i],       b.id[j], b.x[i] + (b.r[i] - overlap / 2) / dist * d};
  }
  s.overlapMonitor = {current(ContactClass::ToolParticle), current(ContactClass::ParticleParticle),
                      true};
}

std::vector<double> HertzValidity::perBody(const Scene& s) {
  const Bodies& b = s.bodies;
  const Contacts& c = s.contacts;
  std::vector<double> out(b.size(), 0.0);
  if (c.byBody.start.size() != b.size() + 1) return out; // no contact list yet
  parallelFor(
      b.size(),
      [&](std::size_t n) {
        for (auto e = c.byBody.start[n]; e < c.byBody.start[n + 1]; ++e)
          out[n] = std::max(out[n], overlapRatio(b, c, Csr::interaction(c.byBody.entry[e])));
      },
      1024);
  return out;
}

std::string HertzValidity::summary() const {
  std::map<std::string, std::string> m{{"limit", json::number(kLimit)}};
  bool exceeded = false;
  for (std::size_t k = 0; k < kContactClasses; ++k) {
    const OverlapPeak& p = peak_[k];
    exceeded |= p.ratio > kLimit;
    m[std::string("max_") + contactClassName(static_cast<ContactClass>(k))] =
        p.step < 0
            ? "null"
            : json::object(
                  {{"overlap_over_r_star", json::number(p.ratio)},
                   {"overlap_m", json::number(p.overlap)},
                   {"r_star_m", json::number(p.rStar)},
                   {"step", std::to_string(p.step)},
                   {"time_s", json::number(p.time)},
                   {"body_ids", json::array({std::to_string(p.idI), std::to_string(p.idJ)})},
                   {"position_m", json::array({json::number(p.where.x()), json::number(p.where.y()),
                                               json::number(p.where.z())})}});
  }
  m["exceeded"] = exceeded ? "true" : "false";
  return json::object(m);
}

std::optional<std::string> HertzValidity::warning() const {
  std::string text;
  for (std::size_t k = 0; k < kContactClasses; ++k) {
    const OverlapPeak& p = peak_[k];
    if (!(p.ratio > kLimit)) continue;
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s%s %.3g (bodies %lld-%lld, t = %.4g s)",
                  text.empty() ? "" : "; ", contactClassName(static_cast<ContactClass>(k)), p.ratio,
                  static_cast<long long>(p.idI), static_cast<long long>(p.idJ), p.time);
    text += buf;
  }
  if (text.empty()) return std::nullopt;
  char limit[16];
  std::snprintf(limit, sizeof limit, "%g", kLimit);
  return "warning: Hertz contact past its validity (largest overlap / R* above " +
         std::string(limit) + "): " + text;
}

} // namespace spall
