#pragma once
// Body groups: named tags by which engines select bodies (the damped groups, the indenter, the
// projectile, the sample). A scene file declares them in [groups] as sample particles or tools;
// without it they are particle (sample) and indenter, projectile (tools). Tools are the large
// bodies: the collider tests them against every body instead of binning them, a placement sweeps
// them onto the sample, and contact classes (tool_particle) are told by them.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace spall {

using GroupId = std::uint8_t; // index into the scene's BodyGroups, in declaration order

class BodyGroups {
public:
  BodyGroups(); // particle; indenter, projectile
  // Particle groups first, then tools; ConfigError for an empty or repeated name.
  BodyGroups(const std::vector<std::string>& particles, const std::vector<std::string>& tools);

  std::size_t size() const { return names_.size(); }
  const std::vector<std::string>& names() const { return names_; }
  const std::string& name(GroupId g) const { return names_[g]; }
  bool isTool(GroupId g) const { return tool_[g] != 0; }
  std::optional<GroupId> find(const std::string& name) const;
  // "unknown body group 'x' (declared: particle, indenter, projectile)"
  std::string unknown(const std::string& name) const;
  bool operator==(const BodyGroups&) const = default;

private:
  std::vector<std::string> names_;
  std::vector<std::uint8_t> tool_; // by GroupId
};

} // namespace spall
