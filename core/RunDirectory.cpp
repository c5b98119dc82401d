#include "core/RunDirectory.hpp"
#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace spall {
namespace fs = std::filesystem;

namespace {
// The "files" array of a summary.json written by writeSummary (JSON strings with escapes).
std::vector<std::string> listedFiles(const fs::path& marker) {
  std::ifstream in(marker);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string t = ss.str();
  std::vector<std::string> out;
  auto at = t.find("\"files\":");
  if (at == std::string::npos) return out;
  at = t.find('[', at);
  const auto end = at == std::string::npos ? at : t.find(']', at);
  for (std::size_t k = at + 1; at != std::string::npos && k < end; ++k) {
    if (t[k] != '"') continue;
    std::string name;
    for (++k; k < end && t[k] != '"'; ++k) name += t[k] == '\\' && k + 1 < end ? t[++k] : t[k];
    out.push_back(name);
  }
  return out;
}

bool processAlive(long pid) {
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

// A name from a marker that stays inside the run directory (a marker is input, too).
bool insideRun(const fs::path& rel) {
  const fs::path n = rel.lexically_normal();
  return !n.empty() && !n.is_absolute() && *n.begin() != ".." && n != ".";
}

void removeEmptyParents(const fs::path& root, fs::path p) {
  std::error_code ec;
  for (p = p.parent_path(); p != root && p.string().size() > root.string().size();
       p = p.parent_path())
    if (!fs::is_empty(p, ec) || ec || !fs::remove(p, ec)) break;
}

// The replaced run's directory under an overwriting run's: kReplaced + ".tmp<pid>".
constexpr const char* kReplaced = ".replaced";

// Moves `from` to `to`, creating to's directories; false if it failed.
bool moveFile(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_directories(to.parent_path(), ec);
  fs::rename(from, to, ec);
  return !ec;
}
} // namespace

bool isFinishedRun(const std::string& dir) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(dir) / kCompletionMarker, ec);
}

void refuseFinishedRun(const std::string& dir, bool overwrite) {
  if (!overwrite && isFinishedRun(dir))
    throw ConfigError("run.output: '" + dir + "' holds a finished run (" + kCompletionMarker +
                      "); pass --overwrite to replace it, or choose another run.output");
}

RunDirectory::RunDirectory(std::string dir, bool overwrite, bool resume) : dir_(std::move(dir)) {
  const fs::path root(dir_);
  std::error_code ec;
  if (resume) {
    if (fs::exists(root / kCompletionMarker, ec) && !fs::remove(root / kCompletionMarker, ec))
      throw ConfigError("cannot remove '" + (root / kCompletionMarker).string() +
                        "' to resume the run: " + ec.message());
    overwrite = false;
  }
  refuseFinishedRun(dir_, overwrite);
  created_ = !fs::exists(root, ec);
  fs::create_directories(root, ec);
  if (ec || !fs::is_directory(root))
    throw ConfigError("cannot create output directory '" + dir_ +
                      "': " + (ec ? ec.message() : "not a directory"));
  if (isFinishedRun(dir_)) { // moved into a directory named as this process's temporary
    const auto old = listedFiles(root / kCompletionMarker);
    const fs::path aside = root / temporaryPath(kReplaced);
    if (!moveFile(root / kCompletionMarker, aside / kCompletionMarker))
      throw ConfigError("cannot move '" + (root / kCompletionMarker).string() +
                        "' aside to overwrite the run");
    aside_ = aside.string();
    for (const auto& name : old) {
      if (!insideRun(name)) continue;
      moveFile(root / name, aside / name);
      removeEmptyParents(root, root / name);
    }
  }
  // Temporaries of processes that no longer exist: files, and the replaced runs of overwrites
  // that were killed during their setup (the overwrite was asked for).
  std::vector<fs::path> stale;
  for (auto it = fs::recursive_directory_iterator(root, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const long owner = temporaryOwner(name);
    const bool replaced = it->is_directory(ec) && name.rfind(kReplaced, 0) == 0;
    if (owner > 0 && (it->is_regular_file(ec) || replaced) && !processAlive(owner)) {
      stale.push_back(it->path());
      it.disable_recursion_pending();
    }
  }
  for (const auto& p : stale) fs::remove_all(p, ec);
  forgetCommittedFiles();
  if (resume) // the files of the run so far (not this process's temporaries)
    for (auto it = fs::recursive_directory_iterator(root, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
      if (it->is_regular_file(ec) && temporaryOwner(it->path().filename().string()) == 0)
        noteCommitted(it->path().string());
}

void RunDirectory::abandon() {
  std::error_code ec;
  if (created_) fs::remove_all(dir_, ec);
  if (created_ || aside_.empty()) return;
  const fs::path root(dir_), aside(aside_);
  for (const auto& f : committedFiles()) {
    fs::remove(f, ec);
    removeEmptyParents(root, f);
  }
  std::vector<fs::path> replaced;
  for (auto it = fs::recursive_directory_iterator(aside, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    if (it->is_regular_file(ec) && it->path().filename() != kCompletionMarker)
      replaced.push_back(it->path().lexically_relative(aside));
  for (const auto& rel : replaced) moveFile(aside / rel, root / rel);
  moveFile(aside / kCompletionMarker, root / kCompletionMarker); // last: the run is whole again
  fs::remove_all(aside, ec);
  aside_.clear();
}

void RunDirectory::dropReplaced() {
  std::error_code ec;
  if (!aside_.empty()) fs::remove_all(aside_, ec);
  aside_.clear();
}

std::vector<std::string> RunDirectory::files() const {
  std::vector<std::string> out;
  const fs::path root = fs::path(dir_).lexically_normal();
  for (const auto& f : committedFiles()) {
    const fs::path rel = fs::path(f).lexically_normal().lexically_relative(root);
    if (insideRun(rel) && rel != kCompletionMarker) out.push_back(rel.generic_string());
  }
  return out;
}

} // namespace spall
