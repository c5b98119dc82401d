#pragma once
// Contact candidate search: a sparse (hashed) cell list with a Verlet skin, rebuilt only when some
// body moved more than half the skin since the last build. Large bodies (indenter, projectile: any
// body not in group "particle") are tested against every body through their own bounding sphere
// instead of inflating the cell size. The cell grid lives only during a rebuild (about 40 B per
// particle): between rebuilds nothing reads it.
#include "core/Config.hpp"
#include "core/Engine.hpp"
#include "core/StateIO.hpp"

namespace spall {

class Collider : public Engine {
public:
  explicit Collider(Params& p);
  Stage stage() const override { return Stage::BeforeForce; }
  void setup(Scene& s) override { rebuild(s); }
  void step(Scene& s) override;
  void reportSummary(const Scene& s, std::map<std::string, std::string>& out) const override;
  void rebuild(Scene& s);
  double skin() const { return skin_; }
  // The grid of the last rebuild: occupied cells and hash table slots.
  std::size_t occupiedCells() const { return occupiedCells_; }
  std::size_t tableSlots() const { return tableSlots_; }
  SPALL_ENGINE_STATE(skin_, xAtBuild_, occupiedCells_, tableSlots_) // contacts are scene data

private:
  double skinFactor_; // skin as a fraction of the largest particle radius
  double skin_ = 0;   // [m]
  std::vector<Vec3> xAtBuild_;
  std::size_t occupiedCells_ = 0, tableSlots_ = 0;
};

} // namespace spall
