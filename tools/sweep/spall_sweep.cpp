// spall-sweep: runs every permutation of a sweep file's axes (porosity, P_max, seeds, any scene
// key) as runs of a scene executable, on a local pool or over MPI ranks, resumably, and writes
// the statistics per group (docs/sweeps.md).
#include "LocalPool.hpp"
#include "Statistics.hpp"
#include "SweepMain.hpp"
#include "cli/Options.hpp"
#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;
namespace po = spall::cli::po;
using namespace spall;
using namespace spall::sweep;

namespace {

const char* kUsage = "spall-sweep sweep.ini [--jobs N|auto] [--threads T] [--list] [--tables] "
                     "[--no-progress]\n"
                     "       mpirun -np N spall-sweep sweep.ini\n"
                     "Runs every permutation of the sweep file's axes, each in its own directory "
                     "under sweep.output\n(finished runs are kept and skipped), then writes "
                     "runs.csv, aggregate.csv and table.md there.";

int runLocal(const Sweep& s, int jobs, bool progress) {
  checkRuns(s, jobs);
  createOutput(s);
  Coordinator c(s, static_cast<std::size_t>(jobs));
  ProgressPrinter printer(progress, c, static_cast<std::size_t>(jobs));
  {
    LocalPool pool(s, c, jobs);
    while (!c.allDone()) {
      c.wait(std::chrono::seconds(1));
      printer.update(c);
    }
  }
  printer.finish(c);
  return finishSweep(s, c);
}

// --jobs and --threads take what sweep.jobs and sweep.threads take: 1..kMaxCount, jobs also
// auto (returned as 0); `current` (the sweep file's value) if the option is not given.
int countOption(const po::variables_map& vm, const std::string& name, int current, bool canAuto) {
  if (!vm.count(name)) return current;
  const auto& v = vm[name].as<std::string>();
  if (canAuto && v == "auto") return 0;
  int n = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
  if (ec != std::errc{} || end != v.data() + v.size() || n < 1 || n > kMaxCount)
    throw ConfigError("--" + name + ": '" + v + "' is not " + (canAuto ? "auto or " : "") +
                      "a whole number from 1 to " + std::to_string(kMaxCount));
  return n;
}

std::string selfPath(const char* argv0) {
  std::error_code ec;
  const auto p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(argv0) : p.string();
}

int run(int argc, char** argv) {
  po::options_description opts("options");
  opts.add_options()("help,h", "this help")(
      "jobs", po::value<std::string>(), "concurrent runs on this machine, or auto (sweep.jobs)")(
      "threads", po::value<std::string>(), "threads per run (sweep.threads)")(
      "list", "list the runs and whether they are finished, run nothing")(
      "tables", "write the tables of the runs finished so far, run nothing")("no-progress",
                                                                             "no progress line");
  const auto vm = cli::parse(argc, argv, opts, "sweep");
  if (vm.count("help")) {
    std::cout << kUsage << "\n" << opts;
    return 0;
  }
  const auto files = cli::positionals(vm, "sweep");
  if (files.empty()) throw ConfigError("no sweep file given (usage: spall-sweep sweep.ini)");
  if (files.size() > 1)
    throw ConfigError("more than one sweep file ('" + files[0] + "', '" + files[1] + "')");
  Sweep s = readSweep(files[0], selfPath(argv[0]));
  s.threads = countOption(vm, "threads", s.threads, false);
  const int jobsGiven = countOption(vm, "jobs", s.jobs, true);
  const bool progress = !vm.count("no-progress");
  if (vm.count("list")) {
    for (const auto& r : s.runs)
      std::printf("%s %s\n", isFinished(s, r) ? "finished" : "to run  ", r.name.c_str());
    return 0;
  }
  if (vm.count("tables")) {
    createOutput(s);
    return finishSweep(s, Coordinator(s, 1));
  }
  if (launchedByMpi()) return runMpi(argc, argv, s, progress);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = jobsGiven ? jobsGiven : std::max(1, cores / s.threads);
  if (jobs * s.threads > cores)
    std::fprintf(stderr, "spall-sweep: note: %d runs x %d threads exceed the %d cores\n", jobs,
                 s.threads, cores);
  return runLocal(s, jobs, progress);
}

} // namespace

namespace spall::sweep {

bool launchedByMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

int finishSweep(const Sweep& s, const Coordinator& c) {
  std::ifstream in(s.file);
  std::ostringstream text;
  text << in.rdbuf();
  writeFileAtomically((fs::path(s.output) / "sweep.ini").string(), text.str());
  const auto results = readResults(s);
  writeTables(s, results, aggregate(s, results));
  const auto failed = c.failures();
  for (const auto& [name, error] : failed)
    std::fprintf(stderr, "spall-sweep: run %s failed (%s)\n", name.c_str(), error.c_str());
  std::printf("spall-sweep: %zu of %zu runs finished (%zu failed); tables in %s/{aggregate.csv,"
              "table.md,runs.csv}\n",
              results.size(), s.runs.size(), failed.size(), s.output.c_str());
  return failed.empty() ? 0 : 1;
}

} // namespace spall::sweep

int main(int argc, char** argv) {
  return cli::guardedMain("spall-sweep", [&] { return run(argc, argv); });
}
