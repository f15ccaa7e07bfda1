#pragma once
/// @file input_report_warnings.h
/// How the tools warn about what an input reader skipped: the first issues by location, how many more there
/// were, and the count of skipped records. One format for every tool.

#include <algorithm>
#include <cstddef>
#include <ostream>
#include <string>

#include "rfgo/common/input_error.h"

namespace rfgo {

/// Writes "TOOL: warning: file:line: field: message" for the first `shown` issues of `report`, then
/// "TOOL: warning: ... N more issues" (stored beyond `shown` and dropped by the reader's cap) and
/// "TOOL: warning: K RECORDS skipped" (e.g. RECORDS = "IMU rows"). Writes nothing for a clean report.
inline void warnAboutInput(std::ostream& stream, const std::string& tool, const InputReport& report,
                           const std::string& records, std::size_t shown = 5) {
  for (std::size_t i = 0; i < std::min(report.issues.size(), shown); ++i) {
    stream << tool << ": warning: " << report.issues[i].toString() << "\n";
  }
  const std::size_t total = report.issues.size() + report.dropped_issue_count;
  if (total > shown) stream << tool << ": warning: ... " << total - shown << " more issues\n";
  if (report.skipped_records > 0) stream << tool << ": warning: " << report.skipped_records << " " << records << " skipped\n";
}

}  // namespace rfgo
