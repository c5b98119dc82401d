#include "LocalPool.hpp"
#include "SweepMain.hpp"
#include "core/Error.hpp"
#include <boost/mpi/communicator.hpp>
#include <boost/mpi/environment.hpp>
#include <boost/serialization/string.hpp>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace mpi = boost::mpi;

namespace spall::sweep {
namespace {

enum Tag { kReport = 1, kAssign = 2 };

// A worker's message to rank 0: the outcome of its last run (run < 0: none yet), which also
// asks for the next run.
struct Report {
  long run = -1;
  bool ok = false;
  double wallSeconds = 0;
  std::string error;
  template <class Archive> void serialize(Archive& a, unsigned) { a& run& ok& wallSeconds& error; }
};

int coordinate(const mpi::communicator& world, const Sweep& s, bool progress) {
  checkRuns(s, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  createOutput(s);
  Coordinator c(s, static_cast<std::size_t>(world.size()));
  ProgressPrinter printer(progress, c, static_cast<std::size_t>(world.size()));
  int workers = world.size() - 1;
  {
    LocalPool own(s, c, 1); // rank 0 runs one run at a time as well
    while (workers > 0 || !c.allDone()) {
      if (const auto status = world.iprobe(mpi::any_source, kReport)) {
        Report rep;
        world.recv(status->source(), kReport, rep);
        if (rep.run >= 0)
          c.finish(static_cast<std::size_t>(rep.run), {rep.ok, rep.wallSeconds, rep.error});
        const auto next = c.take();
        const long run = next ? static_cast<long>(*next) : -1;
        world.send(status->source(), kAssign, run);
        if (run < 0) --workers;
        printer.update(c);
      } else {
        c.wait(std::chrono::milliseconds(20));
        printer.update(c);
      }
    }
  }
  printer.finish(c);
  return finishSweep(s, c);
}

void work(const mpi::communicator& world, const Sweep& s) {
  Report rep;
  for (;;) {
    world.send(0, kReport, rep);
    long run = -1;
    world.recv(0, kAssign, run);
    if (run < 0) return;
    const RunOutcome o = executeRun(s, s.runs[static_cast<std::size_t>(run)], world.rank());
    rep = {run, o.ok, o.wallSeconds, o.error};
  }
}

} // namespace

int runMpi(int argc, char** argv, const Sweep& s, bool progress) {
  // Only the main thread calls MPI (the pool's threads only wait for child processes).
  mpi::environment env(argc, argv, mpi::threading::funneled);
  mpi::communicator world;
  if (world.rank() != 0) {
    work(world, s);
    return 0;
  }
  try {
    return coordinate(world, s, progress);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "spall-sweep: error: %s\n", e.what());
    env.abort(1);
    return 1;
  }
}

} // namespace spall::sweep
