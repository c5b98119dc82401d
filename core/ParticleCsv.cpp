#include "core/ParticleCsv.hpp"
#include "core/Error.hpp"
#include "core/SpatialHash.hpp"
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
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

// Calls near(k, j) for every j < k of the spheres from `first` on whose centre lies within d of
// sphere k, using the sparse cell grid of cell size d (far-flung centres cost one cell each).
template <class F> void forNearPairs(const Scene& scene, std::size_t first, double d, F&& near) {
  const auto& x = scene.bodies.x;
  const std::size_t n = x.size() - first;
  if (n == 0) return;
  std::vector<SpatialHash::Cell> cells(n);
  for (std::size_t m = 0; m < n; ++m) cells[m] = cellOf(x[first + m], x[first], d);
  SpatialHash grid;
  grid.build(cells);
  for (std::size_t m = 0; m < n; ++m)
    grid.forNeighbours(cells[m], [&](std::uint32_t o) {
      const std::size_t k = first + m, j = first + o;
      if (o < m && (x[j] - x[k]).norm() < d) near(static_cast<Index>(k), static_cast<Index>(j));
    });
}

// Coincident or nearly coincident centres (closer than kMinCentreDistance times the smaller
// radius) have no contact normal and produce NaN forces: refused with both ids.
void rejectCoincident(const Scene& scene, std::size_t first, const std::vector<int>& lines,
                      const std::string& path) {
  const Bodies& b = scene.bodies;
  double rmax = 0;
  for (std::size_t k = first; k < b.size(); ++k) rmax = std::max(rmax, b.r[k]);
  forNearPairs(scene, first, kMinCentreDistance * rmax, [&](Index k, Index j) {
    const double dist = (b.x[k] - b.x[j]).norm();
    const double lim = kMinCentreDistance * std::min(b.r[k], b.r[j]);
    if (dist >= lim) return;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  ":%d: sphere %lld and sphere %lld (line %d) are %.3g m apart, closer than %g "
                  "times the smaller radius (%.3g m): coincident spheres have no contact normal",
                  lines[k - first], static_cast<long long>(b.id[k]),
                  static_cast<long long>(b.id[j]), lines[j - first], dist, kMinCentreDistance, lim);
    throw ConfigError(path + buf);
  });
}

// Bonds every pair closer than d, in an order independent of the hashing.
std::size_t bondNeighbours(Scene& scene, std::size_t first, double d) {
  std::vector<std::pair<Index, Index>> pairs;
  forNearPairs(scene, first, d, [&](Index k, Index j) { pairs.emplace_back(j, k); });
  std::sort(pairs.begin(), pairs.end());
  const auto& x = scene.bodies.x;
  for (const auto& [i, j] : pairs) scene.bonds.add(i, j, (x[j] - x[i]).norm());
  return pairs.size();
}
// The id in column c of a row: a non-negative integer not used by any earlier body.
BodyId readId(const std::vector<std::string>& cells, std::size_t c, const std::string& path, int ln,
              std::unordered_map<BodyId, int>& idLine) {
  const std::string where = path + ":" + std::to_string(ln) + ": ";
  char* end = nullptr;
  errno = 0;
  const long long id = c < cells.size() ? std::strtoll(cells[c].c_str(), &end, 10) : -1;
  if (c >= cells.size() || cells[c].empty() || end != cells[c].c_str() + cells[c].size() ||
      errno != 0 || id < 0)
    throw ConfigError(where + "bad value in column 'id' (a non-negative integer)");
  const auto [it, fresh] = idLine.emplace(id, ln);
  if (!fresh)
    throw ConfigError(where + "id " + std::to_string(id) + " is already used" +
                      (it->second > 0 ? " on line " + std::to_string(it->second)
                                      : std::string(" by a body defined elsewhere")) +
                      " (ids must be unique)");
  return id;
}

} // namespace

