#pragma once
/// Shared by the fuzz harnesses: an input's parts, and scratch files for readers that take
/// a path. A harness returns 0 for accepted input and for InputError (bad input is expected);
/// any other exception escapes, and both libFuzzer and tests/fuzz/driver.cpp report it.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace sidestep::fuzz {

/// The input split at lines "#--" (a part per file of a multi-file format; missing parts are "").
inline std::vector<std::string> parts(const std::uint8_t* data, std::size_t size, std::size_t count) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> out;
  std::size_t start = 0;
  while (out.size() + 1 < count) {
    const std::size_t at = text.find("\n#--\n", start);
    if (at == std::string_view::npos) break;
    out.emplace_back(text.substr(start, at + 1 - start));
    start = at + 5;
  }
  out.emplace_back(text.substr(std::min(start, text.size())));
  out.resize(count);
  return out;
}

/// A scratch directory of this process (under $TMPDIR, else /dev/shm or /tmp), removed at exit.
std::filesystem::path scratch_dir();

/// Writes `text` to scratch_dir()/name and returns the path.
std::filesystem::path scratch_file(const std::string& name, const std::string& text);

}  // namespace sidestep::fuzz
