#pragma once
// Scene configuration: INI files ("[section]" headers, "key = value", ';' or '#' comments) plus
// "--set section.key=value" overrides. Every value is read through a typed getter that checks it
// and records the value used; keys nobody read are reported as unknown (a typo must not be
// silently ignored). All errors are ConfigError with one line naming the origin (file:line).
#include "core/BodyGroups.hpp"
#include "core/Types.hpp"
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace spall {

struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool loOpen = false, hiOpen = false;
  static Range any() { return {}; }
  static Range positive() { return {0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range nonNegative() { return {0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range halfOpen(double a, double b) { return {a, b, false, true}; } // [a, b)
  bool contains(double x) const;
  std::string describe() const;
};

class Config {
public:
  static Config fromFile(const std::string& path);
  static Config fromString(const std::string& text, const std::string& origin);
  // "section.key=value"; later assignments win.
  void set(const std::string& assignment, const std::string& origin = "--set");
  void setValue(const std::string& key, const std::string& value, const std::string& origin);
  void merge(const Config& other);

  bool has(const std::string& key) const { return entries_.count(key) != 0; }
  // The text given for key ("" if none), without marking it used.
  std::string value(const std::string& key) const;
  // Where key was given, e.g. "scene.ini:12" or "--set" ("" if not given).
  std::string origin(const std::string& key) const;
  // Moves every key of [from] to [to] (an old section name kept working), replacing the same key
  // of [to]; errors name both keys.
  void renameSection(const std::string& from, const std::string& to);
  // Every key given (file, preset, --set, ...) with its value: the input a checkpoint stores.
  std::vector<std::pair<std::string, std::string>> given() const;
  bool hasSection(const std::string& section) const;
  // Section names that start with prefix, e.g. "material." -> {"material.0", ...}, sorted.
  std::vector<std::string> sectionsWithPrefix(const std::string& prefix) const;
  // Keys of one section without the section name ("axes" -> {"lattice.porosity", ...}), sorted.
  std::vector<std::string> keysInSection(const std::string& section) const;

  double real(const std::string& key, double def, Range r, const std::string& doc);
  double requiredReal(const std::string& key, Range r, const std::string& doc);
  std::int64_t integer(const std::string& key, std::int64_t def, Range r, const std::string& doc);
  bool boolean(const std::string& key, bool def, const std::string& doc);
  std::string text(const std::string& key, const std::string& def, const std::string& doc);
  std::string choice(const std::string& key, const std::string& def,
                     const std::vector<std::string>& options, const std::string& doc);
  Vec3 vec3(const std::string& key, const Vec3& def, const std::string& doc);
  // Whitespace- or comma-separated words.
  std::vector<std::string> words(const std::string& key, const std::string& def,
                                 const std::string& doc);
  // A number or the word "auto" (returns nullopt for auto).
  std::optional<double> realOrAuto(const std::string& key, Range r, const std::string& doc);
  // A body group declared in `groups`, by name.
  GroupId group(const std::string& key, const std::string& def, const BodyGroups& groups,
                const std::string& doc);
  // Body groups by name (words, or "all"); the result is indexed by GroupId: 1 for a named group.
  std::vector<std::uint8_t> groupSet(const std::string& key, const std::string& def,
                                     const BodyGroups& groups, const std::string& doc);

  // Throws for the first key that no getter has read.
  void checkAllUsed() const;
  // Effective parameters (value used for every key read, defaults included), sorted by key.
  const std::map<std::string, std::string>& effective() const { return effective_; }
  // The record of one parameter read, for --list-engines: what a getter was told.
  struct Doc {
    std::string key, def, doc;
    std::string type;                 // real, integer, boolean, text, choice, vec3, words, ...
    std::string range;                // e.g. "> 0" (numbers), empty if any value
    std::vector<std::string> choices; // choice; group and groups: the declared groups
    std::string unit;                 // the first "[...]" of doc, e.g. "m", "-"; empty if none
    bool required = false;
  };
  const std::vector<Doc>& docs() const { return docs_; }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

private:
  struct Entry {
    std::string value, origin;
    mutable bool used = false;
  };
  // Records the parameter (Doc) and returns its value if given.
  std::optional<std::string> take(const std::string& key, const std::string& def,
                                  const std::string& doc, const std::string& type,
                                  const std::string& range = "",
                                  const std::vector<std::string>& choices = {},
                                  bool required = false);
  std::map<std::string, Entry> entries_;
  std::map<std::string, std::string> effective_;
  std::vector<Doc> docs_;
};

// A view of one section: engine "bond_force" reads "bond_force.lambda" as p.choice("lambda", ...).
// Body-group keys are checked against the scene's declared groups (the defaults without a scene).
class Params {
public:
  Params(Config& c, std::string section, const BodyGroups* groups = nullptr)
      : c_(c), s_(std::move(section)), groups_(groups) {}
  Config& config() { return c_; }
  const std::string& section() const { return s_; }
  std::string key(const std::string& k) const { return s_ + "." + k; }
  double real(const std::string& k, double def, Range r, const std::string& doc) {
    return c_.real(key(k), def, r, doc);
  }
  double requiredReal(const std::string& k, Range r, const std::string& doc) {
    return c_.requiredReal(key(k), r, doc);
  }
  std::int64_t integer(const std::string& k, std::int64_t def, Range r, const std::string& doc) {
    return c_.integer(key(k), def, r, doc);
  }
  bool boolean(const std::string& k, bool def, const std::string& doc) {
    return c_.boolean(key(k), def, doc);
  }
  std::string text(const std::string& k, const std::string& def, const std::string& doc) {
    return c_.text(key(k), def, doc);
  }
  std::string choice(const std::string& k, const std::string& def,
                     const std::vector<std::string>& options, const std::string& doc) {
    return c_.choice(key(k), def, options, doc);
  }
  Vec3 vec3(const std::string& k, const Vec3& def, const std::string& doc) {
    return c_.vec3(key(k), def, doc);
  }
  std::vector<std::string> words(const std::string& k, const std::string& def,
                                 const std::string& doc) {
    return c_.words(key(k), def, doc);
  }
  std::optional<double> realOrAuto(const std::string& k, Range r, const std::string& doc) {
    return c_.realOrAuto(key(k), r, doc);
  }
  GroupId group(const std::string& k, const std::string& def, const std::string& doc) {
    return c_.group(key(k), def, groups(), doc);
  }
  std::vector<std::uint8_t> groupSet(const std::string& k, const std::string& def,
                                     const std::string& doc) {
    return c_.groupSet(key(k), def, groups(), doc);
  }
  // groupSet for a selection of the sample (fragments, a crater's surface): a tool group, named
  // or through "all", is refused.
  std::vector<std::uint8_t> sampleGroupSet(const std::string& k, const std::string& def,
                                           const std::string& doc);
  [[noreturn]] void fail(const std::string& k, const std::string& what) const {
    c_.fail(key(k), what);
  }

private:
  const BodyGroups& groups() const;
  Config& c_;
  std::string s_;
  const BodyGroups* groups_;
};

} // namespace spall
