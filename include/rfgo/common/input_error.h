#pragma once
/// @file input_error.h
/// How rfgo reports bad input: every problem names where it was found (file and line, or topic)
/// and which field was wrong. Readers that can go on collect InputIssue records and skip the bad
/// record; they throw InputError only when nothing more can be read.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace rfgo {

/// One problem found in an input.
struct InputIssue {
  std::string source;   ///< file path or ROS topic
  std::size_t line = 0; ///< 1-based line number; 0 when not line-oriented (e.g. a topic)
  std::string field;    ///< the field or record that was wrong, e.g. "EPOCH/time", "C1C"
  std::string message;  ///< what was wrong
  std::size_t column = 0;  ///< 1-based column within the line; 0 when not known (most readers give the line only)

  /// "source:line: field: message" or "source:line:column: field: message" (line omitted when 0, column
  /// when 0 or without a line).
  std::string toString() const {
    std::string text = source;
    if (line > 0) text += ":" + std::to_string(line);
    if (line > 0 && column > 0) text += ":" + std::to_string(column);
    text += ": ";
    if (!field.empty()) text += field + ": ";
    return text + message;
  }
};

/// The issues collected while reading one input, plus a count of what was skipped.
struct InputReport {
  std::vector<InputIssue> issues;   ///< every problem found (capped by the reader, see dropped_issue_count)
  std::size_t skipped_records = 0;  ///< records (epochs, ephemerides, rows) that were not used
  std::size_t dropped_issue_count = 0;  ///< issues beyond the stored cap, counted only

  void add(InputIssue issue, std::size_t max_stored = 1000) {
    if (issues.size() < max_stored) {
      issues.push_back(std::move(issue));
    } else {
      ++dropped_issue_count;
    }
  }
  bool clean() const { return issues.empty() && skipped_records == 0 && dropped_issue_count == 0; }
};

/// Thrown when an input cannot be read at all (missing file, unreadable header, ...).
class InputError : public std::runtime_error {
 public:
  explicit InputError(const InputIssue& issue) : std::runtime_error(issue.toString()), issue_(issue) {}
  const InputIssue& issue() const { return issue_; }

 private:
  InputIssue issue_;
};

}  // namespace rfgo
