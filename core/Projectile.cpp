#include "core/Projectile.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include "core/Placement.hpp"
#include <cmath>
#include <cstdio>
#include <numbers>

namespace spall {

Projectile readProjectile(Config& c, const Scene& s, const LatticeSpec& box) {
  Params p(c, "projectile", &s.bodies.groups);
  const double speed =
      p.real("speed", 100, Range::positive(), "impact speed [m/s] (docs/model.md §8)");
  const double angleDeg =
      p.real("angle", 90, Range{0, 90, true, false},
             "impact angle between the trajectory and the surface plane [deg]: 90 is head-on; "
             "below 90 the projectile also moves along +x");
  const auto given = p.realOrAuto("radius", Range::positive(),
                                  "projectile radius [m]; auto: diameter = min(side / 3, "
                                  "thickness / 2) of the [lattice] box (thesis 4.1.2)");
  const double gap = p.real("gap", 1e-9, Range::nonNegative(),
                            "clearance between projectile and surface at the start [m]");
  const auto material = p.integer("material", 1, Range::closed(0, double(s.materials.size()) - 1),
                                  "material id of the projectile");
  const GroupId group = p.group("group", "projectile", "body group of the projectile");

  // docs/model.md §8, thesis 4.1.2: box side >= 3 projectile diameters, thickness 2-3 diameters.
  const double side = std::min(box.size.x(), box.size.y()), thick = box.size.z();
  const double radius = given.value_or(std::min(side / 3, thick / 2) / 2);
  if (radius > side)
    p.fail("radius", "radius " + json::number(radius) +
                         " m is larger than the [lattice] box (side " + json::number(side) + " m)");
  const double sideRatio = side / (2 * radius), thickRatio = thick / (2 * radius);
  const bool boxRule =
      sideRatio >= 3 * (1 - 1e-9) && thickRatio >= 2 * (1 - 1e-9) && thickRatio <= 3 * (1 + 1e-9);

  // Unit velocity direction in the x-z plane, from the angle to the normal so that head-on is
  // exactly (0, 0, -1).
  const double fromNormal = (90 - angleDeg) * std::numbers::pi / 180;
  const Vec3 dir(std::sin(fromNormal), 0, -std::cos(fromNormal));
  // Aim: the line along dir through the point one radius above the centre of the top face, so
  // the first contact is at the top face's centre; the placement slides the sphere along it onto
  // the first particle in its path (zero overlap, then `gap` back).
  Projectile out;
  out.direction = dir;
  out.gap = gap;
  BodySpec& b = out.body;
  b.x = box.origin + Vec3(box.size.x() / 2, box.size.y() / 2, box.size.z() + radius);
  b.v = speed * dir;
  b.radius = radius;
  b.material = static_cast<std::int32_t>(material);
  b.group = group;
  b.mass = solidSphereMass(s.material(b.material).rho, radius);

  char note[160];
  std::snprintf(note, sizeof note,
                "projectile: %s radius %.4g nm: box side %.3g and thickness %.3g diameters%s",
                given ? "given" : "auto-scaled", radius * 1e9, sideRatio, thickRatio,
                boxRule ? "" : " (outside the thesis's side >= 3, thickness 2-3)");
  out.note = note;
  out.summary = json::object(
      {{"radius_m", json::number(radius)},
       {"radius_source",
        json::quote(given ? "given (projectile.radius)"
                          : "auto: scaled to the box, diameter = min(side / 3, thickness / 2); "
                            "the thesis's 1/4 inch cannot share a box with 58 nm particles "
                            "(docs/model.md §8, thesis 4.1.2)")},
       {"box_side_over_diameter", json::number(sideRatio)},
       {"box_thickness_over_diameter", json::number(thickRatio)},
       {"box_rule_met", boxRule ? "true" : "false"},
       {"speed_m_s", json::number(speed)},
       {"angle_deg", json::number(angleDeg)},
       {"angle_definition",
        json::quote("angle between the trajectory and the surface plane, in the x-z plane; "
                    "velocity = speed (cos angle, 0, -sin angle)")},
       {"velocity_m_s", json::array({json::number(speed * dir.x()), json::number(0.0),
                                     json::number(speed * dir.z())})}});
  return out;
}

Index addProjectile(Scene& s, const Projectile& p) {
  const Index k = s.bodies.add(p.body);
  placeTouching(s, k, p.direction, p.gap);
  return k;
}

} // namespace spall
