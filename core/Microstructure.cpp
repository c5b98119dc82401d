#include "core/Microstructure.hpp"
#include "core/Error.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace spall {

namespace {
std::string shortNumber(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}
} // namespace

LatticeReport latticeGeometry(const LatticeSpec& spec) {
  if ((spec.size.array() <= 0).any()) throw ConfigError("lattice box sizes must be positive");
  if (!(spec.porosity >= 0 && spec.porosity < 1))
    throw ConfigError("porosity " + std::to_string(spec.porosity) + " must be in [0, 1)");
  LatticeReport rep;
  // docs/model.md §1: a = cbrt(V / N) from a target count, else a = 2R.
  if (spec.count > 0)
    rep.spacing = std::cbrt(spec.size.prod() / static_cast<double>(spec.count));
  else if (spec.radius > 0)
    rep.spacing = 2 * spec.radius;
  else
    throw ConfigError("lattice needs a positive particle count or radius");
  // Counts in floating point first: an integer product could wrap past the limit.
  double sites = 1;
  for (int d = 0; d < 3; ++d) sites *= std::max(1.0, std::round(spec.size[d] / rep.spacing));
  if (!(sites <= kMaxLatticeSites))
    throw ConfigError("lattice: box / spacing gives " + shortNumber(sites) +
                      " sites, more than the limit of " +
                      shortNumber(static_cast<double>(kMaxLatticeSites)));
  // Positions of magnitude M carry a rounding of eps M, which must stay below 1e-8 of the spacing
  // for the bonds' stretches to be resolved (docs/model.md §3): a box within ~5 m of the origin
  // at a = 116 nm; far beyond, neighbouring sites even round to one position.
  const double far =
      spec.origin.cwiseAbs().cwiseMax((spec.origin + spec.size).cwiseAbs()).maxCoeff();
  if (!(far * std::numeric_limits<double>::epsilon() <= 1e-8 * rep.spacing))
    throw ConfigError("lattice: sites " + shortNumber(rep.spacing) + " m apart at " +
                      shortNumber(far) +
                      " m from the origin: positions (16 digits) cannot "
                      "resolve the bonds' stretches; put lattice.origin nearer to 0");
  for (int d = 0; d < 3; ++d)
    rep.cells[d] = static_cast<int>(std::max(1.0, std::round(spec.size[d] / rep.spacing)));
  rep.sites = static_cast<std::size_t>(sites);
  rep.radius = rep.spacing / 2;
  return rep;
}

LatticeReport buildLattice(Scene& scene, const LatticeSpec& spec, BodyId firstId) {
  const Material& mat = scene.material(spec.material);
  LatticeReport rep = latticeGeometry(spec);
  const auto [nx, ny, nz] = rep.cells;
  const double a = rep.spacing;

  // docs/model.md §2: delete the first round(p N) sites of a seeded permutation (nested in p).
  rep.deleted =
      static_cast<std::size_t>(std::llround(spec.porosity * static_cast<double>(rep.sites)));
  std::vector<std::uint8_t> present(rep.sites, 1);
  if (rep.deleted > 0) {
    Rng rng(spec.seed);
    const auto perm = rng.permutation(static_cast<std::uint32_t>(rep.sites));
    for (std::size_t k = 0; k < rep.deleted; ++k) present[perm[k]] = 0;
  }
  rep.particles = rep.sites - rep.deleted;
  rep.porosity = static_cast<double>(rep.deleted) / static_cast<double>(rep.sites);

  // Copies of the bindings: clang 14 (the fuzz build) cannot capture structured bindings.
  const std::size_t sx = static_cast<std::size_t>(nx), sy = static_cast<std::size_t>(ny);
  auto site = [&](int ix, int iy, int iz) {
    return static_cast<std::size_t>(ix) + sx * (iy + sy * iz);
  };
  std::vector<Index> bodyOf(rep.sites, -1);
  Bodies& b = scene.bodies;
  rep.firstBody = b.size();
  b.reserve(b.size() + rep.particles);
  const double mass = mat.rho * a * a * a; // docs/model.md §1: each cell carries its material
  for (int iz = 0; iz < nz; ++iz)
    for (int iy = 0; iy < ny; ++iy)
      for (int ix = 0; ix < nx; ++ix) {
        const std::size_t s = site(ix, iy, iz);
        if (!present[s]) continue;
        BodySpec p;
        p.x = spec.origin + a * Vec3(ix + 0.5, iy + 0.5, iz + 0.5);
        p.mass = mass;
        p.radius = rep.radius;
        p.material = spec.material;
        p.group = spec.group;
        p.id = firstId + static_cast<BodyId>(s);
        bodyOf[s] = b.add(p);
      }
  if (!spec.bonds) return rep;

  // docs/model.md §3: bond every present pair of the 26 neighbours; walk the 13 forward directions.
  // b0 is the lattice distance of the bond's class (the centres' distance to rounding), the same
  // for every bond of a direction: engines/LatticeBonds keeps one length and law per direction.
  const double length[3] = {a, a * std::sqrt(2.0), a * std::sqrt(3.0)};
  BondLattice block;
  block.cells = rep.cells;
  block.firstBody = static_cast<Index>(rep.firstBody);
  block.particles = rep.particles;
  block.firstId = firstId;
  block.firstBond = scene.bonds.size();
  scene.bonds.reserve(scene.bonds.size() + 13 * rep.particles); // no copies while growing
  for (int iz = 0; iz < nz; ++iz)
    for (int iy = 0; iy < ny; ++iy)
      for (int ix = 0; ix < nx; ++ix) {
        const Index me = bodyOf[site(ix, iy, iz)];
        if (me < 0) continue;
        for (int dz = 0; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const bool forward = dz > 0 || (dz == 0 && (dy > 0 || (dy == 0 && dx > 0)));
              const int jx = ix + dx, jy = iy + dy, jz = iz + dz;
              if (!forward || jx < 0 || jy < 0 || jx >= nx || jy >= ny || jz >= nz) continue;
              const Index other = bodyOf[site(jx, jy, jz)];
              if (other < 0) continue;
              const int cls =
                  std::abs(dx) + std::abs(dy) + std::abs(dz); // 1 face, 2 edge, 3 corner
              scene.bonds.add(me, other, length[cls - 1]);
              ++rep.bondsByClass[cls - 1];
            }
      }
  block.bonds = scene.bonds.size() - block.firstBond;
  scene.bonds.lattices.push_back(block);
  return rep;
}

} // namespace spall
