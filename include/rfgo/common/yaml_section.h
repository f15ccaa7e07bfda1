#pragma once
/// @file yaml_section.h
/// Strict access to one YAML map, shared by every YAML reader of rfgo (the estimator configuration, the IMU
/// noise file, rfgo_sim's scenario files). Every key that is asked for is remembered, and finish() rejects
/// the others, so a typo is an error rather than a silently ignored setting. Every error is an
/// rfgo::InputError naming the file, the 1-based line and the dotted key path ("gnss.variance.cn0_std_m").
///
/// Typical use:
///   rfgo::yaml::Section root(rfgo::yaml::loadFile(path, "scenario file"), path, "");
///   double rate_hz = 1.0;
///   root.read("rate_hz", &rate_hz);            // absent: keeps the value; wrong type: InputError
///   rfgo::yaml::Section errors = root.child("errors");
///   ...
///   errors.finish();                           // unknown keys of `errors`: InputError
///   root.finish();

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <set>
#include <string>
#include <type_traits>

#include "rfgo/common/input_error.h"
#include "rfgo/common/options_schema.h"

namespace rfgo::yaml {

/// 1-based line of a node, 0 when it has none (an absent node).
std::size_t lineOf(const YAML::Node& node);
/// 1-based column of a node, 0 when it has none (an absent node).
std::size_t columnOf(const YAML::Node& node);

/// The InputIssue for a yaml-cpp exception: `source`, the line and column of its mark (0 when it has none),
/// `field`, and `message` followed by yaml-cpp's own words.
InputIssue issueFromYamlException(const YAML::Exception& error, const std::string& source, const std::string& field,
                                  const std::string& message);

/// Runs `read` and turns every yaml-cpp exception that escapes it (YAML::BadConversion, InvalidNode,
/// BadSubscript, ...) into an InputError naming `source` and `field` at the exception's line and column.
/// Each reader runs behind it, so that a shape of input the reader did not foresee is still an input error.
template <typename Read>
decltype(auto) guarded(const std::string& source, const std::string& field, Read&& read) {
  try {
    return read();
  } catch (const YAML::Exception& error) {
    throw InputError(issueFromYamlException(error, source, field, "cannot be read: "));
  }
}

/// Parses YAML text; a syntax error is an InputError with the line and column.
YAML::Node parseText(const std::string& text, const std::string& source);
/// Reads and parses a file; `what` names it in the error when it cannot be opened ("IMU noise file").
YAML::Node loadFile(const std::string& path, const std::string& what);

/// The words used when a value has the wrong type.
template <typename T>
std::string typeDescription() {
  if constexpr (std::is_same_v<T, bool>) {
    return "not a boolean (true or false)";
  } else if constexpr (std::is_integral_v<T>) {
    return "not an integer";
  } else if constexpr (std::is_floating_point_v<T>) {
    return "not a number";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return "not a text value";
  } else {
    return "has the wrong type";
  }
}

/// One YAML map (or an absent / empty one, which means "all defaults").
class Section {
 public:
  /// `path` is the dotted key path of this map ("" for the document root). A node that is neither absent,
  /// null nor a map is an error.
  Section(const YAML::Node& node, std::string source, std::string path);

  /// Whether the map was given (false for an absent or empty section).
  bool present() const { return present_; }
  /// Whether `key` is given; marks it as known.
  bool has(const std::string& key);
  /// The node of `key` (an undefined node when absent); marks it as known.
  YAML::Node get(const std::string& key);
  /// The sub-map `key` (possibly absent); marks it as known.
  Section child(const std::string& key);
  /// Reads `key` into `value` when it is given (returns whether it was); a wrong type is an error.
  template <typename T>
  bool read(const std::string& key, T* value) {
    const YAML::Node node = get(key);
    if (!node.IsDefined()) return false;
    *value = as<T>(node, key);
    return true;
  }
  /// Reads `key`, which must be given.
  template <typename T>
  T required(const std::string& key) {
    const YAML::Node node = get(key);
    if (!node.IsDefined() || node.IsNull()) failHere(key, "missing key");
    return as<T>(node, key);
  }
  /// Reads a number `key` when given; a value outside `range` is an error ("must be > 0, got -3").
  bool readNumber(const std::string& key, double* value, const schema::Range& range);
  /// Reads a number `key`, which must be given and inside `range`.
  double requiredNumber(const std::string& key, const schema::Range& range);
  /// Reads a whole number `key` when given, inside `range` (a seed, a week).
  bool readWholeNumber(const std::string& key, double* value, const schema::Range& range);

  /// Converts a node that belongs to `key`; a wrong type is an error at the node's line.
  template <typename T>
  T as(const YAML::Node& node, const std::string& key) const {
    if (!node.IsDefined()) failHere(key, "missing key");
    if (!node.IsScalar() && !std::is_same_v<T, YAML::Node>) fail(node, key, typeDescription<T>());
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(node, key, typeDescription<T>());
    }
  }

  /// Throws InputError at `at`'s line (the section's own line if `at` has none) for `key` of this section.
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& message) const;
  /// Throws InputError for `key`, at the line of its value when given, else at the section's line.
  [[noreturn]] void failHere(const std::string& key, const std::string& message) const;
  /// Rejects every key that was never asked for (typos, keys of another version) and every key that is no
  /// plain scalar (a YAML complex key "? [a, b]" or "? {a: 1}"), the latter at the key's line and column.
  void finish() const;

  /// "path.key" (just the path for an empty key).
  std::string qualified(const std::string& key) const;
  const std::string& source() const { return source_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node node_;
  std::string source_;
  std::string path_;
  std::set<std::string> seen_;
  bool present_ = false;
};

}  // namespace rfgo::yaml
