#include "engines/Integrator.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include "core/Scene.hpp"
#include "core/Stability.hpp"
#include <bit>
#include <cmath>
#include <sstream>

namespace spall {

[[gnu::noinline, SPALL_VECTOR_CLONES]] Layout chunkLayout(std::size_t n, const double* __restrict m,
                                                          const std::uint8_t* __restrict blocked,
                                                          std::uint8_t* __restrict blocked3) {
  const auto m0 = std::bit_cast<std::uint64_t>(m[0]);
  std::uint64_t otherMass = 0;
  unsigned anyBlocked = 0;
  for (std::size_t i = 0; i < n; ++i)
    otherMass |= std::bit_cast<std::uint64_t>(m[i]) ^ m0, anyBlocked |= blocked[i];
  if (otherMass != 0) return Layout::PerBody;
  if (anyBlocked == 0) return Layout::Flat;
  expandBlocked(n, blocked, blocked3);
  return Layout::FlatBlocked;
}

Integrator::Integrator(Params& p)
    : dtGiven_(p.realOrAuto("dt", Range::positive(), "time step [s], or auto (safety * dt_crit)")),
      safety_(p.real("dt_safety", 0.5, Range{0, 1, true, false},
                     "fraction of dt_crit used by dt = auto [-]")),
      force_(p.boolean("force_dt", false, "accept a dt above the critical estimate")) {}

void Integrator::setup(Scene& s) {
  s.dtCritical = dtCrit_ = criticalTimeStep(s);
  if (dtCrit_ == 0) // a stiffness row past the largest double: no step is stable
    throw ConfigError(label() + ": the critical time step estimate is 0 s (a stiffness beyond the "
                                "range of doubles: check the materials' E and rho)");
  if (!dtGiven_) {
    if (!std::isfinite(dtCrit_))
      throw ConfigError(label() + ".dt = auto: no stiff interaction to estimate a time step from; "
                                  "give dt in seconds");
    s.dt = safety_ * dtCrit_;
    return;
  }
  if (*dtGiven_ > dtCrit_ && !force_) {
    std::ostringstream o;
    o << label() << ".dt = " << *dtGiven_ << " s is above the critical time step estimate "
      << dtCrit_ << " s; use dt <= " << dtCrit_ << ", dt = auto, or force_dt = true";
    throw ConfigError(o.str());
  }
  s.dt = *dtGiven_;
}

void Integrator::reportSummary(const Scene& s, std::map<std::string, std::string>& out) const {
  out["dt_s"] = json::number(s.dt);
  out["dt_critical_s"] = json::number(dtCrit_);
  out["integrator"] = json::quote(label());
}

} // namespace spall
