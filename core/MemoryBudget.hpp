#pragma once
// Refuses a run whose memory estimate exceeds what the machine has available, before the
// allocation, instead of ending in std::bad_alloc or the OOM killer after minutes of setup.
#include <optional>
#include <string>

namespace spall {

// Estimated bytes per body and per bond over a run: state, integrator stages, force buffers,
// contact candidates and the VTK snapshot (measured peak RSS of lattice runs, rounded up).
inline constexpr double kBytesPerBody = 1500;
inline constexpr double kBytesPerBond = 120;

// MemAvailable from /proc/meminfo [bytes]; nullopt where it cannot be read.
std::optional<double> availableMemory();
// Throws ConfigError naming `what` and the estimate if bodies and bonds would not fit.
void checkMemory(double bodies, double bonds, const std::string& what);

} // namespace spall
