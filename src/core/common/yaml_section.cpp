#include "rfgo/common/yaml_section.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>
#include <utility>

namespace rfgo::yaml {

namespace {

/// 1-based line and column of a yaml-cpp mark; {0, 0} for a null mark (yaml-cpp's -1).
std::pair<std::size_t, std::size_t> lineAndColumn(const YAML::Mark& mark) {
  if (mark.line < 0) return {0, 0};
  return {static_cast<std::size_t>(mark.line + 1), mark.column >= 0 ? static_cast<std::size_t>(mark.column + 1) : 0};
}

/// What a node is, in the words of an error message ("a sequence").
std::string kindOf(const YAML::Node& node) {
  if (node.IsSequence()) return "a sequence";
  if (node.IsMap()) return "a map";
  if (node.IsNull()) return "null";
  return "a scalar";
}

}  // namespace

std::size_t lineOf(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  return lineAndColumn(node.Mark()).first;
}

std::size_t columnOf(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  return lineAndColumn(node.Mark()).second;
}

InputIssue issueFromYamlException(const YAML::Exception& error, const std::string& source, const std::string& field,
                                  const std::string& message) {
  InputIssue issue{source, 0, field, message + error.msg};
  std::tie(issue.line, issue.column) = lineAndColumn(error.mark);
  return issue;
}

YAML::Node parseText(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& error) {  // a ParserException, or any other yaml-cpp exception
    throw InputError(issueFromYamlException(error, source, "", ""));
  }
}

YAML::Node loadFile(const std::string& path, const std::string& what) {
  std::ifstream stream(path);
  if (!stream) throw InputError({path, 0, "", "cannot open " + what});
  std::stringstream text;
  text << stream.rdbuf();
  return parseText(text.str(), path);
}

Section::Section(const YAML::Node& node, std::string source, std::string path)
    : node_(node), source_(std::move(source)), path_(std::move(path)) {
  // An absent section (undefined) and an empty one ("key:" with no value, Null) mean "all defaults".
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) fail(node_, "", "expected a map of keys");
  present_ = node_.IsDefined() && node_.IsMap();
}

bool Section::has(const std::string& key) {
  seen_.insert(key);
  const YAML::Node& map = node_;
  return present_ && map[key].IsDefined();
}

YAML::Node Section::get(const std::string& key) {
  seen_.insert(key);
  const YAML::Node& map = node_;
  return present_ ? map[key] : YAML::Node(YAML::NodeType::Undefined);
}

Section Section::child(const std::string& key) { return Section(get(key), source_, qualified(key)); }

bool Section::readNumber(const std::string& key, double* value, const schema::Range& range) {
  const YAML::Node node = get(key);
  if (!node.IsDefined()) return false;
  const double read = as<double>(node, key);
  if (!range.contains(read)) {
    fail(node, key, "must be " + range.describe() + ", got " + node.Scalar());
  }
  *value = read;
  return true;
}

double Section::requiredNumber(const std::string& key, const schema::Range& range) {
  const YAML::Node node = get(key);
  if (!node.IsDefined() || node.IsNull()) failHere(key, "missing key");
  double value = 0.0;
  readNumber(key, &value, range);
  return value;
}

bool Section::readWholeNumber(const std::string& key, double* value, const schema::Range& range) {
  double read = 0.0;
  if (!readNumber(key, &read, range)) return false;
  if (read != std::floor(read)) fail(get(key), key, "must be a whole number, got " + get(key).Scalar());
  *value = read;
  return true;
}

void Section::fail(const YAML::Node& at, const std::string& key, const std::string& message) const {
  std::size_t line = lineOf(at);
  if (line == 0) line = lineOf(node_);
  throw InputError({source_, line, qualified(key), message});
}

void Section::failHere(const std::string& key, const std::string& message) const {
  const YAML::Node& map = node_;
  fail(present_ ? map[key] : YAML::Node(YAML::NodeType::Undefined), key, message);
}

void Section::finish() const {
  if (!present_) return;
  std::map<std::string, std::size_t> first_line_of;  // a repeated key: yaml-cpp would keep the first silently
  for (const auto& entry : node_) {
    const YAML::Node& key_node = entry.first;
    if (key_node.IsSequence() || key_node.IsMap()) {  // a complex key ("? - a"): no name to look up
      InputIssue issue{source_, lineOf(key_node), path_, "a key must be a plain scalar, got " + kindOf(key_node)};
      issue.column = columnOf(key_node);
      throw InputError(issue);
    }
    const std::string key = key_node.IsNull() ? "null" : key_node.Scalar();  // "~:" and "null:" are null keys
    if (!seen_.count(key)) fail(key_node, key, "unknown key");
    const auto [first, inserted] = first_line_of.emplace(key, lineOf(key_node));
    if (!inserted) {
      fail(key_node, key, "repeated key (first at line " + std::to_string(first->second) +
                              "): only one value is used, so merge the two");
    }
  }
}

std::string Section::qualified(const std::string& key) const {
  if (key.empty()) return path_;
  return path_.empty() ? key : path_ + "." + key;
}

}  // namespace rfgo::yaml
