#include "cli/Options.hpp"
#include "core/Error.hpp"
#include <iostream>

namespace spall::cli {

po::variables_map parse(int argc, char** argv, const po::options_description& options,
                        const std::string& positional) {
  po::options_description all;
  all.add(options).add_options()(positional.c_str(), po::value<std::vector<std::string>>(), "");
  po::positional_options_description pos;
  pos.add(positional.c_str(), -1);
  po::variables_map vm;
  // No guessing: Boost would take a prefix ('--over', '--thread') for the option it starts.
  const int style = po::command_line_style::default_style & ~po::command_line_style::allow_guessing;
  try {
    po::store(po::command_line_parser(argc, argv).options(all).positional(pos).style(style).run(),
              vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw ConfigError(std::string(e.what()) + " (see --help)");
  }
  return vm;
}

std::vector<std::string> positionals(const po::variables_map& vm, const std::string& positional) {
  return vm.count(positional) ? vm[positional].as<std::vector<std::string>>()
                              : std::vector<std::string>{};
}

int guardedMain(const char* exe, const std::function<int()>& body) {
  try {
    return body();
  } catch (const ConfigError& e) {
    std::cerr << exe << ": error: " << e.what() << "\n";
    return 1;
  } catch (const RunError& e) {
    std::cerr << exe << ": run failed: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << exe << ": internal error: " << e.what() << "\n";
    return 2;
  }
}

} // namespace spall::cli
