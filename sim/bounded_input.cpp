#include "sim/bounded_input.hpp"

#include <fstream>
#include <utility>
#include <vector>

#include "core/input_error.hpp"
#include "core/limits.hpp"

namespace sidestep {

namespace {

/// Nodes under `n` (itself included) with aliases expanded, counted up to `budget` + 1;
/// sets `depth` to the deepest level seen, also capped by the walk. Iterative: no stack use.
std::size_t count_nodes(const YAML::Node& n, std::size_t budget, std::size_t& depth) {
  std::vector<std::pair<YAML::Node, std::size_t>> todo{{n, 1}};
  std::size_t count = 0;
  depth = 0;
  while (!todo.empty() && count <= budget && depth <= kMaxNestingDepth) {
    auto [node, level] = std::move(todo.back());
    todo.pop_back();
    ++count;
    depth = std::max(depth, level);
    if (node.IsSequence())
      for (const auto& item : node) todo.emplace_back(item, level + 1);
    else if (node.IsMap())
      for (const auto& kv : node) {
        todo.emplace_back(kv.first, level + 1);
        todo.emplace_back(kv.second, level + 1);
      }
  }
  return count;
}

void make_flow(YAML::Node n) {
  if (n.IsScalar() || !n.IsDefined()) return;
  n.SetStyle(YAML::EmitterStyle::Flow);
  if (n.IsSequence())
    for (std::size_t i = 0; i < n.size(); ++i) make_flow(n[i]);
  if (n.IsMap())
    for (auto kv : n) make_flow(kv.second);
}

}  // namespace

std::string read_file_bounded(const std::filesystem::path& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(describe_input_error(path.string(), 0, "", "cannot open file"));
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes)
    throw InputError(describe_input_error(path.string(), 0, "", "file is " + std::to_string(size) +
                                          " bytes, more than the limit of " + std::to_string(max_bytes)));
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)  // a pipe or special file has no size up front
      throw InputError(describe_input_error(path.string(), 0, "", "input is more than the limit of " +
                                            std::to_string(max_bytes) + " bytes"));
  }
  return text;
}

void check_yaml_bounds(const YAML::Node& root, const std::string& file) {
  std::size_t depth = 0;
  const std::size_t nodes = count_nodes(root, kMaxYamlNodes, depth);
  if (depth > kMaxNestingDepth)
    throw InputError(describe_input_error(file, 0, "", "YAML nested deeper than the limit of " +
                                          std::to_string(kMaxNestingDepth) + " levels"));
  if (nodes > kMaxYamlNodes)
    throw InputError(describe_input_error(file, 0, "", "YAML has more than " + std::to_string(kMaxYamlNodes) +
                                          " nodes with its aliases expanded"));
}

std::string yaml_brief(const YAML::Node& n) {
  constexpr std::size_t kShownNodes = 64;
  if (!n.IsDefined() || n.IsNull()) return {};
  if (n.IsScalar()) return n.Scalar();
  std::size_t depth = 0;
  if (count_nodes(n, kShownNodes, depth) > kShownNodes || depth > kMaxNestingDepth)
    return n.IsSequence() ? "a list of " + std::to_string(n.size()) + " items"
                          : "a mapping of " + std::to_string(n.size()) + " keys";
  YAML::Node copy = YAML::Clone(n);
  make_flow(copy);
  YAML::Emitter out;
  out << copy;
  return out.c_str();
}

}  // namespace sidestep
