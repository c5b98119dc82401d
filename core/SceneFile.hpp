#pragma once
// Builds a scene from a configuration (the scene-file format documented in README.md):
//   [material.N]      material N (E nu rho gamma lambda); material.0 defaults to YSZ
//                     (docs/model.md §1)
//   [groups]          the body groups: particles = ..., tools = ... (core/BodyGroups.hpp)
//   [lattice]         a bonded porous block (core/Microstructure)
//   [particles_csv]   spheres from a CSV file (core/ParticleCsv)
//   [sphere.NAME]     single spheres: indenter, projectile, ...
//   [projectile]      a projectile aimed at the [lattice] box (core/Projectile.hpp)
//   [engines] list    the ordered engine list; each engine's parameters in its own section
#include "core/Config.hpp"
#include "core/Microstructure.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace spall {

struct BuildReport {
  std::optional<LatticeReport> lattice;
  std::map<std::string, Index> spheres;       // name -> body index
  std::map<std::string, std::string> summary; // JSON values for summary.json
  std::vector<std::string> notes;             // lines for the run's report
};

void readMaterials(Config& c, Scene& s);
// Materials, engines, then bodies and bonds from the generator sections. Every key is read and
// checked (unknown keys, types, ranges, cross-key rules) before any body is built.
BuildReport buildScene(Config& c, Scene& s, std::uint64_t seed, const Registry& r);
struct EngineEntry {
  std::string type, label; // label names the parameter section (= type unless "type:label")
};
// The entries of engines.list, in order; a label listed twice is an error.
std::vector<EngineEntry> engineList(Config& c);
// Creates the engines of engines.list ("type" or "type:label"; parameters in section label).
void buildEngines(Config& c, Scene& s, const Registry& r);

} // namespace spall
