#pragma once
/// Runs build/sidestep from the source directory, for the CLI tests.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace sidestep::testing {

inline const std::filesystem::path kSidestepBinary = std::filesystem::path(SIDESTEP_BINARY_DIR) / "sidestep";

/// Runs `build/sidestep ARGS` with stdout and stderr to LOG_DIR/log.txt; returns the exit code.
inline int run_cli(const std::string& args, const std::filesystem::path& log_dir) {
  REQUIRE(std::filesystem::is_regular_file(kSidestepBinary));  // the sidestep target is built with the tests
  const std::string cmd = "cd '" + std::string(SIDESTEP_SOURCE_DIR) + "' && '" + kSidestepBinary.string() + "' " +
                          args + " >'" + (log_dir / "log.txt").string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace sidestep::testing
