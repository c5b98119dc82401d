#include "core/Checkpoint.hpp"
#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include "core/Scene.hpp"
#include "core/StateIO.hpp"
#include <boost/crc.hpp>
#include <fstream>
#include <spall/Version.hpp>
#include <sstream>

namespace spall {

namespace {

constexpr char kMagic[8] = {'S', 'P', 'A', 'L', 'L', 'C', 'K', 'P'};

std::uint32_t crc32(const std::string& bytes) {
  boost::crc_32_type c;
  c.process_bytes(bytes.data(), bytes.size());
  return c.checksum();
}

} // namespace

// Format 6's list of (step, time, bond, midpoint, cause) per rupture. In namespace spall (not the
// anonymous one), so that put and get find them by ADL.
void write(StateWriter& w, const Ruptures& log) {
  w.put(static_cast<std::uint64_t>(log.size()));
  for (std::size_t e = 0; e < log.size(); ++e)
    w.put(log.step(e), log.time(e), log[e].bond, log[e].midpoint,
          static_cast<std::uint8_t>(log[e].cause));
}
void read(StateReader& r, Ruptures& log) {
  std::uint64_t n = 0;
  r.get(n);
  log.clear();
  for (std::uint64_t e = 0; e < n; ++e) {
    std::int64_t step = 0;
    double time = 0;
    RuptureEvent event;
    std::uint8_t cause = 0;
    r.get(step, time, event.bond, event.midpoint, cause);
    if (!ruptureCauseValid(cause)) r.fail("bad rupture cause " + std::to_string(cause));
    event.cause = static_cast<RuptureCause>(cause);
    log.push_back(step, time, event);
  }
}

namespace {

// By GroupId: 1 for a tool group.
std::vector<std::uint8_t> groupKinds(const BodyGroups& g) {
  std::vector<std::uint8_t> k;
  for (std::size_t i = 0; i < g.size(); ++i) k.push_back(g.isTool(static_cast<GroupId>(i)));
  return k;
}

void saveScene(StateWriter& w, const Scene& s) {
  const Bodies& b = s.bodies;
  const Bonds& bd = s.bonds;
  const Contacts& c = s.contacts;
  std::vector<std::uint64_t> rng(s.rng.state(), s.rng.state() + 4);
  w.put(s.stepIndex, s.time, s.dt, rng, s.stopReason());
  w.put(b.x, b.v, b.f, b.x0, b.m, b.r, b.material, b.blocked, b.group, b.id);
  w.put(b.groups.names(), groupKinds(b.groups));
  w.put(bd.i, bd.j, bd.b0, bd.intact);
  w.put(c.i, c.j, c.byBody.start, c.byBody.entry, c.rebuilds);
  w.put(s.ruptures);
  w.put(static_cast<std::uint64_t>(s.engines().size()));
  for (const auto& e : s.engines()) {
    StateWriter ew;
    e->saveState(ew);
    w.put(e->label(), ew.bytes());
  }
}

} // namespace

std::size_t writeCheckpoint(const std::string& path, const Scene& s,
                            const std::vector<std::pair<std::string, std::string>>& config,
                            const std::map<std::string, std::string>& effective,
                            const std::string& runner) {
  StateWriter payload;
  payload.put(config,
              std::vector<std::pair<std::string, std::string>>(effective.begin(), effective.end()),
              runner);
  saveScene(payload, s);
  StateWriter head;
  head.raw(kMagic, sizeof kMagic);
  head.put(kCheckpointFormat, std::string(kVersion), std::string(kGitHash),
           static_cast<std::uint64_t>(payload.bytes().size()), crc32(payload.bytes()));
  AtomicFile f(path);
  f.stream().write(head.bytes().data(), static_cast<std::streamsize>(head.bytes().size()));
  f.stream().write(payload.bytes().data(), static_cast<std::streamsize>(payload.bytes().size()));
  f.commitDurably(); // a checkpoint must survive the crash it is there for
  return head.bytes().size() + payload.bytes().size();
}

Checkpoint Checkpoint::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("cannot read checkpoint '" + path + "' (no checkpoint in that run?)");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string bytes = ss.str();
  const std::string where = "checkpoint '" + path + "'";
  if (bytes.size() < sizeof kMagic || bytes.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0)
    throw ConfigError(where + " is not a spall checkpoint");
  StateReader head(bytes.data() + sizeof kMagic, bytes.size() - sizeof kMagic, where);
  std::uint32_t format = 0, crc = 0;
  std::string version, git;
  std::uint64_t length = 0;
  head.get(format);
  if (format != kCheckpointFormat)
    throw ConfigError(where + " has format version " + std::to_string(format) +
                      "; this build reads version " + std::to_string(kCheckpointFormat));
  head.get(version, git);
  if (version != kVersion || git != kGitHash)
    throw ConfigError(where + " was written by spall " + version + " (git " + git +
                      "); this is spall " + kVersion + " (git " + kGitHash +
                      "): resume with the build that wrote it");
  head.get(length, crc);
  if (length != head.left() || crc32(bytes.substr(bytes.size() - head.left())) != crc)
    throw ConfigError(where + " is truncated or corrupt (length or CRC-32 mismatch)");
  Checkpoint c;
  c.path = path;
  StateReader r(bytes.data() + (bytes.size() - head.left()), head.left(), where);
  std::vector<std::pair<std::string, std::string>> eff;
  r.get(c.config, eff, c.runner);
  c.effective.insert(eff.begin(), eff.end());
  c.scene.assign(bytes.data() + (bytes.size() - r.left()), r.left());
  return c;
}

