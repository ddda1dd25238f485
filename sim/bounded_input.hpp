#pragma once
/// Readers' guards against inputs that would exhaust memory, stack or time (core/limits.hpp):
/// whole-file reads with a size cap, and YAML trees with a node and depth cap that holds
/// with aliases expanded. Each throws InputError naming the file.
#include <cstddef>
#include <filesystem>
#include <string>
#include <yaml-cpp/yaml.h>

namespace sidestep {

/// The whole of `path`; InputError if it cannot be opened or is larger than `max_bytes`.
std::string read_file_bounded(const std::filesystem::path& path, std::size_t max_bytes);

/// InputError unless `root`, walked with every alias expanded, has at most kMaxYamlNodes
/// nodes and at most kMaxNestingDepth levels. Stops walking at the first bound exceeded.
void check_yaml_bounds(const YAML::Node& root, const std::string& file);

/// A YAML value as one line for an error message: the scalar, or a flow-style dump of a
/// small mapping or list, or "a list of N items" / "a mapping of N keys" when larger.
std::string yaml_brief(const YAML::Node& n);

}  // namespace sidestep
