#include "tests/fuzz/fuzz_input.hpp"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <system_error>

namespace sidestep::fuzz {

namespace {

/// Never destroyed, so the exit handler that removes the directory can still name it.
const std::filesystem::path* const g_dir = [] {
  const char* tmp = std::getenv("TMPDIR");
  const std::filesystem::path base = tmp && *tmp ? tmp : std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
  auto* d = new std::filesystem::path(base /
                                      ("sidestep-fuzz-" + std::to_string(::getpid())));
  std::filesystem::create_directories(*d);
  std::atexit([] {
    std::error_code ec;
    std::filesystem::remove_all(*g_dir, ec);
  });
  return d;
}();

}  // namespace

std::filesystem::path scratch_dir() { return *g_dir; }

std::filesystem::path scratch_file(const std::string& name, const std::string& text) {
  const std::filesystem::path p = *g_dir / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
  return p;
}

}  // namespace sidestep::fuzz