void Checkpoint::restore(Scene& s) const {
  const std::string where = "checkpoint '" + path + "'";
  StateReader r(scene.data(), scene.size(), where);
  Bodies& b = s.bodies;
  Bonds& bd = s.bonds;
  Contacts& c = s.contacts;
  const std::size_t nBodies = b.size(), nBonds = bd.size();
  std::vector<std::uint64_t> rng;
  std::string stop;
  r.get(s.stepIndex, s.time, s.dt, rng, stop);
  if (rng.size() != 4) r.fail("bad random-number state");
  s.rng.restore(rng.data());
  if (!stop.empty()) s.requestStop(stop);
  r.get(b.x, b.v, b.f, b.x0, b.m, b.r, b.material, b.blocked, b.group, b.id);
  std::vector<std::string> groupNames;
  std::vector<std::uint8_t> kinds;
  r.get(groupNames, kinds);
  if (groupNames != b.groups.names() || kinds != groupKinds(b.groups))
    throw ConfigError(where + " has other body groups than the scene built from its "
                              "configuration ([groups])");
  r.get(bd.i, bd.j, bd.b0, bd.intact);
  if (b.size() != nBodies || bd.size() != nBonds)
    throw ConfigError(where + " holds " + std::to_string(b.size()) + " bodies and " +
                      std::to_string(bd.size()) +
                      " bonds, the scene built from its "
                      "configuration " +
                      std::to_string(nBodies) + " and " + std::to_string(nBonds) +
                      " (did an input file change?)");
  r.get(c.i, c.j, c.byBody.start, c.byBody.entry, c.rebuilds);
  r.get(s.ruptures);
  std::uint64_t n = 0;
  r.get(n);
  if (n != s.engines().size())
    throw ConfigError(where + " holds " + std::to_string(n) + " engines, the scene has " +
                      std::to_string(s.engines().size()));
  for (const auto& e : s.engines()) {
    std::string label, state;
    r.get(label, state);
    if (label != e->label())
      throw ConfigError(where + " holds engine '" + label + "' where the scene has '" + e->label() +
                        "'");
    StateReader er(state.data(), state.size(), where + ", engine " + label);
    e->restoreState(er);
    if (!er.atEnd()) er.fail("state has " + std::to_string(er.left()) + " bytes left over");
  }
  if (!r.atEnd()) r.fail("trailing data");
}

} // namespace spall
