#pragma once
// Spheres from a CSV file (packings made elsewhere): header with columns
// x,y,z,vx,vy,vz,radius,material,fixed (any order; extra columns ignored), SI units. An optional
// id column is kept as the body id (non-negative integers, unique among all bodies); without it,
// bodies are numbered on from the highest id so far. An optional group column names each
// sphere's body group (declared in [groups]); without it, every sphere is of spec.group.
#include "core/Scene.hpp"
#include <string>

namespace spall {

struct ParticleCsvSpec {
  std::string path;
  double bondDistance = 0; // bond every pair closer than this centre distance [m]; 0: no bonds
  bool cubeMass = false;   // mass rho (2r)^3 like lattice cells, instead of a solid sphere
  GroupId group = 0;       // of spheres without a group column
};

struct ParticleCsvReport {
  std::size_t particles = 0, bonds = 0, fixed = 0;
};

// Spheres whose centres are closer than this times the smaller radius are refused at load time.
inline constexpr double kMinCentreDistance = 0.5;

// Throws ConfigError (with file:line) for unreadable files, missing columns or bad values.
ParticleCsvReport loadParticleCsv(Scene& scene, const ParticleCsvSpec& spec);

} // namespace spall
