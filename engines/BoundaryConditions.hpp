#pragma once
// Fixes the outer layer of chosen faces of the particle assembly (the bodies of `groups`,
// docs/model.md §7): every particle
// whose centre lies within `depth` of the extreme particle centre along a face's axis gets all
// degrees of freedom blocked and zero velocity. Runs once at setup.
#include "core/Config.hpp"
#include "core/Engine.hpp"
#include <string>
#include <vector>

namespace spall {

class BoundaryConditions : public Engine {
public:
  explicit BoundaryConditions(Params& p);
  Stage stage() const override { return Stage::BeforeForce; }
  void setup(Scene& s) override;
  void reportSummary(const Scene&, std::map<std::string, std::string>& out) const override;
  std::size_t fixedCount() const { return fixed_; }

private:
  std::vector<std::string> faces_;   // xmin xmax ymin ymax zmin zmax
  double depthFactor_;               // layer depth as a fraction of the particle radius
  std::vector<std::uint8_t> groups_; // by GroupId: the sample's
  std::size_t fixed_ = 0;
};

} // namespace spall
