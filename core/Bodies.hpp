#pragma once
// Structure-of-arrays storage for all spherical bodies (particles, indenter, projectile).
#include "core/BodyGroups.hpp"
#include "core/Types.hpp"
#include <string>
#include <vector>

namespace spall {

struct BodySpec {
  Vec3 x = Vec3::Zero(), v = Vec3::Zero();
  double mass = 0, radius = 0;
  std::int32_t material = 0;
  std::uint8_t blocked = kFreeDof;
  GroupId group = 0; // of the scene's BodyGroups (0: particle by default)
  BodyId id = -1;    // -1: next free id
};

struct Bodies {
  std::vector<Vec3> x, v;   // committed state
  std::vector<Vec3> f;      // total force at the start of the last step (for output)
  std::vector<Vec3> x0;     // reference position (for displacement output)
  std::vector<double> m, r; // mass, radius
  std::vector<std::int32_t> material;
  std::vector<std::uint8_t> blocked; // BlockedDof bits
  std::vector<GroupId> group;        // into groups
  std::vector<BodyId> id;
  BodyId nextId = 0; // above every id so far: the id of a body added without one
  BodyGroups groups; // the scene's declared groups ([groups])

  std::size_t size() const { return x.size(); }
  Index add(const BodySpec& s);
  void reserve(std::size_t n);
  // A body of a tool group (indenter, projectile): large, tested against every body.
  bool isTool(Index k) const { return groups.isTool(group[k]); }
  // The one body of group g; ConfigError naming `user` if there is none or more than one.
  Index unique(GroupId g, const std::string& user) const;
  // ConfigError "user: the scene has no body of group ..., so consequence" if no body's group is
  // in the selection (by GroupId, Config::groupSet): an engine would silently act on nothing.
  void requireAny(const std::vector<std::uint8_t>& selection, const std::string& user,
                  const std::string& consequence) const;
};

// bits[3 i + k] = bit k of blocked[i] for the bodies [0, n): the blocked bit of each component, for
// the per-body passes that run over the 3 n components as one flat array.
void expandBlocked(std::size_t n, const std::uint8_t* blocked, std::uint8_t* bits);

} // namespace spall
