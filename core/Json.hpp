#pragma once
// Minimal JSON text building for summary files (no JSON library in the dependency set).
#include <map>
#include <string>
#include <vector>

namespace spall::json {

std::string quote(const std::string& s);
std::string number(double x); // round-trip precision; non-finite -> null
std::string object(const std::map<std::string, std::string>& members); // values are JSON text
std::string array(const std::vector<std::string>& items);

} // namespace spall::json
