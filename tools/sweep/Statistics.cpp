#include "Statistics.hpp"
#include "SweepRun.hpp"
#include "ThesisTable61.hpp"
#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include "spall/Version.hpp"
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace spall::sweep {
namespace {

std::string fmt(double x, const char* f = "%.4g") {
  char buf[40];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

std::string exact(double x) {
  return fmt(x, "%.17g");
}

Stat statistics(const std::vector<double>& v) {
  Stat s;
  s.n = v.size();
  if (v.empty()) return s;
  double sum = 0;
  s.min = s.max = v.front();
  for (double x : v) sum += x, s.min = std::min(s.min, x), s.max = std::max(s.max, x);
  s.mean = sum / static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.std = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return s;
}

struct Reference {
  std::string name, kind, source;
  double eMin, eMax, hMin, hMax;
};

std::vector<Reference> thesisTable() {
  std::vector<Reference> out;
  std::istringstream in(kThesisTable61);
  bool header = true;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> f;
    std::istringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    out.push_back({f.at(0), f.at(1), f.at(6), std::stod(f.at(2)), std::stod(f.at(3)),
                   std::stod(f.at(4)), std::stod(f.at(5))});
  }
  return out;
}

std::string range(double lo, double hi) {
  return lo == hi ? fmt(lo) : fmt(lo) + " - " + fmt(hi);
}

std::string cell(const Stat& st, const Quantity& q) {
  if (st.n == 0) return "-";
  return fmt(st.mean * q.scale) + " ± " + fmt(st.std * q.scale) + " [" + fmt(st.min * q.scale) +
         ", " + fmt(st.max * q.scale) + "]";
}

std::size_t quantityIndex(const std::string& key) {
  for (std::size_t k = 0; k < quantities().size(); ++k)
    if (key == quantities()[k].key) return k;
  throw std::logic_error("no quantity " + key);
}

// Table 6.1 layout: one row of sweep ranges (of the group means) per P_max, then the thesis's
// model range and the experiments.
std::string comparison(const Sweep& s, const std::vector<Group>& groups) {
  const std::size_t iE = quantityIndex("E_s_Pa"), iH = quantityIndex("H_Pa");
  const auto ga = s.groupAxes();
  std::size_t loadCol = ga.size();
  for (std::size_t k = 0; k < ga.size(); ++k)
    if (s.axes[ga[k]].key == "indenter_load.p_max") loadCol = k;
  std::vector<std::string> order;
  std::map<std::string, std::vector<const Group*>> byLoad;
  for (const auto& g : groups) {
    const std::string load = loadCol < ga.size() ? g.values[loadCol] : "";
    if (!byLoad.count(load)) order.push_back(load);
    byLoad[load].push_back(&g);
  }
  std::string md = "| References | Elastic modulus E_s (GPa) | Hardness H (GPa) |\n"
                   "|---|---|---|\n";
  for (const auto& load : order) {
    double e0 = INFINITY, e1 = -INFINITY, h0 = INFINITY, h1 = -INFINITY;
    for (const Group* g : byLoad[load]) {
      if (g->stats[iE].n)
        e0 = std::min(e0, g->stats[iE].mean), e1 = std::max(e1, g->stats[iE].mean);
      if (g->stats[iH].n)
        h0 = std::min(h0, g->stats[iH].mean), h1 = std::max(h1, g->stats[iH].mean);
    }
    md += "| **This sweep**" +
          (load.empty() ? std::string() : ", P_max = " + fmt(std::stod(load) * 1e3) + " mN") +
          " (range of the means) | " + (e0 <= e1 ? range(e0 * 1e-9, e1 * 1e-9) : "-") + " | " +
          (h0 <= h1 ? range(h0 * 1e-9, h1 * 1e-9) : "-") + " |\n";
  }
  std::string sources;
  for (const auto& r : thesisTable()) {
    md += "| " + r.name + " | " + range(r.eMin, r.eMax) + " | " + range(r.hMin, r.hMax) + " |\n";
    sources += (sources.empty() ? "" : "; ") + r.name + ": " + r.source;
  }
  return md + "\nSources: " + sources + ".\n";
}

} // namespace

const std::vector<Quantity>& quantities() {
  static const std::vector<Quantity> q{{"E_r_Pa", "E_r", "GPa", 1e-9},
                                       {"E_s_Pa", "E_s", "GPa", 1e-9},
                                       {"H_Pa", "H", "GPa", 1e-9},
                                       {"h_max_m", "h_max", "nm", 1e9},
                                       {"broken_bonds", "broken bonds", "", 1}};
  return q;
}

std::vector<RunResult> readResults(const Sweep& s) {
  namespace pt = boost::property_tree;
  std::vector<RunResult> out;
  for (const auto& r : s.runs) {
    if (!isFinished(s, r)) continue;
    const std::string file = (fs::path(runDirectory(s, r)) / "summary.json").string();
    pt::ptree tree;
    try {
      pt::read_json(file, tree);
    } catch (const pt::json_parser_error& e) {
      throw ConfigError(file + ": not readable JSON (" + e.message() + ")");
    }
    RunResult res{r.index, {}};
    for (const auto& q : quantities()) {
      const auto v = tree.get_optional<std::string>(q.key);
      if (v && *v != "null")
        res.values.push_back(std::stod(*v));
      else
        res.values.emplace_back();
    }
    out.push_back(std::move(res));
  }
  return out;
}

std::vector<Group> aggregate(const Sweep& s, const std::vector<RunResult>& results) {
  const auto ga = s.groupAxes();
  std::vector<Group> groups;
  std::map<std::vector<std::string>, std::size_t> index;
  for (const auto& r : s.runs) { // groups in run order, also those without a finished run
    std::vector<std::string> key;
    for (std::size_t a : ga) key.push_back(r.values[a]);
    if (index.emplace(key, groups.size()).second) groups.push_back({key, {}, {}});
  }
  std::vector<std::vector<std::vector<double>>> samples(
      groups.size(), std::vector<std::vector<double>>(quantities().size()));
  for (const auto& res : results) {
    std::vector<std::string> key;
    for (std::size_t a : ga) key.push_back(s.runs[res.run].values[a]);
    const std::size_t g = index.at(key);
    groups[g].runs.push_back(res.run);
    for (std::size_t q = 0; q < quantities().size(); ++q)
      if (res.values[q]) samples[g][q].push_back(*res.values[q]);
  }
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (const auto& v : samples[g]) groups[g].stats.push_back(statistics(v));
  return groups;
}

void writeTables(const Sweep& s, const std::vector<RunResult>& results,
                 const std::vector<Group>& groups) {
  const fs::path dir = s.output;
  const auto ga = s.groupAxes();
  std::string axisHeader;
  for (const auto& a : s.axes) axisHeader += a.label + ",";

  std::string runs = "run," + axisHeader;
  for (const auto& q : quantities())
    runs += std::string(q.key) + (&q == &quantities().back() ? "\n" : ",");
  for (const auto& res : results) {
    const RunSpec& r = s.runs[res.run];
    runs += r.name + ",";
    for (const auto& v : r.values) runs += v + ",";
    for (std::size_t q = 0; q < res.values.size(); ++q)
      runs +=
          (res.values[q] ? exact(*res.values[q]) : "") + (q + 1 < res.values.size() ? "," : "\n");
  }
  writeFileAtomically((dir / "runs.csv").string(), runs);

  std::string csv, groupHeader;
  for (std::size_t a : ga) groupHeader += s.axes[a].label + ",";
  csv = groupHeader + "runs";
  for (const auto& q : quantities())
    for (const char* f : {"n", "mean", "std", "min", "max"})
      csv += std::string(",") + q.key + "_" + f;
  csv += "\n";
  for (const auto& g : groups) {
    for (const auto& v : g.values) csv += v + ",";
    csv += std::to_string(g.runs.size());
    for (const auto& st : g.stats) {
      csv += "," + std::to_string(st.n);
      for (double x : {st.mean, st.std, st.min, st.max}) {
        csv += ',';
        if (st.n) csv += exact(x);
      }
    }
    csv += "\n";
  }
  writeFileAtomically((dir / "aggregate.csv").string(), csv);

  std::string md = "# Sweep `" + fs::path(s.file).filename().string() + "`\n\n" +
                   fs::path(s.executable).filename().string() +
                   (s.preset.empty() ? "" : " --preset " + s.preset) +
                   (s.scene.empty() ? "" : " " + s.scene) + ", " + std::to_string(results.size()) +
                   " of " + std::to_string(s.runs.size()) + " runs finished, version " + kGitHash +
                   ".\n\n## Comparison with thesis Table 6.1\n\n" + comparison(s, groups) +
                   "\n## Per group: mean ± std [min, max]\n\n|";
  for (std::size_t a : ga) md += " " + s.axes[a].label + " |";
  md += " n |";
  for (const auto& q : quantities())
    md += std::string(" ") + q.label + (*q.unit ? std::string(" (") + q.unit + ")" : "") + " |";
  md += "\n|";
  for (std::size_t k = 0; k < ga.size() + 1 + quantities().size(); ++k) md += "---|";
  md += "\n";
  for (const auto& g : groups) {
    md += "|";
    for (const auto& v : g.values) md += " " + v + " |";
    md += " " + std::to_string(g.runs.size()) + " |";
    for (std::size_t q = 0; q < quantities().size(); ++q)
      md += " " + cell(g.stats[q], quantities()[q]) + " |";
    md += "\n";
  }
  writeFileAtomically((dir / "table.md").string(), md);
}

} // namespace spall::sweep
