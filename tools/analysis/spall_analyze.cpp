// spall-analyze: Oliver-Pharr analysis of a run's ph.csv (docs/model.md §10).
#include "analysis/OliverPharr.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace {

using spall::analysis::OliverPharrOptions;
using spall::analysis::OliverPharrResult;

constexpr const char* usage =
    "usage: spall-analyze ph.csv [--indenter-radius R_m] [--fit-fraction f] [--theta t]\n"
    "                     [--area exact|printed] [--indenter-E Pa] [--indenter-nu x]\n"
    "                     [--sample-nu x] [--json] [--any-file]\n"
    "\n"
    "Oliver-Pharr analysis of a load-depth curve (thesis 5.2). ph.csv needs the columns time (s),\n"
    "load (applied load, N) and depth (m). Defaults: --indenter-radius 500e-9, --fit-fraction 0.7\n"
    "(unloading points with P >= f P_max are fitted), --theta 0.75, --area exact (eq. 5.7;\n"
    "'printed' is eq. 5.11), --indenter-E 345e9 (inf: rigid), --indenter-nu 0.29, --sample-nu "
    "0.25.\n"
    "--json prints a JSON object in SI units instead of the table.\n"
    "ph.csv must belong to a finished run: its directory's summary.json (written last by the\n"
    "run) must name it; --any-file analyses a P-h file from anywhere else.\n";

struct Cli {
  std::string path;
  OliverPharrOptions options;
  bool json = false;
  bool help = false;
  bool anyFile = false;
};

double parseNumber(const std::string& flag, const std::string& text) {
  double x = 0;
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(text.data(), last, x);
  if (text.empty() || ec != std::errc{} || end != last)
    throw std::runtime_error("invalid value '" + text + "' for " + flag + " (expected a number)");
  return x;
}

Cli parseArgs(int argc, char** argv) {
  Cli cli;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 == argc) throw std::runtime_error(arg + " needs a value");
      return argv[++i];
    };
    auto& o = cli.options;
    if (arg == "-h" || arg == "--help") {
      cli.help = true;
    } else if (arg == "--json") {
      cli.json = true;
    } else if (arg == "--any-file") {
      cli.anyFile = true;
    } else if (arg == "--indenter-radius") {
      o.indenterRadius = parseNumber(arg, value());
    } else if (arg == "--fit-fraction") {
      o.fitFraction = parseNumber(arg, value());
    } else if (arg == "--theta") {
      o.theta = parseNumber(arg, value());
    } else if (arg == "--indenter-E") {
      o.indenterE = parseNumber(arg, value());
    } else if (arg == "--indenter-nu") {
      o.indenterNu = parseNumber(arg, value());
    } else if (arg == "--sample-nu") {
      o.sampleNu = parseNumber(arg, value());
    } else if (arg == "--area") {
      const auto v = value();
      if (v == "exact")
        o.area = OliverPharrOptions::Area::ExactCap;
      else if (v == "printed")
        o.area = OliverPharrOptions::Area::Printed;
      else
        throw std::runtime_error("invalid value '" + v + "' for --area (use exact or printed)");
    } else if (arg.starts_with("-")) {
      throw std::runtime_error("unknown option '" + arg + "' (see --help)");
    } else if (!cli.path.empty()) {
      throw std::runtime_error("more than one input file ('" + cli.path + "', '" + arg + "')");
    } else {
      cli.path = arg;
    }
  }
  if (!cli.help && cli.path.empty())
    throw std::runtime_error("no input file (usage: spall-analyze ph.csv [options], see --help)");
  return cli;
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

// Shortest text that reads back to the same double; JSON has no infinity (a rigid indenter), so
// non-finite values are null.
std::string jsonNumber(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[32];
  return {buf, std::to_chars(buf, buf + sizeof buf, x).ptr};
}

