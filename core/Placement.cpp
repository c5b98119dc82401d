#include "core/Placement.hpp"
#include "core/Error.hpp"
#include <cmath>
#include <limits>
#include <numbers>

namespace spall {

double solidSphereMass(double rho, double r) {
  return rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

Index placeTouching(Scene& scene, Index tool, const Vec3& direction, double gap) {
  Bodies& b = scene.bodies;
  const Vec3 d = direction.normalized();
  // Sweep the tool sphere along d from far behind: contact with particle k happens at travel s
  // where |c + s d - x_k| = R + r_k; the first contact is the smallest such s over all particles.
  const Vec3 c = b.x[tool] - d * 1e3 * b.r[tool];
  double best = std::numeric_limits<double>::infinity();
  Index hit = -1;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (static_cast<Index>(k) == tool || b.isTool(static_cast<Index>(k))) continue;
    const Vec3 w = b.x[k] - c;
    const double along = w.dot(d), reach = b.r[tool] + b.r[k];
    const double perp2 = w.squaredNorm() - along * along;
    if (perp2 >= reach * reach) continue;
    const double s = along - std::sqrt(reach * reach - perp2);
    if (s < best) best = s, hit = static_cast<Index>(k);
  }
  if (hit < 0) throw ConfigError("no particle lies in the path of the tool body to place it on");
  b.x[tool] = c + d * (best - gap);
  b.x0[tool] = b.x[tool];
  return hit;
}

} // namespace spall