ParticleCsvReport loadParticleCsv(Scene& scene, const ParticleCsvSpec& spec) {
  std::ifstream in(spec.path);
  std::error_code ec; // a directory opens, then reads as an empty file
  if (!in || std::filesystem::is_directory(spec.path, ec))
    throw ConfigError("cannot read particle file '" + spec.path + "'" +
                      (std::filesystem::is_directory(spec.path, ec) ? " (a directory)" : ""));
  std::string line;
  if (!std::getline(in, line)) throw ConfigError(spec.path + ": empty file (expected a header)");
  const auto header = splitCsv(line);
  std::map<std::string, std::size_t> col;
  for (std::size_t k = 0; k < header.size(); ++k) // a repeated column would be read from one copy
    if (!col.emplace(header[k], k).second && !header[k].empty())
      throw ConfigError(spec.path + ":1: column '" + header[k] +
                        "' appears more than once in the header");
  const char* names[] = {"x", "y", "z", "vx", "vy", "vz", "radius", "material", "fixed"};
  for (const char* n : names)
    if (!col.count(n))
      throw ConfigError(spec.path + ":1: missing column '" + n +
                        "' (need x,y,z,vx,vy,vz,radius,material,fixed)");
  ParticleCsvReport rep;
  const std::size_t first = scene.bodies.size();
  std::vector<int> lines; // file line of each sphere, for messages
  const bool hasId = col.count("id") != 0, hasGroup = col.count("group") != 0;
  const BodyGroups& groups = scene.bodies.groups;
  std::unordered_map<BodyId, int> idLine; // id -> file line (0: a body from elsewhere)
  if (hasId)
    for (std::size_t k = 0; k < first; ++k) idLine[scene.bodies.id[k]] = 0;
  for (int ln = 2; std::getline(in, line); ++ln) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto cells = splitCsv(line);
    if (cells.size() > header.size()) // a value too many shifts the others out of their columns
      throw ConfigError(spec.path + ":" + std::to_string(ln) + ": " + std::to_string(cells.size()) +
                        " values, but the header names " + std::to_string(header.size()) +
                        " columns");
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
    if (!(v[7] >= 0 && v[7] < static_cast<double>(scene.materials.size())) ||
        v[7] != std::floor(v[7]))
      throw ConfigError(spec.path + ":" + std::to_string(ln) + ": material " +
                        cells[col["material"]] + " is not defined");
    b.material = static_cast<std::int32_t>(v[7]);
    const double rho = scene.materials[b.material].rho;
    b.mass = spec.cubeMass ? rho * std::pow(2 * b.radius, 3)
                           : rho * 4.0 / 3.0 * std::numbers::pi * std::pow(b.radius, 3);
    if (!std::isfinite(b.mass) || b.mass <= 0) // 0: rho r^3 below the range of doubles
      throw ConfigError(spec.path + ":" + std::to_string(ln) + ": radius " + cells[col["radius"]] +
                        " gives a mass that is not finite and positive");
    if (v[8] != 0 && v[8] != 1)
      throw ConfigError(spec.path + ":" + std::to_string(ln) + ": column 'fixed' is 0 or 1, not " +
                        cells[col["fixed"]]);
    if (v[8] == 1) b.blocked = kBlockAll, b.v.setZero(), ++rep.fixed;
    if (hasId) b.id = readId(cells, col["id"], spec.path, ln, idLine);
    b.group = spec.group;
    if (hasGroup) {
      const std::string name = col["group"] < cells.size() ? cells[col["group"]] : "";
      const auto g = groups.find(name);
      if (!g)
        throw ConfigError(spec.path + ":" + std::to_string(ln) +
                          ": column 'group': " + groups.unknown(name));
      b.group = *g;
    }
    scene.bodies.add(b);
    lines.push_back(ln);
    ++rep.particles;
  }
  rejectCoincident(scene, first, lines, spec.path);
  if (spec.bondDistance > 0) rep.bonds = bondNeighbours(scene, first, spec.bondDistance);
  return rep;
}

} // namespace spall
