#include "engines/SpallDetector.hpp"
#include "core/Json.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include <algorithm>
#include <numeric>

namespace spall {

FragmentReport findFragments(const Scene& s, std::size_t minSize,
                             const std::vector<std::uint8_t>& groups) {
  const Bodies& b = s.bodies;
  const Bonds& bonds = s.bonds;
  const std::size_t n = b.size();
  auto isParticle = [&](Index k) { return groups.empty() ? !b.isTool(k) : groups[b.group[k]]; };
  std::vector<Index> parent(n);
  std::iota(parent.begin(), parent.end(), Index{0});
  auto root = [&](Index k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]]; // path halving
    return k;
  };
  for (std::size_t e = 0; e < bonds.size(); ++e) {
    if (!bonds.intact[e] || !isParticle(bonds.i[e]) || !isParticle(bonds.j[e])) continue;
    const Index ra = root(bonds.i[e]), rb = root(bonds.j[e]);
    // Linking the larger root under the smaller keeps every root the smallest index of its
    // component: the deterministic label.
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
  }

  std::vector<std::size_t> count(n, 0);
  std::vector<double> mass(n, 0);
  std::vector<Vec3> mx(n, Vec3::Zero()), mv(n, Vec3::Zero());
  std::vector<std::uint8_t> anchored(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<Index>(k);
    if (!isParticle(i)) continue;
    const Index r = root(i);
    ++count[r];
    mass[r] += b.m[k];
    mx[r] += b.m[k] * b.x[k];
    mv[r] += b.m[k] * b.v[k];
    anchored[r] |= b.blocked[k] == kBlockAll;
  }

  FragmentReport rep;
  rep.minSize = minSize;
  for (std::size_t k = 0; k < n; ++k) {
    if (count[k] == 0) continue; // not a root, or not a particle
    ++rep.components;
    if (anchored[k]) continue;
    rep.detachedParticles += count[k];
    if (count[k] == 1) {
      ++rep.freeParticles;
    } else if (count[k] < minSize) {
      ++rep.smallClusters;
      rep.smallClusterParticles += count[k];
    } else {
      rep.fragments.push_back(
          {static_cast<Index>(k), count[k], mass[k], mx[k] / mass[k], mv[k] / mass[k]});
    }
  }
  std::stable_sort(rep.fragments.begin(), rep.fragments.end(),
                   [](const Fragment& a, const Fragment& c) { return a.size > c.size; });
  return rep;
}

SpallDetector::SpallDetector(Params& p)
    : PeriodicRecorder(p, 1000, "fragment detections (rows of fragments.csv)"),
      minSize_(static_cast<std::size_t>(p.integer(
          "min_size", 2, Range::closed(2, 1e9),
          "smallest particle count of a listed fragment; smaller detached clusters are only "
          "counted (single particles separately)"))),
      groups_(p.sampleGroupSet("groups", "particle", "body groups of the sample's particles")) {}

void SpallDetector::open(Scene& s) {
  s.bodies.requireAny(groups_, label() + ".groups", "no fragment can be found");
  csv_.open(s.outputDir + "/fragments.csv",
            {"step", "time", "fragments", "largest_fragment", "detached_particles",
             "free_particles", "small_clusters", "components"});
}

void SpallDetector::record(const Scene& s) {
  last_ = findFragments(s, minSize_, groups_);
  if (last_.detachedParticles > 0 && !firstDetachment_) firstDetachment_ = s.time;
  const double largest = last_.fragments.empty() ? 0.0 : double(last_.fragments.front().size);
  csv_.row({double(s.stepIndex), s.time, double(last_.fragments.size()), largest,
            double(last_.detachedParticles), double(last_.freeParticles),
            double(last_.smallClusters), double(last_.components)});
}

void SpallDetector::reportSummary(const Scene&, std::map<std::string, std::string>& out) const {
  auto vec = [](const Vec3& v) {
    return json::array({json::number(v.x()), json::number(v.y()), json::number(v.z())});
  };
  std::vector<std::string> list, sizes;
  for (const Fragment& f : last_.fragments) sizes.push_back(std::to_string(f.size));
  out["fragment_sizes"] = json::array(sizes);
  out["free_particles"] = std::to_string(last_.freeParticles);
  for (const Fragment& f : last_.fragments)
    list.push_back(json::object({{"particles", std::to_string(f.size)},
                                 {"mass_kg", json::number(f.mass)},
                                 {"centre_m", vec(f.centre)},
                                 {"velocity_m_s", vec(f.velocity)}}));
  out["spall"] = json::object(
      {{"definition", json::quote("components over intact bonds without a fixed particle")},
       {"min_fragment_size", std::to_string(last_.minSize)},
       {"fragment_count", std::to_string(last_.fragments.size())},
       {"fragments", json::array(list)},
       {"free_particles", std::to_string(last_.freeParticles)},
       {"small_clusters", std::to_string(last_.smallClusters)},
       {"small_cluster_particles", std::to_string(last_.smallClusterParticles)},
       {"detached_particles", std::to_string(last_.detachedParticles)},
       {"components", std::to_string(last_.components)},
       {"first_detachment_time_s",
        firstDetachment_ ? json::number(*firstDetachment_) : std::string("null")}});
}

std::string SpallDetector::report(const Scene&) const {
  const FragmentReport& f = last_;
  std::string sizes;
  for (std::size_t k = 0; k < f.fragments.size() && k < 10; ++k)
    sizes += (k ? ", " : " (particles: ") + std::to_string(f.fragments[k].size);
  if (!f.fragments.empty()) sizes += f.fragments.size() > 10 ? ", ...)" : ")";
  return "  fragments " + std::to_string(f.fragments.size()) + sizes + "; free particles " +
         std::to_string(f.freeParticles) + "; small clusters " + std::to_string(f.smallClusters) +
         "\n";
}

SPALL_REGISTER_ENGINE(SpallDetector, "spall_detector",
                      "detached fragments over intact bonds (fragments.csv)");

} // namespace spall
