// spall-analyze: Oliver-Pharr analysis of a run's ph.csv (docs/model.md §10).
#include "analysis/OliverPharr.hpp"
#include "cli/Options.hpp"
#include "core/Error.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>

namespace {

using spall::ConfigError;
using spall::analysis::OliverPharrOptions;
using spall::analysis::OliverPharrResult;

constexpr const char* usage =
    "usage: spall-analyze ph.csv [options]\n"
    "\n"
    "Oliver-Pharr analysis of a load-depth curve (thesis 5.2). ph.csv needs the columns time (s),\n"
    "load (applied load, N) and depth (m). Unloading points with P >= fit-fraction P_max are\n"
    "fitted; --area printed is eq. 5.11 instead of the exact cap (eq. 5.7).\n"
    "ph.csv must belong to a finished run: its directory's summary.json (written last by the\n"
    "run) must name it; --any-file analyses a P-h file from anywhere else.";

struct Cli {
  std::string path;
  OliverPharrOptions options;
  bool json = false;
  bool help = false;
  bool anyFile = false;
};

// Shortest text that reads back to the same double.
std::string shortest(double x) {
  char buf[32];
  return {buf, std::to_chars(buf, buf + sizeof buf, x).ptr};
}

Cli parseArgs(int argc, char** argv) {
  namespace po = spall::cli::po;
  Cli cli;
  auto& o = cli.options;
  std::string area = "exact";
  // The analysis library's defaults, shown by --help.
  auto number = [](double& x) { return po::value(&x)->default_value(x, shortest(x)); };
  po::options_description desc("options");
  desc.add_options()("help,h", "print this help")("indenter-radius", number(o.indenterRadius),
                                                  "indenter radius [m]")(
      "fit-fraction", number(o.fitFraction),
      "fraction of P_max above which unloading points are fitted")("theta", number(o.theta),
                                                                   "h_c = h_max - theta P_max / S")(
      "area", po::value(&area)->default_value(area), "contact area: exact or printed")(
      "indenter-E", number(o.indenterE), "indenter modulus [Pa] (inf: rigid)")(
      "indenter-nu", number(o.indenterNu),
      "indenter Poisson ratio")("sample-nu", number(o.sampleNu), "sample Poisson ratio")(
      "json", "print a JSON object in SI units instead of the table")(
      "any-file", "analyse a P-h file that is not part of a finished run");
  const auto vm = spall::cli::parse(argc, argv, desc, "file");
  if (vm.count("help")) {
    std::cout << usage << "\n\n" << desc;
    cli.help = true;
    return cli;
  }
  cli.json = vm.count("json") != 0;
  cli.anyFile = vm.count("any-file") != 0;
  if (area == "exact")
    o.area = OliverPharrOptions::Area::ExactCap;
  else if (area == "printed")
    o.area = OliverPharrOptions::Area::Printed;
  else
    throw ConfigError("invalid value '" + area + "' for --area (use exact or printed)");
  const auto files = spall::cli::positionals(vm, "file");
  if (files.empty())
    throw ConfigError("no input file (usage: spall-analyze ph.csv [options], see --help)");
  if (files.size() > 1)
    throw ConfigError("more than one input file ('" + files[0] + "', '" + files[1] + "')");
  cli.path = files[0];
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

// JSON has no infinity (a rigid indenter), so non-finite values are null.
std::string jsonNumber(double x) {
  return std::isfinite(x) ? shortest(x) : "null";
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
    throw ConfigError("'" + path + "' is not part of a finished run: no " + marker.string() +
                      " (the run is incomplete: interrupted or still running; "
                      "--any-file analyses it anyway)");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string summary = ss.str();
  const auto files = summary.find("\"files\":");
  if (files != std::string::npos &&
      summary.find(jsonString(csv.filename().string()), files) > summary.find(']', files))
    throw ConfigError("'" + path + "' is not a file of the finished run in " + marker.string() +
                      " (left over from another run?)");
}

} // namespace

int main(int argc, char** argv) {
  return spall::cli::guardedMain("spall-analyze", [&] {
    const Cli cli = parseArgs(argc, argv);
    if (cli.help) return 0;
    if (!cli.anyFile) requireFinishedRun(cli.path);
    try {
      const auto curve = spall::analysis::readPhCsv(cli.path);
      const auto result = spall::analysis::analyze(curve, cli.options);
      cli.json ? printJson(cli, result) : printTable(cli, result);
    } catch (const spall::analysis::AnalysisError& e) {
      throw ConfigError(e.what()); // a file that cannot be analysed: bad input
    }
    return 0;
  });
}
