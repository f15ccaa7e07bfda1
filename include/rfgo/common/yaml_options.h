#pragma once
/// @file yaml_options.h
/// The two YAML visitors of the options schema (options_schema.h):
///   YamlOptionsReader  fills options from a strict yaml::Section: every key optional (the value passed in
///                      stays), wrong types, out-of-range values and unknown keys are rfgo::InputError
///                      naming the file, the line and the dotted key;
///   YamlOptionsWriter  writes every key as YAML text, optionally with its comment and range, in the same
///                      layout the reader reads (so a dump loads back to the same options).

#include <Eigen/Core>

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "rfgo/common/options_schema.h"
#include "rfgo/common/yaml_section.h"

namespace rfgo::schema {

/// Reads options from one YAML map (see the file comment).
class YamlOptionsReader {
 public:
  /// Relative paths of include() keys are relative to `base_directory`.
  YamlOptionsReader(yaml::Section section, std::filesystem::path base_directory);

  void number(const std::string& key, double& value, const std::string& comment, Range range = Range::finite());
  void integer(const std::string& key, int& value, const std::string& comment, Range range = Range::finite());
  void flag(const std::string& key, bool& value, const std::string& comment);
  void text(const std::string& key, std::string& value, const std::string& comment);
  void textList(const std::string& key, std::vector<std::string>& value, const std::string& comment);
  void numberList(const std::string& key, double* values, std::size_t count, const std::string& comment,
                  Range range = Range::finite());
  void degrees(const std::string& key, double& radians, const std::string& comment, Range range_deg = Range::finite());
  void rotationRpyDegrees(const std::string& key, Eigen::Matrix3d& rotation, const std::string& comment);

  template <typename E>
  void choice(const std::string& key, E& value, const std::string& /*comment*/, const Choices<E>& choices) {
    std::string name;
    if (!readText(key, &name)) return;
    const std::optional<E> parsed = choices.parse(name);
    if (!parsed) section_.failHere(key, "unknown value '" + name + "' (" + choices.describe() + ")");
    value = *parsed;
  }
  template <typename E, std::size_t N>
  void choiceSet(const std::string& key, std::array<bool, N>& members, const std::string& /*comment*/,
                 const Choices<E>& choices) {
    const YAML::Node list = section_.get(key);
    if (!list.IsDefined()) return missing_.push_back(key);
    if (!list.IsSequence()) section_.fail(list, key, "must be a list of names (" + choices.describe() + ")");
    std::array<bool, N> parsed{};
    for (const YAML::Node& item : list) {
      const std::string name = section_.as<std::string>(item, key);
      const std::optional<E> value = choices.parse(name);
      if (!value) section_.fail(item, key, "unknown value '" + name + "' (" + choices.describe() + ")");
      parsed[static_cast<std::size_t>(*value)] = true;
    }
    members = parsed;
  }
  template <typename T, typename Loader>
  void include(const std::string& key, T& value, const std::string& /*comment*/, Loader load) {
    std::string file;
    if (!readText(key, &file)) return;
    std::filesystem::path path(file);
    if (path.is_relative()) path = base_directory_ / path;
    value = load(path.string());
  }
  template <typename Body>
  void section(const std::string& key, const std::string& /*comment*/, Body body) {
    YamlOptionsReader child(section_.child(key), base_directory_);
    // A yaml-cpp exception escaping the body (an input shape no reader call foresaw) names this section.
    yaml::guarded(section_.source(), section_.qualified(key), [&] {
      body(child);
      child.finish();
    });
  }
  void check(bool ok, const std::string& key, const std::string& message) {
    if (!ok) section_.failHere(key, message);
  }

  /// Rejects the keys of this section that no visit() asked for.
  void finish() const { section_.finish(); }
  /// Keys asked for but absent from this section (in the order asked).
  const std::vector<std::string>& missingKeys() const { return missing_; }
  yaml::Section& yamlSection() { return section_; }

 private:
  bool readText(const std::string& key, std::string* value);
  yaml::Section section_;
  std::filesystem::path base_directory_;
  std::vector<std::string> missing_;
};

/// Writes options as YAML text (see the file comment).
class YamlOptionsWriter {
 public:
  explicit YamlOptionsWriter(bool with_comments, int indent = 0) : with_comments_(with_comments), indent_(indent) {}

  void number(const std::string& key, double& value, const std::string& comment, Range range = Range::finite());
  void integer(const std::string& key, int& value, const std::string& comment, Range range = Range::finite());
  void flag(const std::string& key, bool& value, const std::string& comment);
  void text(const std::string& key, std::string& value, const std::string& comment);
  void textList(const std::string& key, std::vector<std::string>& value, const std::string& comment);
  void numberList(const std::string& key, double* values, std::size_t count, const std::string& comment,
                  Range range = Range::finite());
  void degrees(const std::string& key, double& radians, const std::string& comment, Range range_deg = Range::finite());
  void rotationRpyDegrees(const std::string& key, Eigen::Matrix3d& rotation, const std::string& comment);

  template <typename E>
  void choice(const std::string& key, E& value, const std::string& comment, const Choices<E>& choices) {
    line(key, quoted(choices.name(value)), comment, choices.describe());
  }
  template <typename E, std::size_t N>
  void choiceSet(const std::string& key, std::array<bool, N>& members, const std::string& comment,
                 const Choices<E>& choices) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < N; ++i) {
      if (members[i]) names.push_back(choices.name(static_cast<E>(i)));
    }
    line(key, flowList(names), comment, "any of " + choices.describe());
  }
  template <typename T, typename Loader>
  void include(const std::string& key, T& /*value*/, const std::string& comment, Loader /*load*/) {
    if (with_comments_) lines_.push_back(std::string(indent_, ' ') + "# " + key + ": <file>  # " + comment);
  }
  template <typename Body>
  void section(const std::string& key, const std::string& comment, Body body) {
    if (with_comments_ && !comment.empty()) lines_.push_back(std::string(indent_, ' ') + "# " + comment);
    lines_.push_back(std::string(indent_, ' ') + key + ":");
    YamlOptionsWriter child(with_comments_, indent_ + 2);
    body(child);
    lines_.insert(lines_.end(), child.lines_.begin(), child.lines_.end());
  }
  void check(bool /*ok*/, const std::string& /*key*/, const std::string& /*message*/) {}

  /// The YAML text written so far.
  std::string text() const;

  /// Shortest decimal text that reads back to exactly `value` (".inf", "-.inf", ".nan" for the others).
  static std::string formatNumber(double value);

 private:
  void line(const std::string& key, const std::string& value, const std::string& comment, const std::string& range);
  static std::string quoted(const std::string& text);
  static std::string flowList(const std::vector<std::string>& items);
  bool with_comments_;
  int indent_;
  std::vector<std::string> lines_;
};

}  // namespace rfgo::schema
