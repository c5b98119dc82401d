#include "engines/BoundaryConditions.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include <algorithm>

namespace spall {

BoundaryConditions::BoundaryConditions(Params& p)
    : depthFactor_(p.real("depth", 1.0, Range::nonNegative(),
                          "layer depth below the outermost centres, in particle radii [-]")),
      groups_(p.groupSet("groups", "particle",
                         "body groups of the sample: their box sets the faces, their outer layer "
                         "is fixed")) {
  for (const auto& n : p.words("fix", "sides bottom",
                               "faces whose outer layer is fixed: xmin xmax ymin ymax zmin zmax, "
                               "sides (= x and y faces), bottom (= zmin), top (= zmax), none")) {
    if (n == "sides")
      faces_.insert(faces_.end(), {"xmin", "xmax", "ymin", "ymax"});
    else if (n == "bottom")
      faces_.push_back("zmin");
    else if (n == "top")
      faces_.push_back("zmax");
    else if (n == "xmin" || n == "xmax" || n == "ymin" || n == "ymax" || n == "zmin" || n == "zmax")
      faces_.push_back(n);
    else if (n != "none")
      p.fail("fix",
             "unknown face '" + n + "' (use xmin xmax ymin ymax zmin zmax sides bottom top none)");
  }
}

void BoundaryConditions::setup(Scene& s) {
  Bodies& b = s.bodies;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  double rmax = 0;
  for (std::size_t k = 0; k < b.size(); ++k)
    if (groups_[b.group[k]])
      lo = lo.cwiseMin(b.x[k]), hi = hi.cwiseMax(b.x[k]), rmax = std::max(rmax, b.r[k]);
  if (!faces_.empty()) b.requireAny(groups_, label() + ".groups", "no face can be fixed");
  const double depth = depthFactor_ * rmax;
  fixed_ = 0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (!groups_[b.group[k]]) continue;
    bool fix = false;
    for (const auto& f : faces_) {
      const int axis = f[0] - 'x';
      fix |= f.substr(1) == "min" ? b.x[k][axis] <= lo[axis] + depth
                                  : b.x[k][axis] >= hi[axis] - depth;
    }
    if (fix) b.blocked[k] = kBlockAll, b.v[k].setZero(), ++fixed_;
  }
}

void BoundaryConditions::reportSummary(const Scene&,
                                       std::map<std::string, std::string>& out) const {
  out["fixed_particles"] = std::to_string(fixed_);
}

SPALL_REGISTER_ENGINE(BoundaryConditions, "boundary_conditions",
                      "fix the outer particle layer of chosen faces (docs/model.md §7)");

} // namespace spall
