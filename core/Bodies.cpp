#include "core/Bodies.hpp"
#include "core/Error.hpp"
#include "core/VectorClones.hpp"
#include <algorithm>

namespace spall {

Index Bodies::add(const BodySpec& s) {
  const auto k = static_cast<Index>(size());
  x.push_back(s.x);
  v.push_back(s.v);
  f.push_back(Vec3::Zero());
  x0.push_back(s.x);
  m.push_back(s.mass);
  r.push_back(s.radius);
  material.push_back(s.material);
  blocked.push_back(s.blocked);
  group.push_back(s.group);
  id.push_back(s.id >= 0 ? s.id : nextId);
  nextId = std::max(nextId, id.back() + 1);
  return k;
}

void Bodies::reserve(std::size_t n) {
  x.reserve(n), v.reserve(n), f.reserve(n), x0.reserve(n), m.reserve(n), r.reserve(n);
  material.reserve(n), blocked.reserve(n), group.reserve(n), id.reserve(n);
}

Index Bodies::unique(GroupId g, const std::string& user) const {
  Index found = -1;
  const std::string& name = groups.name(g);
  for (std::size_t k = 0; k < size(); ++k) {
    if (group[k] != g) continue;
    if (found >= 0)
      throw ConfigError(user + ": the scene has several bodies of group " + name + "; keep one");
    found = static_cast<Index>(k);
  }
  if (found < 0)
    throw ConfigError(user + ": the scene has no body of group " + name +
                      " (add a [sphere.NAME] with group = " + name + ")");
  return found;
}

void Bodies::requireAny(const std::vector<std::uint8_t>& selection, const std::string& user,
                        const std::string& consequence) const {
  for (const GroupId g : group)
    if (selection[g]) return;
  std::string names;
  for (std::size_t g = 0; g < selection.size(); ++g)
    if (selection[g]) names += (names.empty() ? "" : " ") + groups.name(static_cast<GroupId>(g));
  throw ConfigError(user + ": the scene has no body of group " +
                    (names.empty() ? "(none given)" : names) + ", so " + consequence);
}

[[gnu::noinline, SPALL_VECTOR_CLONES]] void expandBlocked(std::size_t n,
                                                          const std::uint8_t* __restrict blocked,
                                                          std::uint8_t* __restrict bits) {
  for (std::size_t i = 0; i < n; ++i)
    for (unsigned k = 0; k < 3; ++k)
      bits[3 * i + k] = static_cast<std::uint8_t>((blocked[i] >> k) & 1u);
}

} // namespace spall
