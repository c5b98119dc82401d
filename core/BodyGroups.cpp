#include "core/BodyGroups.hpp"
#include "core/Error.hpp"
#include <algorithm>
#include <limits>

namespace spall {

BodyGroups::BodyGroups() : BodyGroups({"particle"}, {"indenter", "projectile"}) {}

BodyGroups::BodyGroups(const std::vector<std::string>& particles,
                       const std::vector<std::string>& tools) {
  for (const auto* list : {&particles, &tools})
    for (const auto& n : *list) {
      if (n.empty() || n == "all" || n.find_first_of(" \t,;#") != std::string::npos)
        throw ConfigError("'" + n + "' is not a body group name (one word, not 'all')");
      if (find(n)) throw ConfigError("body group '" + n + "' is declared twice");
      if (names_.size() > std::numeric_limits<GroupId>::max())
        throw ConfigError("more than 256 body groups");
      names_.push_back(n);
      tool_.push_back(list == &tools);
    }
}

std::optional<GroupId> BodyGroups::find(const std::string& name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) return std::nullopt;
  return static_cast<GroupId>(it - names_.begin());
}

std::string BodyGroups::unknown(const std::string& name) const {
  std::string known;
  for (const auto& n : names_) known += (known.empty() ? "" : ", ") + n;
  return "unknown body group '" + name + "' (declared: " + known + "; declare more in [groups])";
}

} // namespace spall
