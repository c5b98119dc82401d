#include "engines/RuptureLog.hpp"
#include "core/Error.hpp"
#include "core/Scene.hpp"
#include <cstdio>

namespace spall {

void RuptureLog::setup(Scene& s) {
  path_ = s.outputDir + "/ruptures.csv";
  out_.open(path_ + ".part", std::ios::trunc);
  if (!out_) throw ConfigError("cannot write '" + path_ + ".part'");
  out_ << "step,time,bond,id_a,id_b,x,y,z,cause\n";
  written_ = s.ruptures.size();
}

void RuptureLog::step(Scene& s) {
  char buf[160];
  for (; written_ < s.ruptures.size(); ++written_) {
    const RuptureEvent& e = s.ruptures[written_];
    std::snprintf(buf, sizeof buf, "%lld,%.17g,%zu,%lld,%lld,%.17g,%.17g,%.17g,",
                  static_cast<long long>(e.step), e.time, e.bond, static_cast<long long>(e.a),
                  static_cast<long long>(e.b), e.midpoint.x(), e.midpoint.y(), e.midpoint.z());
    out_ << buf << e.cause << '\n';
  }
}

void RuptureLog::finish(Scene& s) {
  step(s);
  out_.close();
  if (!out_ || std::rename((path_ + ".part").c_str(), path_.c_str()) != 0)
    throw ConfigError("failed to write '" + path_ + "'");
}

} // namespace spall
