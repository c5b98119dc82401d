#include "core/SceneFile.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include "core/MemoryBudget.hpp"
#include "core/ParticleCsv.hpp"
#include "core/Placement.hpp"
#include "core/Projectile.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace spall {

void readMaterials(Config& c, Scene& s) {
  s.materials.assign(1, Material{});
  for (const auto& sec : c.sectionsWithPrefix("material.")) {
    const std::string idText = sec.substr(sec.find('.') + 1);
    if (idText.empty() || idText.find_first_not_of("0123456789") != std::string::npos ||
        idText.size() > 3)
      throw ConfigError("[" + sec +
                        "]: material sections are numbered: [material.0], [material.1], ...");
    const auto id = static_cast<std::size_t>(std::stoi(idText));
    if (id >= s.materials.size()) s.materials.resize(id + 1);
  }
  for (std::size_t id = 0; id < s.materials.size(); ++id) {
    Params p(c, "material." + std::to_string(id));
    const Material d;
    Material& m = s.materials[id];
    m.name = p.text("name", id == 0 ? d.name : "material" + std::to_string(id), "label");
    m.E = p.real("E", d.E, Range::positive(), "Young's modulus [Pa]");
    m.nu = p.real("nu", d.nu, Range{-1, 0.5, true, true}, "Poisson ratio [-]");
    m.rho = p.real("rho", d.rho, Range::positive(), "density [kg/m^3]");
    m.gamma = p.real("gamma", d.gamma, Range::positive(), "surface energy [J/m^2]");
    m.lambda = p.real("lambda", d.lambda, Range::positive(), "atomic bond length [m]");
  }
}

