#pragma once
// Basic numeric types shared by every part of spall. SI units everywhere inside the engine.
#include <Eigen/Core>
#include <cstdint>

namespace spall {

using Vec3 = Eigen::Vector3d;
using Index = std::int32_t;  // array index of a body; bodies never move in the arrays
using BodyId = std::int64_t; // stable id, independent of array position

// Bits of Bodies::blocked: a blocked component keeps its prescribed velocity (forces ignored).
enum BlockedDof : std::uint8_t {
  kFreeDof = 0,
  kBlockX = 1,
  kBlockY = 2,
  kBlockZ = 4,
  kBlockAll = 7
};

} // namespace spall
