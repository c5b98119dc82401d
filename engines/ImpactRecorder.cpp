#include "engines/ImpactRecorder.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace spall {

ImpactRecorder::ImpactRecorder(Params& p)
    : PeriodicRecorder(p, 100, "rows of impact.csv (peaks are tracked every step)"),
      projectileGroup_(
          p.group("projectile", "projectile", "body group of the projectile (one body)")),
      sample_(
          p.sampleGroupSet("groups", "particle",
                           "body groups of the sample (its surface, kinetic energy and crater)")) {}

bool ImpactRecorder::isSample(const Scene& s, std::size_t k) const {
  return sample_[s.bodies.group[k]] != 0;
}

void ImpactRecorder::open(Scene& s) {
  s.bodies.requireAny(sample_, label() + ".groups", "the sample has no surface or crater");
  // The contact force and the validity monitor come from the scene.
  if (!s.overlapMonitor.published)
    throw ConfigError(label() + " records the contact validity monitor (overlap / R*): add a "
                                "contact law that publishes it (hertz_law) to engines.list");
  const Bodies& b = s.bodies;
  projectile_ = b.unique(projectileGroup_, label());
  surface_ = -std::numeric_limits<double>::infinity();
  bottom_ = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (!isSample(s, k)) continue;
    surface_ = std::max(surface_, b.x[k].z() + b.r[k]);
    bottom_ = std::min(bottom_, b.x[k].z() - b.r[k]);
  }
  if (!std::isfinite(surface_)) throw ConfigError(label() + ": the scene has no particles");
  touch_ = touchLevel(s);
  impactPoint_ = b.x[projectile_];
  res_.initialVelocity = b.v[projectile_];
  res_.maxPenetration = penetration(s);
  csv_.open(s.outputDir + "/impact.csv",
            {"step", "time", "x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz", "penetration",
             "broken_bonds", "kinetic_particles", "kinetic_projectile", "overlap_over_r_star_tool",
             "overlap_over_r_star_particle"});
  track(s);
}

// The projectile sits in the hollows of a discrete surface, so its lowest point at first touch
// lies below the highest particle top; depth is measured from that touch level instead. Same
// sweep as placeTouching: contact with particle k at travel t where |c + t d - x_k| = R + r_k.
double ImpactRecorder::touchLevel(const Scene& s) const {
  const Bodies& b = s.bodies;
  const Vec3 c = b.x[projectile_], v = b.v[projectile_];
  const double rp = b.r[projectile_];
  if (v.squaredNorm() == 0) return surface_;
  const Vec3 d = v.normalized();
  double first = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (!isSample(s, k)) continue;
    const Vec3 w = b.x[k] - c;
    const double along = w.dot(d), reach = rp + b.r[k];
    const double perp2 = w.squaredNorm() - along * along;
    if (perp2 >= reach * reach) continue;
    const double half = std::sqrt(reach * reach - perp2);
    if (along + half > 0) first = std::min(first, along - half); // not entirely behind
  }
  return std::isfinite(first) ? c.z() + std::max(first, 0.0) * d.z() - rp : surface_;
}

double ImpactRecorder::penetration(const Scene& s) const {
  return touch_ - (s.bodies.x[projectile_].z() - s.bodies.r[projectile_]);
}

void ImpactRecorder::track(const Scene& s) {
  lastForce_ = s.contactForceOn(projectile_);
  const double f = lastForce_.norm();
  res_.inContactAtEnd = f > 0;
  if (f > 0) {
    if (!res_.contactStart) res_.contactStart = s.time, impactPoint_ = s.bodies.x[projectile_];
    res_.contactEnd = s.time;
  }
  if (f > res_.maxForce) res_.maxForce = f, res_.maxForceTime = s.time;
  const double depth = penetration(s);
  if (depth > res_.maxPenetration) res_.maxPenetration = depth, res_.maxPenetrationTime = s.time;
}

void ImpactRecorder::record(const Scene& s) {
  const Bodies& b = s.bodies;
  double keParticles = 0; // serial, fixed order: thread-count independent
  for (std::size_t k = 0; k < b.size(); ++k)
    if (isSample(s, k)) keParticles += 0.5 * b.m[k] * b.v[k].squaredNorm();
  const Vec3 &x = b.x[projectile_], &v = b.v[projectile_];
  csv_.row({static_cast<double>(s.stepIndex), s.time, x.x(), x.y(), x.z(), v.x(), v.y(), v.z(),
            lastForce_.x(), lastForce_.y(), lastForce_.z(), penetration(s),
            static_cast<double>(s.ruptures.size()), keParticles,
            0.5 * b.m[projectile_] * v.squaredNorm(), s.overlapMonitor.tool,
            s.overlapMonitor.particle});
}

void ImpactRecorder::step(Scene& s) {
  track(s);
  PeriodicRecorder::step(s);
}

void ImpactRecorder::close(Scene& s) {
  csv_.close();
  const Bodies& b = s.bodies;
  const double rp = b.r[projectile_];
  res_.finalVelocity = b.v[projectile_];
  res_.outcome = res_.finalVelocity.z() > 0            ? "rebound"
                 : b.x[projectile_].z() + rp < bottom_ ? "perforated"
                                                       : "residual";
  res_.brokenBonds = s.ruptures.size();
  double deepest = -std::numeric_limits<double>::infinity(), sum = 0;
  res_.craterParticles = 0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (!isSample(s, k) || b.x0[k].z() <= surface_ - 2 * b.r[k]) continue;
    if ((b.x0[k] - impactPoint_).head<2>().norm() > rp) continue;
    const double down = b.x0[k].z() - b.x[k].z();
    deepest = std::max(deepest, down);
    sum += down;
    ++res_.craterParticles;
  }
  if (res_.craterParticles > 0) {
    res_.craterDepth = deepest;
    res_.craterMeanDepth = sum / static_cast<double>(res_.craterParticles);
  }
}

