#pragma once
// Placing a tool body (indenter, projectile) on the surface (docs/model.md §8-9).
#include "core/Scene.hpp"

namespace spall {

// Moves body `tool` along `direction` (unit, pointing into the sample) so that it touches the
// first particle it would hit with zero overlap, and returns that particle's index. Throws
// ConfigError if no particle lies in its path. `gap` adds a clearance [m].
// Mass of a solid sphere, rho 4/3 pi r^3 [kg].
double solidSphereMass(double rho, double radius);

Index placeTouching(Scene& scene, Index tool, const Vec3& direction, double gap = 0);

} // namespace spall