void printJson(const Cli& cli, const OliverPharrResult& r) {
  const auto& o = cli.options;
  const bool exact = o.area == OliverPharrOptions::Area::ExactCap;
  std::printf("{\n");
  std::printf("  \"file\": %s,\n", jsonString(cli.path).c_str());
  std::printf("  \"units\": \"SI\",\n");
  const std::pair<const char*, double> values[] = {{"Pmax", r.Pmax}, {"hmax", r.hmax}, {"hf", r.hf},
                                                   {"S", r.S},       {"hc", r.hc},     {"A", r.A},
                                                   {"Er", r.Er},     {"Es", r.Es},     {"H", r.H}};
  for (const auto& [key, x] : values) std::printf("  \"%s\": %s,\n", key, jsonNumber(x).c_str());
  std::printf("  \"nFit\": %d,\n", r.nFit);
  std::printf("  \"area\": \"%s\",\n", exact ? "exact" : "printed");
  std::printf("  \"areaFormula\": %s,\n", jsonString(r.areaFormula).c_str());
  std::printf("  \"hfSource\": %s,\n", jsonString(r.hfSource).c_str());
  const std::pair<const char*, double> inputs[] = {
      {"fitFraction", o.fitFraction},       {"theta", o.theta},
      {"indenterRadius", o.indenterRadius}, {"indenterE", o.indenterE},
      {"indenterNu", o.indenterNu},         {"sampleNu", o.sampleNu}};
  for (std::size_t i = 0; i < std::size(inputs); ++i)
    std::printf("  \"%s\": %s%s\n", inputs[i].first, jsonNumber(inputs[i].second).c_str(),
                i + 1 < std::size(inputs) ? "," : "");
  std::printf("}\n");
}

void printTable(const Cli& cli, const OliverPharrResult& r) {
  const auto& o = cli.options;
  const auto row = [](const char* name, double x, const char* unit, const std::string& note) {
    if (note.empty())
      std::printf("  %-6s %14.6g %s\n", name, x, unit);
    else
      std::printf("  %-6s %14.6g %-5s %s\n", name, x, unit, note.c_str());
  };
  char buf[160];
  std::printf("Oliver-Pharr analysis of %s (thesis 5.2)\n", cli.path.c_str());
  row("P_max", r.Pmax * 1e3, "mN", "");
  row("h_max", r.hmax * 1e9, "nm", "depth where unloading starts");
  row("h_f", r.hf * 1e9, "nm", "final depth: " + r.hfSource);
  std::snprintf(buf, sizeof buf,
                "least-squares line through %d unloading points with P >= %g P_max", r.nFit,
                o.fitFraction);
  row("S", r.S, "N/m", buf);
  std::snprintf(buf, sizeof buf, "h_max - theta P_max / S, theta = %g (eq. 5.10)", o.theta);
  row("h_c", r.hc * 1e9, "nm", buf);
  std::snprintf(buf, sizeof buf, "%s, R = %g nm", r.areaFormula.c_str(), o.indenterRadius * 1e9);
  row("A", r.A * 1e18, "nm^2", buf);
  row("E_r", r.Er / 1e9, "GPa", "sqrt(pi)/2 S / sqrt(A) (eq. 5.5)");
  std::snprintf(buf, sizeof buf, "nu_s = %g; indenter E_i = %g GPa, nu_i = %g", o.sampleNu,
                o.indenterE / 1e9, o.indenterNu);
  row("E_s", r.Es / 1e9, "GPa", buf);
  row("H", r.H / 1e9, "GPa", "P_max / A (eq. 5.6)");
}

// A ph.csv next to no summary.json (or one that does not name it) is from an interrupted or
// running run, or left over from an earlier one: never analysed as a result.
void requireFinishedRun(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path csv(path), marker = csv.parent_path() / "summary.json";
  std::ifstream in(marker);
  if (!in)
    throw std::runtime_error("'" + path + "' is not part of a finished run: no " + marker.string() +
                             " (the run is incomplete: interrupted or still running; "
                             "--any-file analyses it anyway)");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string summary = ss.str();
  const auto files = summary.find("\"files\":");
  if (files != std::string::npos &&
      summary.find(jsonString(csv.filename().string()), files) > summary.find(']', files))
    throw std::runtime_error("'" + path + "' is not a file of the finished run in " +
                             marker.string() + " (left over from another run?)");
}

} // namespace

int main(int argc, char** argv) {
  try {
    const Cli cli = parseArgs(argc, argv);
    if (cli.help) {
      std::fputs(usage, stdout);
      return 0;
    }
    if (!cli.anyFile) requireFinishedRun(cli.path);
    const auto result = spall::analysis::analyze(spall::analysis::readPhCsv(cli.path), cli.options);
    if (cli.json)
      printJson(cli, result);
    else
      printTable(cli, result);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "spall-analyze: error: %s\n", e.what());
    return 1;
  }
}
