#pragma once
/// Guards for JSON from outside (records, meta.json, experiment.json): a nesting cap checked
/// on the text before parsing, and a short one-line form of a value for error messages.
/// nlohmann's dump() recurses once per level, so it only ever sees depth-checked values.
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace sidestep::bench {

/// InputError ("FILE:LINE: JSON nested deeper than ...") if `text` nests arrays and objects
/// deeper than kMaxNestingDepth. Brackets inside strings do not count.
void check_json_depth(std::string_view text, const std::string& file, long line);

/// `v` as one line of JSON, shortened to kMaxShownValueChars with "…".
std::string json_brief(const nlohmann::json& v);

}  // namespace sidestep::bench
