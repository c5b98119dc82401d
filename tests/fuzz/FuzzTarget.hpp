#pragma once
// A fuzz target: one input in, no crash, hang, sanitizer report or exception other than the
// user-facing one the parser promises. Built as a libFuzzer target with clang
// (tools/fuzz.sh) or run by the bounded randomized driver (fuzz_driver.cpp, in ctest).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace spall::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// The input as a file (the readers under test take paths), one per process.
inline std::string asFile(const std::uint8_t* data, std::size_t size, const char* name) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("spall_fuzz_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

} // namespace spall::fuzz
