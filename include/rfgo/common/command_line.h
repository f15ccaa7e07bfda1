#pragma once
/// @file command_line.h
/// Strict command-line values for the tools. A flag that sets an option goes through the options schema
/// (options_schema.h), so the command line gets the same types and ranges as the YAML file and rfgo_config:
///   rfgo::schema::overrideOption(options, "robust.pseudorange.alpha", "100", "--alpha");
///   -> rfgo::InputError "--alpha: robust.pseudorange.alpha: must be <= 2 or -.inf, got 100"
/// Flags that are no option (a time range, a seed) use flagNumber()/flagInteger() with their own range.
/// Every error names the flag, the text given and what was expected; nothing is read partially ("5abc").

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "rfgo/common/input_error.h"
#include "rfgo/common/options_schema.h"
#include "rfgo/common/yaml_options.h"
#include "rfgo/common/yaml_section.h"

namespace rfgo::schema {

/// Sets the option at the dotted key path (as in the YAML file, e.g. "solver.linear_solver") of `options`
/// from `text`, read exactly like the YAML value would be (type, range, enum names). Throws rfgo::InputError
/// with `flag` as the source and the key as the field; the other options keep their values.
template <typename Options>
void overrideOption(Options& options, const std::string& dotted_key, const std::string& text, const std::string& flag) {
  // The C spellings of infinity, as std::strtod reads them, are YAML's .inf.
  std::string yaml_text = text;
  if (text == "inf" || text == "+inf" || text == "infinity") yaml_text = ".inf";
  if (text == "-inf" || text == "-infinity") yaml_text = "-.inf";
  const YAML::Node value = yaml::parseText(yaml_text, flag);
  if (!value.IsScalar() && !value.IsNull()) {
    throw InputError({flag, 0, dotted_key, "expected one value, got '" + text + "'"});
  }
  // {a: {b: {c: value}}} for "a.b.c", built from the innermost key out.
  std::vector<std::string> keys;
  for (std::size_t begin = 0;;) {
    const std::size_t dot = dotted_key.find('.', begin);
    keys.push_back(dotted_key.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin));
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  YAML::Node root = value;
  for (auto key = keys.rbegin(); key != keys.rend(); ++key) {
    YAML::Node map(YAML::NodeType::Map);
    map[*key] = root;
    root = YAML::Node(map);
  }
  try {
    yaml::guarded(flag, dotted_key, [&] {
      YamlOptionsReader reader(yaml::Section(root, flag, ""), std::filesystem::path("."));
      visit(reader, options);
      reader.finish();
    });
  } catch (const InputError& error) {  // the "line" and "column" of a flag's value are meaningless
    InputIssue issue = error.issue();
    issue.line = 0;
    issue.column = 0;
    if (issue.message.rfind("not ", 0) == 0) issue.message = "'" + text + "' is " + issue.message;  // "not a number"
    throw InputError(issue);
  }
}

/// A whole decimal number inside `range` (NaN and "5abc" rejected); throws rfgo::InputError naming the flag.
inline double flagNumber(const std::string& flag, const std::string& text, Range range = Range::finite()) {
  char* end = nullptr;
  errno = 0;
  const double value = text.empty() ? NAN : std::strtod(text.c_str(), &end);
  if (text.empty() || errno == ERANGE || end != text.c_str() + text.size() || std::isnan(value)) {
    throw InputError({flag, 0, "", "'" + text + "' is not a number"});
  }
  if (!range.contains(value)) throw InputError({flag, 0, "", "must be " + range.describe() + ", got " + text});
  return value;
}

/// A whole integer inside `range`; throws rfgo::InputError naming the flag.
inline long long flagInteger(const std::string& flag, const std::string& text, Range range = Range::finite()) {
  char* end = nullptr;
  errno = 0;
  const long long value = text.empty() ? 0 : std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || errno == ERANGE || end != text.c_str() + text.size()) {
    throw InputError({flag, 0, "", "'" + text + "' is not an integer"});
  }
  if (!range.contains(static_cast<double>(value))) {
    throw InputError({flag, 0, "", "must be " + range.describe() + ", got " + text});
  }
  return value;
}

}  // namespace rfgo::schema
