#pragma once
/// The one error type for a failed write (a read-only directory, a full disk, a path that
/// is a directory): not bad input. Its message names the path; the CLI prints it once and
/// exits with code 4. The require_* checks let a command fail before its first trial.
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "core/input_error.hpp"

namespace sidestep {

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// "PATH: key 'FLAG': MESSAGE", the InputError layout.
[[noreturn]] inline void throw_output_error(const std::filesystem::path& path, const std::string& flag,
                                            const std::string& message) {
  throw OutputError(describe_input_error(path.string(), 0, flag, message));
}

/// Creates `dir` if needed and proves a file can be created in it (then removes the probe).
inline void require_writable_dir(const std::filesystem::path& dir, const std::string& flag) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) {
    std::string message = "cannot create the directory";  // appends only: GCC 12 -Wrestrict
    if (ec) message.append(": ").append(ec.message());
    throw_output_error(dir, flag, message);
  }
  const std::filesystem::path probe = dir / ".sidestep-write-probe";
  const bool ok = static_cast<bool>(std::ofstream(probe, std::ios::binary | std::ios::app));
  std::filesystem::remove(probe, ec);
  if (!ok) throw_output_error(dir, flag, "directory is not writable");
}

/// Proves `file` can be written (opened for appending, so an existing file keeps its bytes;
/// a file created by the probe is removed again).
inline void require_writable_file(const std::filesystem::path& file, const std::string& flag) {
  if (std::filesystem::is_directory(file)) throw_output_error(file, flag, "is a directory, expected a file");
  const bool existed = std::filesystem::exists(file);
  const bool ok = static_cast<bool>(std::ofstream(file, std::ios::binary | std::ios::app));
  std::error_code ec;
  if (ok && !existed) std::filesystem::remove(file, ec);
  if (!ok) throw_output_error(file, flag, "cannot open for writing");
}

}  // namespace sidestep
