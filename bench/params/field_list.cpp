#include "bench/params/field_list.hpp"

#include <charconv>

namespace sidestep::bench {

std::string value_text(const FieldInfo& f) {
  if (f.value.is_string()) return f.value.get<std::string>();
  if (f.type == "number") {
    char buf[64];  // the shortest text that reads back to the same double
    const auto end = std::to_chars(buf, buf + sizeof buf, f.value.get<double>()).ptr;
    return std::string(buf, end);
  }
  return f.value.dump();
}

}  // namespace sidestep::bench
