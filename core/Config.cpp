#include "core/Config.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace spall {

namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::string numberText(double x) {
  std::ostringstream o;
  o.precision(12);
  o << x;
  return o.str();
}

bool parseDouble(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s.c_str(), &end);
  return errno == 0 && end == s.c_str() + s.size() && std::isfinite(out);
}
} // namespace

bool Range::contains(double x) const {
  return (loOpen ? x > lo : x >= lo) && (hiOpen ? x < hi : x <= hi);
}

std::string Range::describe() const {
  const bool lowInf = std::isinf(lo), highInf = std::isinf(hi);
  if (!lowInf && highInf) return std::string(loOpen ? "> " : ">= ") + numberText(lo);
  if (lowInf && !highInf) return std::string(hiOpen ? "< " : "<= ") + numberText(hi);
  return std::string("in ") + (loOpen ? "(" : "[") + numberText(lo) + ", " + numberText(hi) +
         (hiOpen ? ")" : "]");
}

Config Config::fromFile(const std::string& path) {
  std::ifstream in(path);
  std::error_code ec; // a directory opens, then reads as an empty scene
  if (!in || std::filesystem::is_directory(path, ec))
    throw ConfigError("cannot read scene file '" + path + "'" +
                      (std::filesystem::is_directory(path, ec) ? " (a directory)" : ""));
  std::stringstream ss;
  ss << in.rdbuf();
  return fromString(ss.str(), path);
}

Config Config::fromString(const std::string& text, const std::string& origin) {
  Config c;
  std::istringstream in(text);
  std::string line, section;
  std::map<std::string, std::string> seen; // section or key -> where it first appeared
  auto once = [&seen](const std::string& name, const std::string& what, const std::string& where) {
    const auto [it, fresh] = seen.emplace(name, where);
    if (!fresh) throw ConfigError(where + ": " + what + " (first at " + it->second + ")");
  };
  for (int n = 1; std::getline(in, line); ++n) {
    const auto cut = line.find_first_of(";#");
    line = trim(cut == std::string::npos ? line : line.substr(0, cut));
    const std::string where = origin + ":" + std::to_string(n);
    if (line.empty()) continue;
    if (line.front() == '[') {
      if (line.back() != ']' || line.size() < 3)
        throw ConfigError(where + ": malformed section header '" + line + "'");
      section = trim(line.substr(1, line.size() - 2));
      if (section.empty() || section.find_first_of("[]=") != std::string::npos)
        throw ConfigError(where + ": malformed section header '" + line + "'");
      once("[" + section + "]", "duplicate section [" + section + "]", where);
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      throw ConfigError(where + ": expected 'key = value', got '" + line + "'");
    if (section.empty()) throw ConfigError(where + ": key outside any [section]");
    const std::string key = trim(line.substr(0, eq));
    if (key.empty()) throw ConfigError(where + ": empty key");
    once(section + "." + key, "duplicate key '" + section + "." + key + "'", where);
    c.setValue(section + "." + key, trim(line.substr(eq + 1)), where);
  }
  return c;
}

void Config::set(const std::string& assignment, const std::string& origin) {
  const auto eq = assignment.find('=');
  const std::string key = trim(assignment.substr(0, eq));
  if (eq == std::string::npos || key.find('.') == std::string::npos || key.front() == '.' ||
      key.back() == '.')
    throw ConfigError(origin + ": expected section.key=value, got '" + assignment + "'");
  setValue(key, trim(assignment.substr(eq + 1)), origin);
}

void Config::setValue(const std::string& key, const std::string& value, const std::string& origin) {
  entries_[key] = Entry{value, origin};
}

void Config::merge(const Config& other) {
  for (const auto& [k, e] : other.entries_) entries_[k] = Entry{e.value, e.origin};
}

std::string Config::value(const std::string& key) const {
  const auto it = entries_.find(key);
  return it == entries_.end() ? "" : it->second.value;
}

std::string Config::origin(const std::string& key) const {
  const auto it = entries_.find(key);
  return it == entries_.end() ? "" : it->second.origin;
}

void Config::renameSection(const std::string& from, const std::string& to) {
  const std::string prefix = from + ".";
  for (auto it = entries_.lower_bound(prefix);
       it != entries_.end() && it->first.rfind(prefix, 0) == 0;) {
    const std::string key = it->first.substr(prefix.size());
    Entry e = it->second;
    e.origin += " (" + it->first + ", now " + to + "." + key + ")";
    entries_[to + "." + key] = e; // the old name's value wins: a --set of the old key works
    it = entries_.erase(it);
  }
}

std::vector<std::pair<std::string, std::string>> Config::given() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [k, e] : entries_) out.emplace_back(k, e.value);
  return out;
}

