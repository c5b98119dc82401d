#include "SweepRun.hpp"
#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include <algorithm>
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace spall::sweep {
namespace {

std::string quoted(const std::vector<std::string>& cmd) {
  std::string out;
  for (const auto& a : cmd)
    out += (out.empty() ? "" : " ") +
           (a.find_first_of(" \"'") == std::string::npos ? a : "'" + a + "'");
  return out;
}

std::string lastLine(std::istream&& in) {
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

// fork + exec with stdout and stderr on `out`; the child dies with the sweep. Returns the pid
// (-1 if fork failed). `out` is opened with O_CLOEXEC, so concurrent children do not inherit it.
pid_t spawn(const std::vector<std::string>& cmd, int out) {
  std::vector<char*> argv;
  for (const auto& a : cmd) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {
    // Only async-signal-safe calls between fork and exec.
    if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != parent) _exit(127);
    if (dup2(out, STDOUT_FILENO) < 0 || dup2(out, STDERR_FILENO) < 0) _exit(127);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// The exit code of the child (128 + signal when killed), -1 if it could not be waited for.
int exitCode(pid_t pid) {
  if (pid < 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// Runs cmd with its output in the file log.
int runChild(const std::vector<std::string>& cmd, const fs::path& log) {
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return -1;
  const pid_t pid = spawn(cmd, fd);
  close(fd);
  return exitCode(pid);
}

// Runs cmd and returns its exit code and output.
std::pair<int, std::string> capture(const std::vector<std::string>& cmd) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return {-1, "cannot create a pipe"};
  const pid_t pid = spawn(cmd, fds[1]);
  close(fds[1]);
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) != 0;)
    if (n > 0)
      text.append(buf, static_cast<std::size_t>(n));
    else if (errno != EINTR)
      break;
  close(fds[0]);
  return {exitCode(pid), text};
}

// What makes a run's result: the executable's name and every argument but the thread count
// (results are bitwise identical for any) and the output directory.
std::string arguments(const Sweep& s, const RunSpec& r) {
  auto cmd = s.command(r, "");
  cmd.front() = fs::path(cmd.front()).filename().string();
  std::vector<std::string> kept;
  for (std::size_t k = 0; k < cmd.size(); ++k) {
    if (cmd[k] == "--threads")
      ++k;
    else if (cmd[k] != "run.output=")
      kept.push_back(cmd[k]);
  }
  kept.pop_back(); // the --set before run.output
  return quoted(kept);
}

// The executable's error line in the sweep file's terms: "spall-nanoindent: error: --set:
// lattice.radius: -1 is out of range ..." -> "sweep.ini:17: axes.lattice.radius: -1 is out of
// range ...".
std::string inSweepTerms(const Sweep& s, const RunSpec& r, std::string line) {
  const std::string error = ": error: ", set = "--set: ";
  if (const auto at = line.find(error); at != std::string::npos) line.erase(0, at + error.size());
  if (line.rfind(set, 0) != 0) return line;
  line.erase(0, set.size());
  const auto settings = s.settings(r);
  for (auto x = settings.rbegin(); x != settings.rend(); ++x) { // the one that took effect
    if (line.rfind(x->key + ": ", 0) == 0) return x->from + ": " + line.substr(x->key.size() + 2);
    if (line.find("'" + x->key + "'") != std::string::npos) return x->from + ": " + line;
  }
  return line;
}

} // namespace

std::string runDirectory(const Sweep& s, const RunSpec& r) {
  return (fs::path(s.output) / r.name).string();
}

bool isFinished(const Sweep& s, const RunSpec& r) {
  const fs::path dir = runDirectory(s, r);
  if (!fs::is_regular_file(dir / "summary.json")) return false;
  namespace pt = boost::property_tree;
  pt::ptree rec;
  try {
    pt::read_json((dir / "sweep_run.json").string(), rec);
  } catch (const pt::json_parser_error&) {
    throw ConfigError(dir.string() + " has no readable sweep_run.json: not a run of a sweep; "
                                     "remove it or choose another sweep.output");
  }
  if (rec.get<std::string>("arguments", "") != arguments(s, r))
    throw ConfigError(dir.string() + " was run with other parameters (" +
                      rec.get<std::string>("arguments", "") +
                      "); choose another sweep.output or remove it");
  return true;
}

RunOutcome executeRun(const Sweep& s, const RunSpec& r, int rank) {
  const fs::path final = runDirectory(s, r);
  const fs::path partial = final.string() + ".partial";
  RunOutcome out;
  std::error_code ec;
  fs::remove_all(partial, ec); // an earlier, interrupted attempt
  if (ec || !fs::create_directories(partial, ec)) {
    out.error = "cannot create " + partial.string() + (ec ? ": " + ec.message() : "");
    return out;
  }
  const auto cmd = s.command(r, partial.string());
  writeFileAtomically((partial / "command.txt").string(), quoted(cmd) + "\n");
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = runChild(cmd, partial / "log.txt");
  out.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (rc != 0 || !fs::is_regular_file(partial / "summary.json")) {
    const std::string last = lastLine(std::ifstream(partial / "log.txt"));
    out.error = "exit code " + std::to_string(rc) + (last.empty() ? "" : ": " + last);
    return out;
  }
  std::map<std::string, std::string> rec{{"name", json::quote(r.name)},
                                         {"index", std::to_string(r.index)},
                                         {"command", json::quote(quoted(cmd))},
                                         {"arguments", json::quote(arguments(s, r))},
                                         {"wall_s", json::number(out.wallSeconds)}};
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  rec["rank"] = std::to_string(rank);
  rec["host"] = json::quote(host);
  std::map<std::string, std::string> values;
  for (std::size_t k = 0; k < s.axes.size(); ++k) values[s.axes[k].key] = json::quote(r.values[k]);
  rec["axes"] = json::object(values);
  // summary.json's run.output names the directory the run was written in (<name>.partial)
  rec["written_in"] = json::quote(fs::absolute(partial).lexically_normal().string());
  rec["sweep_file"] = json::quote(fs::absolute(s.file).lexically_normal().string());
  writeFileAtomically((partial / "sweep_run.json").string(), json::object(rec) + "\n");
  fs::rename(partial, final, ec);
  if (ec) {
    out.error = "cannot rename " + partial.string() + " to " + final.string() + ": " + ec.message();
    return out;
  }
  out.ok = true;
  return out;
}

void checkRuns(const Sweep& s, int slots) {
  std::vector<const RunSpec*> todo;
  for (const auto& r : s.runs)
    if (!isFinished(s, r)) todo.push_back(&r);
  std::vector<std::string> errors(todo.size());
  // Each check blocks in waitpid: `slots` threads whatever the CPU affinity (an MPI rank is
  // often bound to one core, where TBB would start no worker).
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, slots);
  tbb::task_arena(slots).execute([&] {
    tbb::parallel_for(std::size_t{0}, todo.size(), [&](std::size_t k) {
      auto cmd = s.command(*todo[k], runDirectory(s, *todo[k]));
      cmd.push_back("--check");
      const auto [rc, text] = capture(cmd);
      const std::string last = lastLine(std::istringstream(text));
      if (rc != 0)
        errors[k] =
            last.empty() ? "exit code " + std::to_string(rc) : inSweepTerms(s, *todo[k], last);
    });
  });
  const auto first = std::find_if(errors.begin(), errors.end(), [](auto& e) { return !e.empty(); });
  if (first == errors.end()) return;
  const auto failing = std::count_if(first, errors.end(), [](auto& e) { return !e.empty(); });
  throw ConfigError(*first + " (" + fs::path(s.executable).filename().string() +
                    " --check: " + std::to_string(failing) + " of " + std::to_string(todo.size()) +
                    " runs to do fail, the first " +
                    todo[static_cast<std::size_t>(first - errors.begin())]->name + ")");
}

void createOutput(const Sweep& s) {
  std::error_code ec;
  fs::create_directories(s.output, ec);
  if (ec || !fs::is_directory(s.output, ec))
    throw ConfigError("sweep.output: cannot create directory '" + s.output +
                      "': " + (ec ? ec.message() : "not a directory"));
}

} // namespace spall::sweep
