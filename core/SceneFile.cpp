#include "core/SceneFile.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include "core/ParticleCsv.hpp"
#include "core/Placement.hpp"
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

Index addSphere(Config& c, Scene& s, const std::string& section) {
  Params p(c, section);
  BodySpec b;
  b.radius = p.requiredReal("radius", Range::positive(), "sphere radius [m]");
  b.x = p.vec3("position", Vec3::Zero(),
               "centre [m] (with touch = true: start of the placement sweep)");
  b.v = p.vec3("velocity", Vec3::Zero(), "initial velocity [m/s]");
  b.material =
      static_cast<std::int32_t>(p.integer("material", 0, Range::nonNegative(), "material id"));
  b.group = groupFromName(
      p.choice("group", "indenter", {"indenter", "projectile", "particle"}, "body group"));
  b.blocked = blockedFrom(p);
  const double rho = s.material(b.material).rho;
  const auto mass =
      p.realOrAuto("mass", Range::positive(), "mass [kg]; auto: solid sphere rho 4/3 pi r^3");
  b.mass = mass.value_or(rho * 4.0 / 3.0 * std::numbers::pi * b.radius * b.radius * b.radius);
  const bool touch = p.boolean(
      "touch", false, "move it along `direction` until it touches the sample (zero overlap)");
  const Vec3 dir = p.vec3("direction", Vec3(0, 0, -1), "placement direction (into the sample)");
  const double gap = p.real("gap", 0, Range::nonNegative(), "clearance left by the placement [m]");
  const Index k = s.bodies.add(b);
  if (touch) placeTouching(s, k, dir, gap);
  return k;
}
} // namespace

BuildReport buildBodies(Config& c, Scene& s, std::uint64_t seed) {
  BuildReport rep;
  if (c.hasSection("lattice")) {
    Params p(c, "lattice");
    LatticeSpec L;
    L.origin = p.vec3("origin", Vec3::Zero(), "lower corner of the box [m]");
    L.size = p.vec3("size", L.size, "box Lx Ly Lz [m]");
    L.count = p.integer("count", 0, Range::nonNegative(),
                        "target particle count of the dense box (or give radius)");
    L.radius =
        p.real("radius", 0, Range::nonNegative(), "particle radius [m] (used when count = 0)");
    L.porosity =
        p.real("porosity", 0, Range::halfOpen(0, 1), "porosity: fraction of sites deleted [-]");
    L.seed = static_cast<std::uint64_t>(p.integer("seed", static_cast<std::int64_t>(seed),
                                                  Range::nonNegative(),
                                                  "deletion seed (default: run.seed)"));
    L.material =
        static_cast<std::int32_t>(p.integer("material", 0, Range::nonNegative(), "material id"));
    L.bonds = p.boolean("bonds", true, "bond every pair of the 26 lattice neighbours");
    const LatticeReport r = buildLattice(s, L);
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
  if (c.hasSection("particles_csv")) {
    Params p(c, "particles_csv");
    ParticleCsvSpec spec;
    spec.path = p.text("file", "", "CSV with x,y,z,vx,vy,vz,radius,material,fixed");
    spec.bondDistance = p.real("bond_distance", 0, Range::nonNegative(),
                               "bond pairs closer than this [m]; 0: none");
    spec.cubeMass = p.boolean("cube_mass", false,
                              "mass rho (2r)^3 (lattice convention) instead of a solid sphere");
    if (spec.path.empty()) p.fail("file", "missing file name");
    const auto r = loadParticleCsv(s, spec);
    rep.summary["particles_csv"] = json::object({{"particles", std::to_string(r.particles)},
                                                 {"bonds", std::to_string(r.bonds)},
                                                 {"fixed", std::to_string(r.fixed)}});
  }
  for (const auto& sec : c.sectionsWithPrefix("sphere."))
    rep.spheres[sec.substr(7)] = addSphere(c, s, sec);
  if (s.bodies.size() == 0)
    throw ConfigError("the scene has no bodies: add [lattice], [particles_csv] or [sphere.NAME]");
  return rep;
}

std::vector<EngineEntry> engineList(Config& c) {
  std::vector<EngineEntry> out;
  for (const auto& item : c.words("engines.list", "", "ordered engine list: type or type:label")) {
    const auto colon = item.find(':');
    const std::string type = item.substr(0, colon);
    out.push_back({type, colon == std::string::npos ? type : item.substr(colon + 1)});
  }
  return out;
}

void buildEngines(Config& c, Scene& s, const Registry& r) {
  const auto list = engineList(c);
  if (list.empty())
    throw ConfigError(
        "engines.list is empty: list the engines to run (see spall-run --list-engines)");
  for (const auto& e : list) {
    Params p(c, e.label);
    s.addEngine(r.create(e.type, p));
  }
}

} // namespace spall
