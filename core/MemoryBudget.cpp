#include "core/MemoryBudget.hpp"
#include "core/Error.hpp"
#include <cstdio>
#include <fstream>
#include <sstream>

namespace spall {

std::optional<double> availableMemory() {
  std::ifstream in("/proc/meminfo");
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string name;
    double kib = 0;
    if (fields >> name >> kib && name == "MemAvailable:") return kib * 1024;
  }
  return std::nullopt;
}

void checkMemory(double bodies, double bonds, const std::string& what) {
  const double need = bodies * kBytesPerBody + bonds * kBytesPerBond;
  const auto have = availableMemory();
  if (!have || need <= *have) return;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%s needs about %.3g GB (%.3g bodies, %.3g bonds) but only %.3g GB of memory is "
                "available",
                what.c_str(), need * 1e-9, bodies, bonds, *have * 1e-9);
  throw ConfigError(buf);
}

} // namespace spall
