#include "core/ParticleCsv.hpp"
#include "core/Error.hpp"
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <unordered_map>

namespace spall {

namespace {
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) {
    const auto b = cell.find_first_not_of(" \t\r"), e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  return out;
}

// Bonds every pair closer than d, found with a uniform grid of cell size d.
std::size_t bondNeighbours(Scene& scene, std::size_t first, double d) {
  const auto& x = scene.bodies.x;
  auto cellOf = [&](const Vec3& p) {
    return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / d)),
                           static_cast<int>(std::floor(p.y() / d)),
                           static_cast<int>(std::floor(p.z() / d)));
  };
  auto key = [](const Eigen::Vector3i& c) {
    return (static_cast<std::int64_t>(c.x()) * 73856093) ^
           (static_cast<std::int64_t>(c.y()) * 19349663) ^
           (static_cast<std::int64_t>(c.z()) * 83492791);
  };
  std::unordered_map<std::int64_t, std::vector<Index>> grid;
  for (std::size_t k = first; k < x.size(); ++k)
    grid[key(cellOf(x[k]))].push_back(static_cast<Index>(k));
  std::size_t n = 0;
  for (std::size_t k = first; k < x.size(); ++k) {
    const Eigen::Vector3i c = cellOf(x[k]);
    std::vector<Index> near;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = grid.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == grid.end()) continue;
          for (Index j : it->second)
            if (j > static_cast<Index>(k) && (x[j] - x[k]).norm() < d) near.push_back(j);
        }
    std::sort(near.begin(), near.end()); // bond order independent of hashing
    near.erase(std::unique(near.begin(), near.end()), near.end());
    for (Index j : near) scene.bonds.add(static_cast<Index>(k), j, (x[j] - x[k]).norm()), ++n;
  }
  return n;
}
} // namespace

ParticleCsvReport loadParticleCsv(Scene& scene, const ParticleCsvSpec& spec) {
  std::ifstream in(spec.path);
  if (!in) throw ConfigError("cannot read particle file '" + spec.path + "'");
  std::string line;
  if (!std::getline(in, line)) throw ConfigError(spec.path + ": empty file (expected a header)");
  const auto header = splitCsv(line);
  std::map<std::string, std::size_t> col;
  for (std::size_t k = 0; k < header.size(); ++k) col[header[k]] = k;
  const char* names[] = {"x", "y", "z", "vx", "vy", "vz", "radius", "material", "fixed"};
  for (const char* n : names)
    if (!col.count(n))
      throw ConfigError(spec.path + ":1: missing column '" + n +
                        "' (need x,y,z,vx,vy,vz,radius,material,fixed)");
  ParticleCsvReport rep;
  const std::size_t first = scene.bodies.size();
  for (int ln = 2; std::getline(in, line); ++ln) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto cells = splitCsv(line);
    double v[9];
    for (int k = 0; k < 9; ++k) {
      const std::size_t c = col[names[k]];
      char* end = nullptr;
      if (c >= cells.size() || cells[c].empty() ||
          (v[k] = std::strtod(cells[c].c_str(), &end), end != cells[c].c_str() + cells[c].size()) ||
          !std::isfinite(v[k]))
        throw ConfigError(spec.path + ":" + std::to_string(ln) + ": bad value in column '" +
                          names[k] + "'");
    }
    if (v[6] <= 0)
      throw ConfigError(spec.path + ":" + std::to_string(ln) + ": radius must be positive");
    BodySpec b;
    b.x = Vec3(v[0], v[1], v[2]);
    b.v = Vec3(v[3], v[4], v[5]);
    b.radius = v[6];
    b.material = static_cast<std::int32_t>(v[7]);
    if (b.material != v[7] || b.material < 0 ||
        static_cast<std::size_t>(b.material) >= scene.materials.size())
      throw ConfigError(spec.path + ":" + std::to_string(ln) + ": material " +
                        cells[col["material"]] + " is not defined");
    const double rho = scene.materials[b.material].rho;
    b.mass = spec.cubeMass ? rho * std::pow(2 * b.radius, 3)
                           : rho * 4.0 / 3.0 * std::numbers::pi * std::pow(b.radius, 3);
    if (v[8] != 0) b.blocked = kBlockAll, b.v.setZero(), ++rep.fixed;
    scene.bodies.add(b);
    ++rep.particles;
  }
  if (spec.bondDistance > 0) rep.bonds = bondNeighbours(scene, first, spec.bondDistance);
  return rep;
}

} // namespace spall
