#pragma once
// Spall (fragment) detection, docs/model.md §3 and §7 (thesis 4.1.4, Fig. 4.5): particles connected
// through intact bonds form components; a component holding a fixed body (blocked == kBlockAll,
// the side layers of docs/model.md §7) is anchored, every other one has separated from the sample.
// The definition is topological: a fragment counts as detached from the moment its last bond to the
// anchored assembly breaks, even while contacts still press it against the crater.
//
// The spall_detector engine runs findFragments every `interval` steps into fragments.csv and at
// the end of the run into the summary.
#include "core/Config.hpp"
#include "core/CsvSeries.hpp"
#include "core/PeriodicRecorder.hpp"
#include <optional>
#include <vector>

namespace spall {

struct Fragment {
  Index label = -1;             // smallest body index in the component (independent of bond order)
  std::size_t size = 0;         // particle count
  double mass = 0;              // [kg]
  Vec3 centre = Vec3::Zero();   // centre of mass [m]
  Vec3 velocity = Vec3::Zero(); // mass-weighted mean velocity = velocity of the centre of mass
};

struct FragmentReport {
  std::vector<Fragment> fragments; // detached components of >= minSize particles, largest first
  std::size_t freeParticles = 0;   // detached single particles
  std::size_t smallClusters = 0;   // detached components of 2 .. minSize-1 particles
  std::size_t smallClusterParticles = 0;
  std::size_t detachedParticles = 0; // particles in all detached components
  std::size_t components = 0;        // all components, anchored ones included
  std::size_t minSize = 2;
};

// Components of the sample's particles (the bodies of `groups`, indexed by GroupId; empty: of
// every group that is not a tool group) over intact bonds. Union-find with path halving; every
// root is the smallest index of its component, so labels and the report are the same whatever
// the bond order. Ties in size are ordered by label.
FragmentReport findFragments(const Scene& s, std::size_t minSize = 2,
                             const std::vector<std::uint8_t>& groups = {});

inline void write(StateWriter& w, const Fragment& f) {
  w.put(f.label, f.size, f.mass, f.centre, f.velocity);
}
inline void read(StateReader& r, Fragment& f) {
  r.get(f.label, f.size, f.mass, f.centre, f.velocity);
}
inline void write(StateWriter& w, const FragmentReport& f) {
  w.put(f.fragments, f.freeParticles, f.smallClusters, f.smallClusterParticles, f.detachedParticles,
        f.components, f.minSize);
}
inline void read(StateReader& r, FragmentReport& f) {
  r.get(f.fragments, f.freeParticles, f.smallClusters, f.smallClusterParticles, f.detachedParticles,
        f.components, f.minSize);
}

class SpallDetector : public PeriodicRecorder {
public:
  explicit SpallDetector(Params& p);
  void reportSummary(const Scene& s, std::map<std::string, std::string>& out) const override;
  std::string report(const Scene& s) const override;
  const FragmentReport& last() const { return last_; }
  SPALL_ENGINE_STATE(csv_, last_, lastStep_, firstDetachment_)

private:
  void open(Scene& s) override;
  void record(const Scene& s) override; // a detection
  void close(Scene&) override { csv_.close(); }
  std::size_t minSize_;
  std::vector<std::uint8_t> groups_; // by GroupId
  CsvSeries csv_;
  FragmentReport last_;
  std::optional<double> firstDetachment_; // time of the first detection of a detached particle [s]
};

} // namespace spall
