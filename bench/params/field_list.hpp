#pragma once
/// The archive that lists a visitable params struct (serialize(a), see tracker/params.hpp):
/// one FieldInfo per field, in visiting order, with its typed value. Listing, JSON, the
/// recorded parameters and the JSON Schema are all made from this list.
#include <nlohmann/json.hpp>

#include <string>
#include <type_traits>
#include <vector>

#include "sim/param_reader.hpp"

namespace sidestep::bench {

struct FieldInfo {
  std::string key;     ///< dotted, e.g. "planner.teb.min_obstacle_dist"
  std::string type;    ///< "number", "integer", "boolean" or "enum"
  nlohmann::ordered_json value;  ///< the field's value (an enum's by name)
  std::string unit;    ///< "m", "m/s", ...; "" for bools and enums
  std::string range;   ///< interval text, e.g. "[0, inf)"; "" for bools and enums
  std::string source;  ///< paper equation, upstream tool or "ours: reason"
  std::vector<std::string> names;  ///< an enum's allowed names
};

/// The value as `--set` and the YAML listing write it ("0.3", "true", "least_squares").
std::string value_text(const FieldInfo& f);

class FieldCollector : public sim::KeyedArchive<FieldCollector> {
 public:
  explicit FieldCollector(std::string prefix = "") : KeyedArchive(std::move(prefix)) {}

  template <class T>
  void field(const char* name, T& ref, const char* unit, const char* range, const char* source) {
    FieldInfo f{key(name), "number", nlohmann::ordered_json(), unit, range, source, {}};
    if constexpr (std::is_same_v<T, bool>) {
      f.type = "boolean";
      f.value = ref;
    } else if constexpr (std::is_enum_v<T>) {
      f.type = "enum";
      for (const auto& [value, word] : enum_names(T{})) {
        f.names.emplace_back(word);
        if (value == ref) f.value = word;
      }
    } else if constexpr (std::is_integral_v<T>) {
      f.type = "integer";
      f.value = ref;
    } else {
      f.value = ref;
    }
    fields_.push_back(std::move(f));
  }

  std::vector<FieldInfo> take() { return std::move(fields_); }

 private:
  std::vector<FieldInfo> fields_;
};

/// Every field of `params` (a copy is visited; the archive takes references).
template <class T>
std::vector<FieldInfo> field_list(T params, const std::string& prefix = "") {
  FieldCollector c(prefix);
  params.serialize(c);
  return c.take();
}

}  // namespace sidestep::bench
