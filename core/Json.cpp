#include "core/Json.hpp"
#include <cmath>
#include <cstdio>

namespace spall::json {

std::string quote(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    switch (c) {
    case '"':
      o += "\\\"";
      break;
    case '\\':
      o += "\\\\";
      break;
    case '\n':
      o += "\\n";
      break;
    case '\t':
      o += "\\t";
      break;
    default:
      if (static_cast<unsigned char>(c) < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", c);
        o += buf;
      } else {
        o += c;
      }
    }
  }
  return o + "\"";
}

std::string number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string object(const std::map<std::string, std::string>& members) {
  std::string o = "{";
  bool first = true;
  for (const auto& [k, v] : members) {
    std::string value = v; // indent nested objects one level deeper
    for (std::size_t at = value.find('\n'); at != std::string::npos; at = value.find('\n', at + 3))
      value.replace(at, 1, "\n  ");
    o += (first ? "\n  " : ",\n  ") + quote(k) + ": " + value;
    first = false;
  }
  return o + (first ? "}" : "\n}");
}

std::string array(const std::vector<std::string>& items) {
  std::string o = "[";
  for (std::size_t k = 0; k < items.size(); ++k) o += (k ? ", " : "") + items[k];
  return o + "]";
}

} // namespace spall::json
