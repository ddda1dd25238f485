#pragma once
/// Guards for JSON from outside (records, meta.json, experiment.json, figure inputs): a
/// nesting cap checked on the text before parsing, and a short one-line form of a value for
/// error messages. nlohmann's dump() recurses once per level, so it only ever sees
/// depth-checked values. Header-only: bench/render uses it without linking bench/.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "core/input_error.hpp"
#include "core/limits.hpp"

namespace sidestep::bench {

/// InputError ("FILE:LINE: JSON nested deeper than ...") if `text` nests arrays and objects
/// deeper than kMaxNestingDepth. Brackets inside strings do not count.
inline void check_json_depth(std::string_view text, const std::string& file, long line) {
  std::size_t depth = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxNestingDepth)
        throw InputError(describe_input_error(file, static_cast<int>(line), "", "JSON nested deeper than the limit of " +
                                              std::to_string(kMaxNestingDepth) + " levels"));
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

/// `v` as one line of JSON (invalid UTF-8 replaced), shortened to kMaxShownValueChars with "…".
inline std::string json_brief(const nlohmann::json& v) {
  return shorten_for_message(v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

}  // namespace sidestep::bench