void ImpactRecorder::reportSummary(const Scene& s, std::map<std::string, std::string>& out) const {
  auto vec = [](const Vec3& v) {
    return json::array({json::number(v.x()), json::number(v.y()), json::number(v.z())});
  };
  auto opt = [](const std::optional<double>& x) { return x ? json::number(*x) : "null"; };
  const double m = s.bodies.m[projectile_];
  const double vz0 = res_.initialVelocity.z();
  // The scene's headline results at the top level; the details under "impact".
  out["crater_depth_m"] = opt(res_.craterDepth);
  out["penetration_max_m"] = json::number(res_.maxPenetration);
  out["outcome"] = json::quote(res_.outcome);
  out["final_velocity_m_s"] = vec(res_.finalVelocity);
  out["impact"] = json::object(
      {{"definitions",
        json::object(
            {{"surface", json::quote("highest particle top z + r at the start")},
             {"touch", json::quote("level of the projectile's lowest point where its initial "
                                   "trajectory first touches a particle (zero overlap)")},
             {"penetration", json::quote("depth of the projectile's lowest point below the "
                                         "touch level; maximum over the run")},
             {"crater_depth", json::quote("largest downward displacement at the end of the initial "
                                          "top-layer particles within one projectile radius "
                                          "(horizontally) of the first-contact point")},
             {"outcome", json::quote("rebound: moving away (vz > 0) at the end; perforated: "
                                     "below the sample; residual: otherwise")}})},
       {"surface_z_m", json::number(surface_)},
       {"touch_z_m", json::number(touch_)},
       {"impact_point_m", vec(impactPoint_)},
       {"penetration_max_m", json::number(res_.maxPenetration)},
       {"penetration_max_time_s", json::number(res_.maxPenetrationTime)},
       {"crater_depth_m", opt(res_.craterDepth)},
       {"crater_depth_mean_m",
        res_.craterParticles ? json::number(res_.craterMeanDepth) : std::string("null")},
       {"crater_particles", std::to_string(res_.craterParticles)},
       {"max_contact_force_N", json::number(res_.maxForce)},
       {"max_contact_force_time_s", json::number(res_.maxForceTime)},
       {"contact_start_s", opt(res_.contactStart)},
       {"contact_end_s", res_.contactStart ? json::number(res_.contactEnd) : std::string("null")},
       {"in_contact_at_end", res_.inContactAtEnd ? "true" : "false"},
       {"initial_velocity_m_s", vec(res_.initialVelocity)},
       {"final_velocity_m_s", vec(res_.finalVelocity)},
       {"final_speed_m_s", json::number(res_.finalVelocity.norm())},
       {"outcome", json::quote(res_.outcome)},
       // Normal coefficient of restitution: > 0 for a rebound.
       {"normal_restitution",
        vz0 != 0 ? json::number(-res_.finalVelocity.z() / vz0) : std::string("null")},
       {"projectile_kinetic_initial_J", json::number(0.5 * m * res_.initialVelocity.squaredNorm())},
       {"projectile_kinetic_final_J", json::number(0.5 * m * res_.finalVelocity.squaredNorm())},
       {"broken_bonds", std::to_string(res_.brokenBonds)}});
}

std::string ImpactRecorder::progress(const Scene& s) const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "pen %.4g nm  vz %.4g m/s ", penetration(s) * 1e9,
                s.bodies.v[projectile_].z());
  return buf;
}

std::string ImpactRecorder::report(const Scene& s) const {
  const ImpactResult& r = res_;
  char buf[1024];
  int n = std::snprintf(buf, sizeof buf,
                        "  projectile: m = %.4g kg, v0 = (%.4g, %.4g, %.4g) m/s\n"
                        "  max contact force %.4g mN at %.4g ns; max penetration %.4g nm at "
                        "%.4g ns\n",
                        s.bodies.m[projectile_], r.initialVelocity.x(), r.initialVelocity.y(),
                        r.initialVelocity.z(), r.maxForce * 1e3, r.maxForceTime * 1e9,
                        r.maxPenetration * 1e9, r.maxPenetrationTime * 1e9);
  if (r.craterDepth)
    n += std::snprintf(buf + n, sizeof buf - n,
                       "  crater depth %.4g nm (mean %.4g nm over %zu surface particles)\n",
                       *r.craterDepth * 1e9, r.craterMeanDepth * 1e9, r.craterParticles);
  else
    n += std::snprintf(buf + n, sizeof buf - n,
                       "  crater depth: no surface particle under the impact point\n");
  std::snprintf(buf + n, sizeof buf - n,
                "  outcome %s: final velocity (%.4g, %.4g, %.4g) m/s%s; broken bonds %zu\n",
                r.outcome.c_str(), r.finalVelocity.x(), r.finalVelocity.y(), r.finalVelocity.z(),
                r.inContactAtEnd ? " (still in contact: run longer for the final velocity)" : "",
                r.brokenBonds);
  return buf;
}

SPALL_REGISTER_ENGINE(ImpactRecorder, "impact_recorder",
                      "projectile trajectory, contact force and crater (impact.csv)");

} // namespace spall
