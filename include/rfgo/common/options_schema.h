#pragma once
/// @file options_schema.h
/// The options schema: one `visit(Visitor&, XxxOptions&)` per options struct names every key once, with
/// its comment (unit), its validation range and its place in the YAML tree. The same visit() is run by
/// the YAML reader (yaml_options.h: YamlOptionsReader), the YAML writer (YamlOptionsWriter: dumps, the
/// reference file config/rfgo.yaml, `rfgo_config`) and any other visitor (tests).
///
/// A Visitor provides these members (`key` is a std::string, `comment` the unit and meaning):
///   number(key, double& value, comment, Range range = Range::finite())
///   integer(key, int& value, comment, Range range = Range::finite())
///   flag(key, bool& value, comment)
///   text(key, std::string& value, comment)
///   textList(key, std::vector<std::string>& value, comment)
///   numberList(key, double* values, std::size_t count, comment, Range range = Range::finite())
///   degrees(key, double& radians, comment, Range range_deg)            stored in rad, written in degrees
///   rotationRpyDegrees(key, Eigen::Matrix3d& rotation, comment)        R = Rz(yaw) Ry(pitch) Rx(roll)
///   choice(key, E& value, comment, const Choices<E>& names)            an enum by name
///   choiceSet(key, std::array<bool, N>& members, comment, const Choices<E>& names)  a list of names
///   include(key, T& value, comment, Loader load)     a file path (relative to the file) whose content
///                                                     load(path) replaces value; later keys override it
///   section(key, comment, Body body)                 a nested map: body(child_visitor)
///   check(bool ok, key, message)                     a cross-field rule, reported at `key`
/// and `nested(v, key, comment, object)` below is the section of one struct.
///
/// Adding an option field is one line in the struct's visit(), e.g.
///   v.number("maximum_gap_s", o.maximum_gap_s, "longest bridged gap [s]", Range::positive());
/// plus the key with its default in config/rfgo.yaml (test_app_configuration_loader checks both).

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rfgo::schema {

/// Allowed values of a number. Every range rejects NaN; only a range with allow_infinite (extended(),
/// atMostOrMinusInfinity()) admits an infinity, and then only one inside its bounds.
struct Range {
  double minimum = -std::numeric_limits<double>::infinity();
  double maximum = std::numeric_limits<double>::infinity();
  bool minimum_open = false;  ///< minimum itself excluded
  bool maximum_open = false;
  bool allow_infinite = false;

  /// Any finite number.
  static Range finite() { return Range{}; }
  /// Any number including +-infinity (not NaN).
  static Range extended() {
    Range range;
    range.allow_infinite = true;
    return range;
  }
  static Range atLeast(double minimum) { return Range{minimum, std::numeric_limits<double>::infinity(), false, false, false}; }
  static Range above(double minimum) { return Range{minimum, std::numeric_limits<double>::infinity(), true, false, false}; }
  static Range between(double minimum, double maximum) { return Range{minimum, maximum, false, false, false}; }
  static Range atMost(double maximum) { return Range{-std::numeric_limits<double>::infinity(), maximum, false, false, false}; }
  /// Up to `maximum`, -infinity included (e.g. the Barron shape: -inf is Welsch, 2 is L2).
  static Range atMostOrMinusInfinity(double maximum) {
    Range range = atMost(maximum);
    range.allow_infinite = true;
    return range;
  }
  static Range positive() { return above(0.0); }
  static Range nonNegative() { return atLeast(0.0); }

  bool contains(double value) const {
    if (std::isnan(value)) return false;
    if (std::isinf(value)) return allow_infinite && value >= minimum && value <= maximum;
    if (minimum_open ? !(value > minimum) : !(value >= minimum)) return false;
    if (maximum_open ? !(value < maximum) : !(value <= maximum)) return false;
    return true;
  }
  /// "> 0", ">= 1", "[0, 90]", "any finite number", ...
  std::string describe() const {
    const bool has_minimum = std::isfinite(minimum), has_maximum = std::isfinite(maximum);
    const auto text = [](double value) {
      std::string out = std::to_string(value);
      out.erase(out.find_last_not_of('0') + 1);
      if (!out.empty() && out.back() == '.') out.pop_back();
      return out;
    };
    if (has_minimum && has_maximum) {
      return std::string(minimum_open ? "(" : "[") + text(minimum) + ", " + text(maximum) + (maximum_open ? ")" : "]");
    }
    if (has_minimum) return (minimum_open ? "> " : ">= ") + text(minimum);
    if (has_maximum) return (maximum_open ? "< " : "<= ") + text(maximum) + (allow_infinite ? " or -.inf" : "");
    return allow_infinite ? "any number or +-.inf" : "any finite number";
  }
};

/// Names of the values of an enum. The first name given for a value is the one written; the others are
/// accepted aliases. Matching ignores case and treats '-' as '_'.
template <typename E>
class Choices {
 public:
  Choices(std::initializer_list<std::pair<const char*, E>> names) {
    for (const auto& [name, value] : names) names_.emplace_back(name, value);
  }
  /// Names to write plus a parser that also knows aliases (e.g. robust::kernelTypeFromName).
  Choices(std::vector<std::pair<std::string, E>> names, std::function<std::optional<E>(const std::string&)> parser)
      : names_(std::move(names)), parser_(std::move(parser)) {}

  std::optional<E> parse(const std::string& text) const {
    if (parser_) return parser_(text);
    for (const auto& [name, value] : names_) {
      if (normalized(name) == normalized(text)) return value;
    }
    return std::nullopt;
  }
  /// The written name of a value ("?" for a value without a name).
  std::string name(E value) const {
    for (const auto& [name, candidate] : names_) {
      if (candidate == value) return name;
    }
    return "?";
  }
  /// "a, b, c": the written names, each value once.
  std::string describe() const {
    std::string out;
    std::vector<E> listed;
    for (const auto& [name, value] : names_) {
      if (std::find(listed.begin(), listed.end(), value) != listed.end()) continue;
      listed.push_back(value);
      out += (out.empty() ? "" : ", ") + name;
    }
    return out;
  }

 private:
  static std::string normalized(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    std::replace(text.begin(), text.end(), '-', '_');
    return text;
  }
  std::vector<std::pair<std::string, E>> names_;
  std::function<std::optional<E>(const std::string&)> parser_;
};

/// The section `key` holding one options struct, described by its own visit().
template <typename Visitor, typename Options>
void nested(Visitor& v, const std::string& key, const std::string& comment, Options& options) {
  v.section(key, comment, [&options](auto& child) { visit(child, options); });
}

}  // namespace rfgo::schema
