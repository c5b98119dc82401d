#pragma once
// The command-line parser of every spall executable (the scene executables through
// scenes/CommandLine, spall-analyze directly): Boost.Program_options stays behind this one
// library, its errors become one ConfigError line, and guardedMain turns errors into one stderr
// line and a non-zero exit.
#include <boost/program_options.hpp>
#include <functional>
#include <string>

namespace spall::cli {

namespace po = boost::program_options;

// Parses argv against `options`; arguments that are not options are collected, in order, under
// the name `positional` (read them as std::vector<std::string>). Throws ConfigError ("... (see
// --help)") for an unknown option (an abbreviation too: options are given in full), a missing or
// malformed value.
po::variables_map parse(int argc, char** argv, const po::options_description& options,
                        const std::string& positional);

// The positional arguments collected by parse() (empty if none).
std::vector<std::string> positionals(const po::variables_map& vm, const std::string& positional);

// Runs body() and turns errors into one line on stderr, "<exe>: error: ..." and exit code 1
// (ConfigError, RunError), or "<exe>: internal error: ..." and 2 (anything else).
int guardedMain(const char* exe, const std::function<int()>& body);

} // namespace spall::cli
