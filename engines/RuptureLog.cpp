#include "engines/RuptureLog.hpp"
#include "core/Registry.hpp"
#include "core/Scene.hpp"
#include "core/StateIO.hpp"
#include <cstdio>

namespace spall {

void RuptureLog::setup(Scene& s) {
  file_ = std::make_unique<AtomicFile>(s.outputDir + "/ruptures.csv");
  file_->stream() << "step,time,bond,id_a,id_b,x,y,z,cause\n";
  written_ = s.ruptures.size();
}

void RuptureLog::step(Scene& s) {
  char buf[160];
  const auto& id = s.bodies.id;
  for (; written_ < s.ruptures.size(); ++written_) {
    const RuptureEvent& e = s.ruptures[written_];
    std::snprintf(buf, sizeof buf, "%lld,%.17g,%u,%lld,%lld,%.17g,%.17g,%.17g,",
                  static_cast<long long>(s.ruptures.step(written_)), s.ruptures.time(written_),
                  e.bond, static_cast<long long>(id[s.bonds.i[e.bond]]),
                  static_cast<long long>(id[s.bonds.j[e.bond]]), e.midpoint.x(), e.midpoint.y(),
                  e.midpoint.z());
    file_->stream() << buf << ruptureCauseName(e.cause) << '\n';
  }
}

void RuptureLog::saveState(StateWriter& w) const {
  w.put(written_, file_->contents());
}

void RuptureLog::restoreState(StateReader& r) {
  std::string text;
  r.get(written_, text);
  file_->replace(text);
}

void RuptureLog::finish(Scene& s) {
  step(s);
  file_->commit();
}

SPALL_REGISTER_ENGINE(RuptureLog, "rupture_log", "bond ruptures as they happen (ruptures.csv)");

} // namespace spall
