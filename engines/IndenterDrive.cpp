#include "engines/IndenterDrive.hpp"
#include "core/Error.hpp"
#include "core/Scene.hpp"

namespace spall {

IndenterDrive::IndenterDrive(Params& p)
    : group_(p.group("indenter", "indenter", "body group of the indenter (one body)")) {}

Index IndenterDrive::findIndenter(const Scene& s, const std::string& user) const {
  return s.bodies.unique(group_, user);
}

double IndenterDrive::depth(const Scene& s) const {
  const Index k = indenter();
  return (s.bodies.x[k] - s.bodies.x0[k]).dot(direction());
}

double IndenterDrive::reaction(const Scene& s) const {
  return -s.contactForceOn(indenter()).dot(direction());
}

void IndenterDrive::hold(Scene& s) {
  s.bodies.blocked[indenter()] = kBlockAll;
  s.bodies.v[indenter()].setZero();
}

IndenterDrive& indenterDrive(const Scene& s, const std::string& user) {
  IndenterDrive* drive = nullptr;
  for (const auto& e : s.engines())
    if (auto* d = dynamic_cast<IndenterDrive*>(e.get())) {
      if (drive)
        throw ConfigError(user + ": two engines drive the indenter; list one of indenter_load "
                                 "(force schedule) and indenter_depth (depth schedule)");
      drive = d;
    }
  if (!drive)
    throw ConfigError(user + " needs an engine driving the indenter: add indenter_load (force "
                             "schedule) or indenter_depth (depth schedule) to engines.list");
  return *drive;
}

} // namespace spall
