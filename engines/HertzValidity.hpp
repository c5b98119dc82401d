#pragma once
// Validity monitor of the Hertz law, docs/model.md §4 (thesis 4.2.1, conditions 1-2: the contact
// must be small against the radii). Tracks the overlap d = r_i + r_j - |x_j - x_i| relative to the
// reduced radius R* = r_i r_j / (r_i + r_j), per contact class, at committed states only (once per
// step, never inside the integrator's stages), so it costs one pass over the candidate pairs.
// Past d / R* = 0.1 a result is not a coating property: the run ends with a warning.
#include "core/Types.hpp"
#include <array>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace spall {

class Scene;

// particle_particle: two microstructure particles; tool_particle: a pair with an indenter or a
// projectile in it.
enum class ContactClass { ParticleParticle = 0, ToolParticle = 1 };
constexpr std::size_t kContactClasses = 2;
const char* contactClassName(ContactClass c);

struct OverlapPeak {
  double ratio = 0; // d / R* [-]
  double overlap = 0, rStar = 0;
  std::int64_t step = -1;
  double time = 0;
  std::int64_t idI = -1, idJ = -1; // body ids
  Vec3 where = Vec3::Zero();       // contact point: middle of the overlap on the centre line
};

class HertzValidity {
public:
  static constexpr double kLimit =
      0.1; // d / R* beyond which Hertz is not trusted (docs/model.md §4)

  // The current largest d / R* per class, and the run's peaks, at the scene's committed state;
  // the current values are published as Scene::overlapMonitor.
  void observe(Scene& s);
  double current(ContactClass c) const { return current_[static_cast<std::size_t>(c)]; }
  const OverlapPeak& peak(ContactClass c) const { return peak_[static_cast<std::size_t>(c)]; }
  // The largest current d / R* of each body over its contacts (0 without overlap).
  static std::vector<double> perBody(const Scene& s);
  // summary.json entry "hertz_validity".
  std::string summary() const;
  // One line if the run went past kLimit in any class, else nullopt.
  std::optional<std::string> warning() const;

  // Checkpoint (core/StateIO.hpp).
  template <class W> friend void write(W& w, const HertzValidity& v) {
    w.put(v.current_);
    for (const auto& p : v.peak_)
      w.put(p.ratio, p.overlap, p.rStar, p.step, p.time, p.idI, p.idJ, p.where);
  }
  template <class R> friend void read(R& r, HertzValidity& v) {
    r.get(v.current_);
    for (auto& p : v.peak_)
      r.get(p.ratio, p.overlap, p.rStar, p.step, p.time, p.idI, p.idJ, p.where);
    v.toolPairsOf_ = {-1, 0};
  }

private:
  std::array<double, kContactClasses> current_{};
  std::array<OverlapPeak, kContactClasses> peak_{};
  // The candidate pairs with a tool in them, of the contact list (Contacts::rebuilds, size).
  std::vector<std::size_t> toolPairs_;
  std::pair<std::int64_t, std::size_t> toolPairsOf_{-1, 0};
  double radius_ = 0; // of every body that is not a tool (0: they differ), found with toolPairs_
};

} // namespace spall
