#pragma once
// Impact recorder (docs/model.md §8, thesis 4.1.5, 4.4): follows the single body of group
// "projectile" and writes impact.csv every `interval` steps (time, position, velocity, contact
// force on the projectile, penetration, broken bonds, kinetic energy of the particles and
// of the projectile, and the Hertz validity monitor's current largest overlap / R* of tool and of
// particle-particle contacts, docs/model.md §4). Peaks (contact force, penetration) are tracked
// every step, so they do not depend on the interval. The surface normal is +z: the sample's top
// face is its zmax face.
//
// Definitions (also in summary.json):
//   surface      z_s = highest particle top (z + r) at setup: the initial top surface.
//   touch level  z_t = height of the projectile's lowest point where its initial trajectory
//                first touches a particle with zero overlap. On a discrete surface z_t < z_s (the
//                sphere sits in the hollows between particle tops), so depth is taken from z_t.
//                A projectile at rest or on a path that misses every particle gets z_t = z_s.
//   penetration  z_t - (z_p - R_p): depth of the projectile's lowest point below z_t (negative
//                while it is above); its maximum over the run is the dynamic crater depth.
//   crater depth largest downward displacement z0 - z at the end of the run of the initial top
//                layer particles (centre above z_s - 2r) whose initial centre lies within R_p,
//                horizontally, of the impact point: the projectile centre's (x, y) at first
//                contact. It is the permanent depression (plus any elastic part still present).
//   outcome      "rebound" if the projectile moves away from the surface (v_z > 0) at the end,
//                "perforated" if it is entirely below the sample's initial bottom, else
//                "residual" (still moving in, or at rest); the final velocity is reported as is.
#include "core/Config.hpp"
#include "core/CsvSeries.hpp"
#include "core/PeriodicRecorder.hpp"
#include <optional>

namespace spall {

struct ImpactResult {
  Vec3 initialVelocity = Vec3::Zero(), finalVelocity = Vec3::Zero(); // [m/s]
  std::string outcome;                               // rebound, perforated, residual
  double maxPenetration = 0, maxPenetrationTime = 0; // [m], [s]
  std::optional<double> craterDepth; // [m]; nullopt if no surface particle under the impact
  double craterMeanDepth = 0;        // mean over the same particles [m]
  std::size_t craterParticles = 0;
  double maxForce = 0, maxForceTime = 0; // |F| [N], [s]
  std::optional<double> contactStart;    // first step with a contact force [s]
  double contactEnd = 0;                 // last step with a contact force [s]
  bool inContactAtEnd = false;
  std::size_t brokenBonds = 0;
};

class ImpactRecorder : public PeriodicRecorder {
public:
  explicit ImpactRecorder(Params& p);
  void step(Scene& s) override;
  void reportSummary(const Scene& s, std::map<std::string, std::string>& out) const override;
  bool readsContactForces() const override { return true; }
  std::string progress(const Scene& s) const override;
  std::string report(const Scene& s) const override;
  const ImpactResult& result() const { return res_; } // complete after finish
  Index projectile() const { return projectile_; }
  double touch() const { return touch_; }
  // What track() and record() change; the rest of res_ is filled by finish().
  SPALL_ENGINE_STATE(res_.maxPenetration, res_.maxPenetrationTime, res_.maxForce, res_.maxForceTime,
                     res_.contactStart, res_.contactEnd, res_.inContactAtEnd, impactPoint_,
                     lastForce_, lastStep_, csv_)

private:
  void open(Scene& s) override;
  void record(const Scene& s) override; // a row of impact.csv
  void close(Scene& s) override;        // and the results
  void track(const Scene& s);           // every step: peaks and contact times
  double touchLevel(const Scene& s) const;
  double penetration(const Scene& s) const;
  bool isSample(const Scene& s, std::size_t k) const;
  GroupId projectileGroup_;
  std::vector<std::uint8_t> sample_; // by GroupId
  CsvSeries csv_;
  Index projectile_ = -1;
  double surface_ = 0, bottom_ = 0; // initial top and bottom of the particles [m]
  double touch_ = 0;                // touch level z_t [m]
  Vec3 impactPoint_ = Vec3::Zero();
  Vec3 lastForce_ = Vec3::Zero();
  ImpactResult res_;
};

} // namespace spall
