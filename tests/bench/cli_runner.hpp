#pragma once
/// Running build/sidestep from a test: its exit code, and its stdout and stderr in a file.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace sidestep::testing {

inline const std::filesystem::path kSidestepBinary = std::filesystem::path(SIDESTEP_BINARY_DIR) / "sidestep";

/// Runs `build/sidestep ARGS` in the source directory with stdout and stderr to
/// LOG_DIR/log.txt, killed after `timeout_s` seconds (exit 124 then); returns the exit code.
inline int run_cli(const std::string& args, const std::filesystem::path& log_dir, int timeout_s = 0) {
  REQUIRE(std::filesystem::is_regular_file(kSidestepBinary));  // test_bench depends on the sidestep target
  const std::string limit = timeout_s > 0 ? "timeout -s KILL " + std::to_string(timeout_s) + " " : "";
  const std::string cmd = "cd '" + std::string(SIDESTEP_SOURCE_DIR) + "' && " + limit + "'" +
                          kSidestepBinary.string() + "' " + args + " >'" + (log_dir / "log.txt").string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace sidestep::testing