namespace {
// [groups]: every generator and engine after it names groups from these.
void readGroups(Config& c, Scene& s) {
  Params p(c, "groups");
  const auto particles =
      p.words("particles", "particle", "body groups of sample particles (binned by the collider)");
  const auto tools = p.words("tools", "indenter projectile",
                             "body groups of tools: large bodies (indenter, projectile) tested "
                             "against every body, placed onto the sample");
  // The error names the key the user wrote: particles alone, or tools if it was given.
  try {
    BodyGroups(particles, {});
  } catch (const ConfigError& e) {
    p.fail("particles", e.what());
  }
  try {
    s.bodies.groups = BodyGroups(particles, tools);
  } catch (const ConfigError& e) {
    p.fail(c.has("groups.tools") ? "tools" : "particles", e.what());
  }
}

std::string brief(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

std::uint8_t blockedFrom(Params& p) {
  std::uint8_t mask = kFreeDof;
  for (const auto& w :
       p.words("blocked", "none", "blocked degrees of freedom: none, x, y, z, all")) {
    if (w == "x")
      mask |= kBlockX;
    else if (w == "y")
      mask |= kBlockY;
    else if (w == "z")
      mask |= kBlockZ;
    else if (w == "all")
      mask |= kBlockAll;
    else if (w != "none")
      p.fail("blocked", "'" + w + "' is not one of none, x, y, z, all");
  }
  return mask;
}

struct SphereSpec {
  std::string name;
  BodySpec body;
  bool touch = false;
  Vec3 direction;
  double gap = 0;
};

SphereSpec readSphere(Config& c, const Scene& s, const std::string& section) {
  Params p(c, section, &s.bodies.groups);
  SphereSpec out;
  out.name = section.substr(section.find('.') + 1);
  BodySpec& b = out.body;
  b.radius = p.requiredReal("radius", Range::positive(), "sphere radius [m]");
  b.x = p.vec3("position", Vec3::Zero(),
               "centre [m] (with touch = true: start of the placement sweep)");
  b.v = p.vec3("velocity", Vec3::Zero(), "initial velocity [m/s]");
  b.material = static_cast<std::int32_t>(
      p.integer("material", 0, Range::closed(0, double(s.materials.size()) - 1), "material id"));
  b.group = p.group("group", "indenter", "body group");
  b.blocked = blockedFrom(p);
  const double rho = s.material(b.material).rho;
  const auto mass =
      p.realOrAuto("mass", Range::positive(), "mass [kg]; auto: solid sphere rho 4/3 pi r^3");
  b.mass = mass.value_or(rho * 4.0 / 3.0 * std::numbers::pi * b.radius * b.radius * b.radius);
  if (!std::isfinite(b.mass) || b.mass <= 0)
    p.fail("radius", "gives a mass that is not finite and positive");
  out.touch = p.boolean("touch", false,
                        "move it along `direction` until it touches the sample (zero overlap)");
  out.direction = p.vec3("direction", Vec3(0, 0, -1), "placement direction (into the sample)");
  if (!(out.direction.norm() > 0) || !std::isfinite(out.direction.norm()))
    p.fail("direction", "must be a non-zero vector");
  out.gap = p.real("gap", 0, Range::nonNegative(), "clearance left by the placement [m]");
  return out;
}

LatticeSpec readLattice(Config& c, const Scene& s, std::uint64_t seed) {
  Params p(c, "lattice", &s.bodies.groups);
  LatticeSpec L;
  L.origin = p.vec3("origin", Vec3::Zero(), "lower corner of the box [m]");
  L.size = p.vec3("size", L.size, "box Lx Ly Lz [m]");
  if (!(L.size.minCoeff() > 0)) p.fail("size", "box sides must be positive");
  L.count = p.integer("count", 0, Range::closed(0, double(kMaxLatticeSites)),
                      "target particle count of the dense box (or give radius)");
  L.radius = p.real("radius", 0, Range::nonNegative(), "particle radius [m] (used when count = 0)");
  if (L.count == 0 && L.radius == 0) p.fail("radius", "give lattice.radius or lattice.count");
  if (L.count == 0 && 2 * L.radius > L.size.minCoeff())
    p.fail("radius", "particle diameter " + brief(2 * L.radius) +
                         " m is larger than the smallest box side " + brief(L.size.minCoeff()) +
                         " m");
  L.porosity =
      p.real("porosity", 0, Range::halfOpen(0, 1), "porosity: fraction of sites deleted [-]");
  L.seed = static_cast<std::uint64_t>(p.integer("seed", static_cast<std::int64_t>(seed),
                                                Range::nonNegative(),
                                                "deletion seed (default: run.seed)"));
  L.material = static_cast<std::int32_t>(
      p.integer("material", 0, Range::closed(0, double(s.materials.size()) - 1), "material id"));
  L.bonds = p.boolean("bonds", true, "bond every pair of the 26 lattice neighbours");
  L.group = p.group("group", "particle", "body group of the particles");
  // A tool is tested against every body by the collider: a block of tools is quadratic.
  if (s.bodies.groups.isTool(L.group))
    p.fail("group", "'" + s.bodies.groups.name(L.group) +
                        "' is a tool group (groups.tools); a lattice is sample particles: give "
                        "one of groups.particles");
  return L;
}

// An indenter or projectile whose radius exceeds the sample's lateral side only meets its edges
// (a diameter somewhat above the side is usual for small indentation samples).
void checkToolFitsBox(Config& c, const BodyGroups& g, const SphereSpec& t, const LatticeSpec& L) {
  if (!g.isTool(t.body.group)) return;
  const double side = std::min(L.size.x(), L.size.y());
  if (t.body.radius > side)
    c.fail("sphere." + t.name + ".radius",
           "radius " + brief(t.body.radius) + " m of this " + g.name(t.body.group) +
               " is larger than the [lattice] box (side " + brief(side) + " m)");
}
} // namespace

BuildReport buildScene(Config& c, Scene& s, std::uint64_t seed, const Registry& r) {
  // Every key is read and checked before the first body is built, so a misspelt section or key
  // is reported as such and not as a consequence of a default.
  readMaterials(c, s);
  readGroups(c, s);
  std::optional<LatticeSpec> lattice;
  if (c.hasSection("lattice")) lattice = readLattice(c, s, seed);
  std::optional<ParticleCsvSpec> csv;
  if (c.hasSection("particles_csv")) {
    Params p(c, "particles_csv", &s.bodies.groups);
    ParticleCsvSpec spec;
    spec.path = p.text("file", "", "CSV with x,y,z,vx,vy,vz,radius,material,fixed[,id,group]");
    spec.bondDistance = p.real("bond_distance", 0, Range::nonNegative(),
                               "bond pairs closer than this [m]; 0: none");
    spec.cubeMass = p.boolean("cube_mass", false,
                              "mass rho (2r)^3 (lattice convention) instead of a solid sphere");
    spec.group = p.group("group", "particle", "body group of spheres without a group column");
    if (spec.path.empty()) p.fail("file", "missing file name");
    csv = spec;
  }
  std::vector<SphereSpec> spheres;
  for (const auto& sec : c.sectionsWithPrefix("sphere.")) {
    spheres.push_back(readSphere(c, s, sec));
    if (lattice) checkToolFitsBox(c, s.bodies.groups, spheres.back(), *lattice);
  }
  c.renameSection("impact", "projectile");
  std::optional<Projectile> projectile;
  if (c.hasSection("projectile")) {
    if (!lattice)
      throw ConfigError("[projectile] needs a [lattice] sample (the box sets the projectile's "
                        "radius and aim)");
    projectile = readProjectile(c, s, *lattice);
    for (const SphereSpec& sp : spheres)
      if (sp.body.group == projectile->body.group || sp.name == "projectile")
        c.fail("sphere." + sp.name + ".radius",
               "a second projectile: the projectile is derived from [projectile] (old name "
               "[impact]); set its speed, angle, radius, gap or material there");
  }
  if (!lattice && !csv && spheres.empty())
    throw ConfigError("the scene has no bodies: add [lattice], [particles_csv] or [sphere.NAME]");
  buildEngines(c, s, r);
  c.checkAllUsed();

  BuildReport rep;
  std::vector<std::string> names, tools; // GroupId order: the VTK group array's values
  for (std::size_t g = 0; g < s.bodies.groups.size(); ++g) {
    names.push_back(json::quote(s.bodies.groups.name(static_cast<GroupId>(g))));
    if (s.bodies.groups.isTool(static_cast<GroupId>(g))) tools.push_back(names.back());
  }
  rep.summary["body_groups"] = json::array(names);
  rep.summary["tool_groups"] = json::array(tools);
  if (lattice) {
    const LatticeReport geometry = latticeGeometry(*lattice);
    const double bonds = lattice->bonds ? 13.0 * static_cast<double>(geometry.sites) : 0.0;
    checkMemory(static_cast<double>(geometry.sites), bonds, "the [lattice] block");
    const LatticeReport r = buildLattice(s, *lattice);
    rep.lattice = r;
    rep.summary["lattice"] = json::object(
        {{"cells", json::array({std::to_string(r.cells[0]), std::to_string(r.cells[1]),
                                std::to_string(r.cells[2])})},
         {"spacing_m", json::number(r.spacing)},
         {"radius_m", json::number(r.radius)},
         {"sites", std::to_string(r.sites)},
         {"particles", std::to_string(r.particles)},
         {"porosity_achieved", json::number(r.porosity)},
         {"bonds_face_edge_corner",
          json::array({std::to_string(r.bondsByClass[0]), std::to_string(r.bondsByClass[1]),
                       std::to_string(r.bondsByClass[2])})}});
  }
  if (csv) {
    const auto r = loadParticleCsv(s, *csv);
    rep.summary["particles_csv"] = json::object({{"particles", std::to_string(r.particles)},
                                                 {"bonds", std::to_string(r.bonds)},
                                                 {"fixed", std::to_string(r.fixed)}});
  }
  for (const SphereSpec& sp : spheres) {
    const Index k = s.bodies.add(sp.body);
    if (sp.touch) placeTouching(s, k, sp.direction, sp.gap);
    rep.spheres[sp.name] = k;
  }
  if (projectile) {
    rep.spheres["projectile"] = addProjectile(s, *projectile);
    rep.summary["projectile"] = projectile->summary;
    rep.notes.push_back(projectile->note);
  }
  return rep;
}

std::vector<EngineEntry> engineList(Config& c) {
  std::vector<EngineEntry> out;
  for (const auto& item : c.words("engines.list", "", "ordered engine list: type or type:label")) {
    const auto colon = item.find(':');
    const std::string type = item.substr(0, colon);
    const std::string label = colon == std::string::npos ? type : item.substr(colon + 1);
    if (type.empty() || label.empty() || label.find_first_of(":.[]") != std::string::npos)
      c.fail("engines.list", "'" + item + "' is not type or type:label");
    for (const auto& e : out)
      if (e.label == label)
        c.fail("engines.list", "'" + label +
                                   "' is listed twice (its forces or files would be doubled); "
                                   "give each copy its own label, e.g. " +
                                   type + ":" + label + "2");
    out.push_back({type, label});
  }
  return out;
}

void buildEngines(Config& c, Scene& s, const Registry& r) {
  const auto list = engineList(c);
  if (list.empty())
    throw ConfigError(
        "engines.list is empty: list the engines to run (see spall-run --list-engines)");
  for (const auto& e : list) {
    Params p(c, e.label, &s.bodies.groups);
    s.addEngine(r.create(e.type, p));
  }
  s.checkEngineOrder(); // here too, so --check finds a wrong order
  // Keys of a retired engine's section (not relabelled to a listed engine): say what replaced it
  // rather than the generic unknown-key error.
  for (const auto& [name, hint] : r.retired()) {
    const auto keys = c.keysInSection(name);
    const bool listed = std::any_of(list.begin(), list.end(),
                                    [&](const EngineEntry& e) { return e.label == name; });
    if (!keys.empty() && !listed)
      c.fail(name + "." + keys.front(), "engine '" + name + "' " + hint);
  }
}

} // namespace spall
