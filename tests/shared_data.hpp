#pragma once
/// Locating ../shared (real recordings, the paper) for tests that use it.
/// A user's clone has no ../shared: such tests must SKIP with a message, never fail.
#include <filesystem>
#include <optional>

namespace sidestep::testing {

/// The shared/ folder beside the repository, or nullopt when it is absent.
/// SIDESTEP_SHARED_DIR in the environment overrides the default ../shared.
inline std::optional<std::filesystem::path> shared_dir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("SIDESTEP_SHARED_DIR")) {
    if (fs::is_directory(env)) return fs::path(env);
    return std::nullopt;
  }
  const fs::path p = fs::path(SIDESTEP_SOURCE_DIR) / ".." / "shared";
  if (fs::is_directory(p)) return fs::weakly_canonical(p);
  return std::nullopt;
}

}  // namespace sidestep::testing