bool Config::hasSection(const std::string& section) const {
  const auto it = entries_.lower_bound(section + ".");
  return it != entries_.end() && it->first.rfind(section + ".", 0) == 0;
}

std::vector<std::string> Config::sectionsWithPrefix(const std::string& prefix) const {
  std::vector<std::string> out;
  for (const auto& [k, e] : entries_) {
    if (k.rfind(prefix, 0) != 0) continue;
    const std::string s = k.substr(0, k.rfind('.'));
    if (s.size() > prefix.size() && (out.empty() || out.back() != s)) out.push_back(s);
  }
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::string> Config::keysInSection(const std::string& section) const {
  const std::string prefix = section + ".";
  std::vector<std::string> out;
  for (auto it = entries_.lower_bound(prefix); it != entries_.end(); ++it) {
    if (it->first.rfind(prefix, 0) != 0) break;
    out.push_back(it->first.substr(prefix.size()));
  }
  return out;
}

void Config::fail(const std::string& key, const std::string& what) const {
  const std::string where = origin(key);
  throw ConfigError((where.empty() ? "" : where + ": ") + key + ": " + what);
}

namespace {
// Units are written in the doc text as "[m]", "[N/m]", "[-]": the first bracket.
std::string unitOf(const std::string& doc) {
  const auto open = doc.find('[');
  const auto close = doc.find(']', open);
  if (open == std::string::npos || close == std::string::npos) return "";
  return doc.substr(open + 1, close - open - 1);
}

std::string rangeText(const Range& r) {
  return std::isinf(r.lo) && std::isinf(r.hi) ? "" : r.describe();
}
} // namespace

std::optional<std::string> Config::take(const std::string& key, const std::string& def,
                                        const std::string& doc, const std::string& type,
                                        const std::string& range,
                                        const std::vector<std::string>& choices, bool required) {
  docs_.push_back({key, def, doc, type, range, choices, unitOf(doc), required});
  const auto it = entries_.find(key);
  if (it == entries_.end()) {
    effective_[key] = def;
    return std::nullopt;
  }
  it->second.used = true;
  effective_[key] = it->second.value;
  return it->second.value;
}

double Config::real(const std::string& key, double def, Range r, const std::string& doc) {
  const auto v = take(key, numberText(def), doc, "real", rangeText(r));
  if (!v) return def;
  double x;
  if (!parseDouble(*v, x)) fail(key, "'" + *v + "' is not a number");
  if (!r.contains(x)) fail(key, *v + " is out of range (must be " + r.describe() + ")");
  return x;
}

double Config::requiredReal(const std::string& key, Range r, const std::string& doc) {
  if (!has(key)) {
    take(key, "", doc, "real", rangeText(r), {}, true);
    throw ConfigError(key + ": required value missing (" + doc + ")");
  }
  return real(key, 0, r, doc);
}

std::int64_t Config::integer(const std::string& key, std::int64_t def, Range r,
                             const std::string& doc) {
  const auto v = take(key, std::to_string(def), doc, "integer", rangeText(r));
  if (!v) return def;
  char* end = nullptr;
  errno = 0;
  const long long x = std::strtoll(v->c_str(), &end, 10);
  if (v->empty() || errno != 0 || end != v->c_str() + v->size())
    fail(key, "'" + *v + "' is not an integer");
  if (!r.contains(static_cast<double>(x)))
    fail(key, *v + " is out of range (must be " + r.describe() + ")");
  return x;
}

bool Config::boolean(const std::string& key, bool def, const std::string& doc) {
  const auto v = take(key, def ? "true" : "false", doc, "boolean");
  if (!v) return def;
  if (*v == "true" || *v == "yes" || *v == "1" || *v == "on") return true;
  if (*v == "false" || *v == "no" || *v == "0" || *v == "off") return false;
  fail(key, "'" + *v + "' is not a boolean (use true or false)");
}

std::string Config::text(const std::string& key, const std::string& def, const std::string& doc) {
  return take(key, def, doc, "text").value_or(def);
}

std::string Config::choice(const std::string& key, const std::string& def,
                           const std::vector<std::string>& options, const std::string& doc) {
  const std::string v = take(key, def, doc, "choice", "", options).value_or(def);
  if (std::find(options.begin(), options.end(), v) == options.end()) {
    std::string list;
    for (const auto& o : options) list += (list.empty() ? "" : ", ") + o;
    fail(key, "'" + v + "' is not one of: " + list);
  }
  return v;
}

namespace {
std::vector<std::string> splitWords(std::string v) {
  std::replace(v.begin(), v.end(), ',', ' ');
  std::istringstream in(v);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}
} // namespace

std::vector<std::string> Config::words(const std::string& key, const std::string& def,
                                       const std::string& doc) {
  return splitWords(take(key, def, doc, "words").value_or(def));
}

GroupId Config::group(const std::string& key, const std::string& def, const BodyGroups& groups,
                      const std::string& doc) {
  const std::string v = take(key, def, doc, "group", "", groups.names()).value_or(def);
  const auto g = groups.find(v);
  if (!g) fail(key, groups.unknown(v));
  return *g;
}

std::vector<std::uint8_t> Config::groupSet(const std::string& key, const std::string& def,
                                           const BodyGroups& groups, const std::string& doc) {
  std::vector<std::uint8_t> in(groups.size(), 0);
  for (const auto& w :
       splitWords(take(key, def, doc, "groups", "", groups.names()).value_or(def))) {
    if (w == "all") {
      std::fill(in.begin(), in.end(), 1);
      continue;
    }
    const auto g = groups.find(w);
    if (!g) fail(key, groups.unknown(w));
    in[*g] = 1;
  }
  return in;
}

std::vector<std::uint8_t> Params::sampleGroupSet(const std::string& k, const std::string& def,
                                                 const std::string& doc) {
  auto in = groupSet(k, def, doc);
  const BodyGroups& g = groups();
  for (std::size_t n = 0; n < in.size(); ++n)
    if (in[n] && g.isTool(static_cast<GroupId>(n)))
      fail(k, "selects the tool group '" + g.name(static_cast<GroupId>(n)) +
                  "' (groups.tools); the sample is made of groups.particles: name those");
  return in;
}

const BodyGroups& Params::groups() const {
  static const BodyGroups defaults;
  return groups_ ? *groups_ : defaults;
}

Vec3 Config::vec3(const std::string& key, const Vec3& def, const std::string& doc) {
  const std::string defText =
      numberText(def.x()) + " " + numberText(def.y()) + " " + numberText(def.z());
  const auto w = splitWords(take(key, defText, doc, "vec3").value_or(defText));
  Vec3 out;
  if (w.size() != 3) fail(key, "expected three numbers 'x y z'");
  for (int k = 0; k < 3; ++k)
    if (!parseDouble(w[k], out[k])) fail(key, "'" + w[k] + "' is not a number");
  return out;
}

std::optional<double> Config::realOrAuto(const std::string& key, Range r, const std::string& doc) {
  const auto v = take(key, "auto", doc, "real_or_auto", rangeText(r));
  if (!v || *v == "auto") return std::nullopt;
  double x;
  if (!parseDouble(*v, x)) fail(key, "'" + *v + "' is not a number or auto");
  if (!r.contains(x)) fail(key, *v + " is out of range (must be " + r.describe() + ")");
  return x;
}

void Config::checkAllUsed() const {
  for (const auto& [k, e] : entries_)
    if (!e.used)
      throw ConfigError(e.origin + ": unknown key '" + k +
                        "' (misspelt, or an engine that is not in engines.list?)");
}

} // namespace spall
