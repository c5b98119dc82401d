#include "core/Types.hpp"
#include "core/Error.hpp"

namespace spall {

const char* groupName(BodyGroup g) {
  switch (g) {
  case BodyGroup::Particle:
    return "particle";
  case BodyGroup::Indenter:
    return "indenter";
  case BodyGroup::Projectile:
    return "projectile";
  }
  return "?";
}

BodyGroup groupFromName(const std::string& name) {
  for (auto g : {BodyGroup::Particle, BodyGroup::Indenter, BodyGroup::Projectile})
    if (name == groupName(g)) return g;
  throw ConfigError("unknown body group '" + name + "' (use particle, indenter or projectile)");
}

} // namespace spall
