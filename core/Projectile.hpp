#pragma once
// The [projectile] generator (docs/model.md §8, thesis 4.1.2): a sphere of group projectile aimed
// at the centre of the [lattice] box's top face, with
//   speed  [m/s], angle [deg] between the trajectory and the surface plane (90: head-on; below
//   90 it also moves along +x), radius [m] or auto (diameter = min(side / 3, thickness / 2) of
//   the box), gap [m] (clearance after the placement onto the first particle in its path),
//   material (id), group (its body group, default projectile).
// ([impact] is the section's old name and still accepted.)
#include "core/Config.hpp"
#include "core/Microstructure.hpp"
#include "core/Scene.hpp"
#include <map>
#include <string>

namespace spall {

struct Projectile {
  BodySpec body;
  Vec3 direction = Vec3(0, 0, -1); // of the placement sweep (= of the velocity)
  double gap = 0;
  std::string summary; // JSON object for summary.json ("projectile")
  std::string note;    // one line for the run's report
};

// Reads [projectile] (after the materials; `box` is the [lattice] block).
Projectile readProjectile(Config& c, const Scene& s, const LatticeSpec& box);
// Adds it to the scene (after the sample) and places it onto the first particle in its path.
Index addProjectile(Scene& s, const Projectile& p);

} // namespace spall
