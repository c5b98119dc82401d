#pragma once
// Placing a tool body (indenter, projectile) on the surface (docs/model.md §8-9).
#include "core/Scene.hpp"

namespace spall {

// Moves body `tool` along `direction` (unit, pointing into the sample) so that it touches the
// first particle it would hit with zero overlap, and returns that particle's index. Throws
// ConfigError if no particle lies in its path. `gap` adds a clearance [m].
Index placeTouching(Scene& scene, Index tool, const Vec3& direction, double gap = 0);

} // namespace spall
