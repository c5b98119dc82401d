// Bounded randomized driver for the fuzz targets where libFuzzer is not used (gcc builds, ctest):
//   fuzz_<target> <corpus dir> <iterations> <seed>
// Each iteration mutates a corpus input (byte flips, insertions of tokens that parsers treat
// specially, deletions, duplications, splices with another input) and runs the target. A crash,
// sanitizer report or unexpected exception fails the run; the input is written to
// fuzz-crash-<target> in the current directory first.
#include "FuzzTarget.hpp"
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fcntl.h>
#include <random>
#include <vector>

namespace {
std::string current, crashFile;

void dumpCurrent() {
  const int fd = ::open(crashFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return;
  if (::write(fd, current.data(), current.size()) < 0) {
  }
  ::close(fd);
}

void onSignal(int sig) {
  dumpCurrent();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

const char* kTokens[] = {"=",
                         "[",
                         "]",
                         "\n",
                         ",",
                         ".",
                         ":",
                         ";",
                         "#",
                         " ",
                         "nan",
                         "inf",
                         "-inf",
                         "1e308",
                         "-1",
                         "0",
                         "1e-300",
                         "auto",
                         "true",
                         "9999999999999999999",
                         "[lattice]\n",
                         "[sphere.a]\n",
                         "[engines]\nlist = ",
                         "radius = ",
                         "x,y,z,vx,vy,vz,radius,material,fixed\n",
                         "time,load,depth\n",
                         "collider",
                         "hertz_law",
                         "bond_force",
                         "rk4",
                         "vtk_recorder",
                         "\r\n"};

std::string mutate(std::string s, const std::vector<std::string>& corpus, std::mt19937_64& rng) {
  auto pick = [&](std::size_t n) {
    return n ? std::uniform_int_distribution<std::size_t>(0, n - 1)(rng) : 0;
  };
  const int rounds = 1 + static_cast<int>(pick(4));
  for (int r = 0; r < rounds; ++r) {
    const std::size_t at = pick(s.size() + 1);
    switch (pick(6)) {
    case 0:
      if (!s.empty()) s[pick(s.size())] ^= static_cast<char>(1u << pick(8));
      break;
    case 1:
      s.insert(at, kTokens[pick(std::size(kTokens))]);
      break;
    case 2:
      s.erase(at, pick(16));
      break;
    case 3: { // duplicate a range (repeats lines, sections, rows)
      const std::size_t len =
          pick(std::min<std::size_t>(s.size() - std::min(at, s.size()), 200) + 1);
      s.insert(at, s.substr(at, len));
      break;
    }
    case 4: { // splice: the head of this input, the tail of another
      const std::string& o = corpus[pick(corpus.size())];
      s = s.substr(0, at) + o.substr(pick(o.size() + 1));
      break;
    }
    default:
      s.insert(at, 1, static_cast<char>(pick(256)));
    }
  }
  return s.substr(0, 1 << 16);
}
} // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s <corpus dir> <iterations> <seed>\n", argv[0]);
    return 2;
  }
  std::vector<std::string> corpus;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(argv[1])) files.push_back(e.path());
  std::sort(files.begin(), files.end()); // same order, same mutations, on every machine
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    corpus.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  if (corpus.empty()) {
    std::fprintf(stderr, "empty corpus %s\n", argv[1]);
    return 2;
  }
  crashFile = "fuzz-crash-" + std::filesystem::path(argv[0]).filename().string();
  std::set_terminate([] {
    dumpCurrent();
    std::fprintf(stderr, "unexpected exception; input in %s\n", crashFile.c_str());
    std::abort();
  });
  for (int sig : {SIGSEGV, SIGABRT, SIGFPE, SIGBUS}) std::signal(sig, onSignal);
  const long n = std::atol(argv[2]);
  std::mt19937_64 rng(std::strtoull(argv[3], nullptr, 10));
  auto run = [](const std::string& s) {
    current = s;
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  };
  for (const auto& c : corpus) run(c);
  for (long k = 0; k < n; ++k)
    run(mutate(corpus[std::uniform_int_distribution<std::size_t>(0, corpus.size() - 1)(rng)],
               corpus, rng));
  std::printf("%s: %zu corpus inputs and %ld mutations, no failure\n", argv[0], corpus.size(), n);
  return 0;
}
