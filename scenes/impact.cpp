// spall-impact: the impact scene (docs/model.md §7-8, thesis 4.1.2, 4.1.5, 4.4). A steel sphere
// hits a porous bonded YSZ block (scenes/impact.ini, presets scenes/presets/impact_*.ini). The
// projectile is derived from [impact] (speed, angle, radius = auto) into [sphere.projectile]; the
// run writes impact.csv, fragments.csv, ruptures.csv, energy.csv, vtk/ and summary.json into
// run.output.
#include "ImpactBase.hpp"
#include "ImpactDefault.hpp"
#include "ImpactSmoke.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include "core/Microstructure.hpp"
#include "core/Scene.hpp"
#include "engines/ImpactRecorder.hpp"
#include "engines/SpallDetector.hpp"
#include "scenes/CommandLine.hpp"
#include <cmath>
#include <cstdio>
#include <numbers>

using namespace spall;

namespace {

const char* kUsage =
    "spall-impact [scene.ini] [--preset default|smoke] [--set section.key=value]...\n"
    "A steel sphere (docs/model.md §8: 100 m/s, 90 deg, radius scaled to the box) hits a porous\n"
    "bonded YSZ block whose side faces are fixed (docs/model.md §7); writes impact.csv, "
    "fragments.csv,\n"
    "ruptures.csv, energy.csv, vtk/ and summary.json (crater depth, broken bonds, rebound or\n"
    "residual velocity, fragments) into run.output. The projectile comes from [impact] (speed,\n"
    "angle, radius, gap, material); [sphere.projectile] is written by this program.";

std::string vecText(const Vec3& v) {
  return json::number(v.x()) + " " + json::number(v.y()) + " " + json::number(v.z());
}

struct ProjectileSetup {
  std::string summary; // JSON object for summary.json
  std::string note;    // one line for the human summary
};

// Reads [impact] and writes the [sphere.projectile] section it implies.
ProjectileSetup deriveProjectile(Config& cfg) {
  if (cfg.hasSection("sphere.projectile"))
    throw ConfigError(
        "[sphere.projectile] is derived from [impact] by spall-impact; set impact.speed, "
        "impact.angle, impact.radius, impact.gap or impact.material instead");
  if (!cfg.hasSection("lattice"))
    throw ConfigError("spall-impact needs a [lattice] sample (the box sets the projectile's "
                      "radius and aim)");
  Params p(cfg, "impact");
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
  const auto material =
      p.integer("material", 1, Range::nonNegative(), "material id of the projectile");
  // The same keys and defaults that buildBodies reads for the lattice.
  const LatticeSpec d;
  const Vec3 origin = cfg.vec3("lattice.origin", d.origin, "lower corner of the box [m]");
  const Vec3 size = cfg.vec3("lattice.size", d.size, "box Lx Ly Lz [m]");

  // docs/model.md §8, thesis 4.1.2: box side >= 3 projectile diameters, thickness 2-3 diameters.
  const double side = std::min(size.x(), size.y()), thick = size.z();
  const double radius = given.value_or(std::min(side / 3, thick / 2) / 2);
  const double sideRatio = side / (2 * radius), thickRatio = thick / (2 * radius);
  const bool boxRule =
      sideRatio >= 3 * (1 - 1e-9) && thickRatio >= 2 * (1 - 1e-9) && thickRatio <= 3 * (1 + 1e-9);

  // Unit velocity direction in the x-z plane, from the angle to the normal so that head-on is
  // exactly (0, 0, -1).
  const double fromNormal = (90 - angleDeg) * std::numbers::pi / 180;
  const Vec3 dir(std::sin(fromNormal), 0, -std::cos(fromNormal));
  // Aim: the line along dir through the point one radius above the centre of the top face, so
  // the first contact is at the top face's centre; `touch` slides the sphere along it onto the
  // first particle in its path (zero overlap, then `gap` back).
  const Vec3 aim = origin + Vec3(size.x() / 2, size.y() / 2, size.z() + radius);
  const std::string from = "spall-impact [impact]";
  const std::string sec = "sphere.projectile.";
  cfg.setValue(sec + "group", "projectile", from);
  cfg.setValue(sec + "material", std::to_string(material), from);
  cfg.setValue(sec + "radius", json::number(radius), from);
  cfg.setValue(sec + "position", vecText(aim), from);
  cfg.setValue(sec + "velocity", vecText(speed * dir), from);
  cfg.setValue(sec + "touch", "true", from);
  cfg.setValue(sec + "direction", vecText(dir), from);
  cfg.setValue(sec + "gap", json::number(gap), from);

  char note[160];
  std::snprintf(note, sizeof note,
                "%s radius %.4g nm: box side %.3g and thickness %.3g diameters%s",
                given ? "given" : "auto-scaled", radius * 1e9, sideRatio, thickRatio,
                boxRule ? "" : " (outside the thesis's side >= 3, thickness 2-3)");
  ProjectileSetup out;
  out.note = note;
  out.summary = json::object(
      {{"radius_m", json::number(radius)},
       {"radius_source",
        json::quote(given ? "given (impact.radius)"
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

// The scene's results at the top level of summary.json (details in "impact" and "spall").
std::map<std::string, std::string> headline(const Scene& scene, const ProjectileSetup& setup,
                                            const ImpactRecorder* rec, const SpallDetector* det) {
  std::map<std::string, std::string> out{{"projectile", setup.summary},
                                         {"broken_bonds", std::to_string(scene.ruptures.size())}};
  if (rec) {
    const ImpactResult& r = rec->result();
    const Vec3& v = r.finalVelocity;
    out["crater_depth_m"] = r.craterDepth ? json::number(*r.craterDepth) : "null";
    out["penetration_max_m"] = json::number(r.maxPenetration);
    out["outcome"] = json::quote(r.outcome);
    out["final_velocity_m_s"] =
        json::array({json::number(v.x()), json::number(v.y()), json::number(v.z())});
  }
  if (det) {
    std::vector<std::string> sizes;
    for (const Fragment& f : det->last().fragments) sizes.push_back(std::to_string(f.size));
    out["fragment_sizes"] = json::array(sizes);
    out["free_particles"] = std::to_string(det->last().freeParticles);
  }
  return out;
}

void printSummary(const Scene& scene, const ProjectileSetup& setup, const ImpactRecorder* rec,
                  const SpallDetector* det) {
  std::printf("  projectile: %s\n", setup.note.c_str());
  if (rec) {
    const ImpactResult& r = rec->result();
    const Index p = rec->projectile();
    std::printf("  projectile: m = %.4g kg, v0 = (%.4g, %.4g, %.4g) m/s\n", scene.bodies.m[p],
                r.initialVelocity.x(), r.initialVelocity.y(), r.initialVelocity.z());
    std::printf("  max contact force %.4g mN at %.4g ns; max penetration %.4g nm at %.4g ns\n",
                r.maxForce * 1e3, r.maxForceTime * 1e9, r.maxPenetration * 1e9,
                r.maxPenetrationTime * 1e9);
    if (r.craterDepth)
      std::printf("  crater depth %.4g nm (mean %.4g nm over %zu surface particles)\n",
                  *r.craterDepth * 1e9, r.craterMeanDepth * 1e9, r.craterParticles);
    else
      std::printf("  crater depth: no surface particle under the impact point\n");
    std::printf("  outcome %s: final velocity (%.4g, %.4g, %.4g) m/s%s; broken bonds %zu\n",
                r.outcome.c_str(), r.finalVelocity.x(), r.finalVelocity.y(), r.finalVelocity.z(),
                r.inContactAtEnd ? " (still in contact: run longer for the final velocity)" : "",
                r.brokenBonds);
  }
  if (det) {
    const FragmentReport& f = det->last();
    std::string sizes;
    for (std::size_t k = 0; k < f.fragments.size() && k < 10; ++k)
      sizes += (k ? ", " : " (particles: ") + std::to_string(f.fragments[k].size);
    if (!f.fragments.empty()) sizes += f.fragments.size() > 10 ? ", ...)" : ")";
    std::printf("  fragments %zu%s; free particles %zu; small clusters %zu\n", f.fragments.size(),
                sizes.c_str(), f.freeParticles, f.smallClusters);
  }
}

int run(int argc, char** argv) {
  const std::map<std::string, std::string> presets{{"default", kImpactDefault},
                                                   {"smoke", kImpactSmoke}};
  auto cl = parseCommandLine(argc, argv, kUsage, kImpactBase, presets);
  if (cl.stop) return 0;
  Config& cfg = cl.config;
  const ProjectileSetup projectile = deriveProjectile(cfg);

  Runner runner(cfg, cl.options);
  Scene& scene = runner.scene();
  const auto* rec = scene.find<ImpactRecorder>();
  runner.progressExtra = [rec](const Scene& s) {
    if (!rec) return std::string();
    const Index p = rec->projectile();
    char buf[96];
    std::snprintf(buf, sizeof buf, "pen %.4g nm  vz %.4g m/s ",
                  (rec->touch() - (s.bodies.x[p].z() - s.bodies.r[p])) * 1e9, s.bodies.v[p].z());
    return std::string(buf);
  };
  runner.execute();
  runner.writeSummary(headline(scene, projectile, rec, scene.find<SpallDetector>()));

  std::printf("spall-impact: %lld steps (%.4g ns), %zu bodies, wall %.1f s (%s)\n",
              static_cast<long long>(scene.stepIndex), scene.time * 1e9, scene.bodies.size(),
              runner.wallSeconds(),
              scene.stopRequested() ? scene.stopReason().c_str() : "completed");
  printSummary(scene, projectile, rec, scene.find<SpallDetector>());
  std::printf("  results in %s\n", runner.outputDir().c_str());
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  return guardedMain("spall-impact", [&] { return run(argc, argv); });
}
