#pragma once
/// The one error type for bad input from outside: scenario files, CLI values, logs.
/// Its message names the file, the key or line, and the offending value. The CLI turns it
/// into a message on stderr and exit code 2; nothing inside the libraries crashes on it.
#include <stdexcept>
#include <string>

#include "core/limits.hpp"

namespace sidestep {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// "FILE:LINE: key 'KEY': MESSAGE (value 'VALUE')", leaving out the parts that are empty/0;
/// a long VALUE or KEY is shortened (shorten_for_message), so the message stays one short line.
inline std::string describe_input_error(const std::string& file, int line, const std::string& key,
                                        const std::string& message, const std::string& value = {}) {
  // Appends only (no operator+ temporaries): GCC 12 warns falsely (-Wrestrict) otherwise.
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) s.append(":").append(std::to_string(line));
  s.append(": ");
  if (!key.empty()) s.append("key '").append(shorten_for_message(key)).append("': ");
  s.append(message);
  if (!value.empty()) s.append(" (value '").append(shorten_for_message(value)).append("')");
  return s;
}

}  // namespace sidestep
