#pragma once
/// Strict reading of a visitable params struct (one with serialize(a), see tracker/params.hpp)
/// from the leaves of a YAML block. The leaves are flattened once, at load time, into plain
/// values, so trials in parallel threads read them without touching yaml-cpp's tree.
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "core/input_error.hpp"

namespace sidestep::sim {

/// One leaf of a parameter block.
struct ParamValue {
  std::string key;      ///< dotted path from the top of the scenario, e.g. "planner.teb.min_obstacle_dist"
  std::string text;     ///< the value as one line of YAML ("0.3", "least_squares", "[1, 2]")
  bool scalar = true;   ///< false for a list (or an empty mapping) given where a value belongs
  int line = 0;         ///< 1-based line in the file; 0 = set on the command line
};

/// Every leaf under `node` (mappings are descended; anything else is a leaf), keyed
/// `prefix.a.b`. A non-mapping `node` is one leaf keyed `prefix`.
std::vector<ParamValue> flatten_params(const YAML::Node& node, const std::string& prefix);

/// A closed, open or half-open interval, parsed from the visitor's range text ("[0, inf)").
struct Interval {
  double lo = -1e308, hi = 1e308;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const;
};
/// "" is unbounded; anything else must be "[lo, hi]" with each bracket either way and
/// "inf"/"-inf" allowed. Throws std::invalid_argument for malformed text (a visitor's bug).
Interval parse_interval(const std::string& text);

/// What every archive shares: group() visits a nested struct under "prefix.name", key()
/// gives a field's dotted key. Derived is the archive (CRTP).
template <class Derived>
class KeyedArchive {
 public:
  explicit KeyedArchive(std::string prefix = "") : prefix_(std::move(prefix)) {}

  template <class S>
  void group(const char* name, S& sub) {
    const std::string saved = prefix_;
    prefix_ = key(name);
    sub.serialize(static_cast<Derived&>(*this));
    prefix_ = saved;
  }

 protected:
  std::string key(const char* name) const {  // appends only: GCC 12 warns falsely (-Wrestrict) on operator+
    return prefix_.empty() ? std::string(name) : std::string(prefix_).append(".").append(name);
  }
  const std::string& prefix() const { return prefix_; }

 private:
  std::string prefix_;
};

/// The archive that sets each visited field from `values`: absent keys keep the struct's
/// value; wrong types, out-of-range numbers and unknown enum names throw InputError naming
/// `file`, line, key and value. finish() rejects the values no field took.
class ParamReader : public KeyedArchive<ParamReader> {
 public:
  ParamReader(std::string file, const std::vector<ParamValue>& values, std::string prefix = "");

  template <class T>
  void field(const char* name, T& ref, const char* /*unit*/, const char* range, const char* /*source*/) {
    const ParamValue* v = take(key(name));
    if (v == nullptr) return;
    if constexpr (std::is_same_v<T, bool>) {
      ref = convert<bool>(*v, "expected true or false");
    } else if constexpr (std::is_enum_v<T>) {
      std::string list;
      for (const auto& [value, word] : enum_names(T{})) {
        if (v->scalar && v->text == word) {
          ref = value;
          return;
        }
        list.append(list.empty() ? "" : "|").append(word);
      }
      fail(*v, "expected one of " + list);
    } else if constexpr (std::is_integral_v<T>) {
      ref = convert<T>(*v, "expected an integer");
      check_range(*v, static_cast<double>(ref), range);
    } else {
      ref = convert<T>(*v, "expected a number");
      check_range(*v, ref, range);
    }
  }

  void finish() const;

 private:
  const ParamValue* take(const std::string& key);
  [[noreturn]] void fail(const ParamValue& v, const std::string& message) const;
  void check_range(const ParamValue& v, double value, const char* range) const;

  template <class T>
  T convert(const ParamValue& v, const char* message) const {
    if (v.scalar) {
      try {
        return YAML::Node(v.text).as<T>();
      } catch (const YAML::Exception&) {
      }
    }
    fail(v, message);
  }

  std::string file_;
  const std::vector<ParamValue>& values_;
  std::set<std::string> taken_;
};

}  // namespace sidestep::sim
