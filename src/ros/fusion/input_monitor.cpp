#include "rfgo/ros/fusion/input_monitor.h"

#include <cstdio>

#include <diagnostic_msgs/DiagnosticStatus.h>

#include <cctype>
#include <utility>

namespace rfgo::ros_adapter {

namespace {
constexpr double kWarnEveryS = 5.0;  ///< one warning per kind per this long [s]
}

std::string issueKind(const std::string& field, const std::string& what) {
  std::string kind;
  bool in_brackets = false;
  for (const char c : field) {
    if (c == '[') in_brackets = true;
    if (c == ']') in_brackets = false;
    if (!in_brackets || c == '[') kind += c;
  }
  // The message may carry values ("stamp 12.3 s after ..."): keep only its words before a digit.
  std::string words;
  for (const char c : what) {
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '(' || c == '=' || c == '-' || c == '+') break;
    words += c;
  }
  while (!words.empty() && (words.back() == ' ' || words.back() == ',' || words.back() == ':')) words.pop_back();
  return kind + ": " + words;
}

InputMonitor::InputMonitor(std::string topic, double stale_after_s, double warn_clear_after_s)
    : topic_(std::move(topic)), stale_after_s_(stale_after_s), warn_clear_after_s_(warn_clear_after_s) {}

void InputMonitor::recordAccepted(double now_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++accepted_count_;
  last_accepted_s_ = now_s;
}

bool InputMonitor::recordIssue(double now_s, const std::string& field, const std::string& what) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++issue_count_;
  last_issue_s_ = now_s;
  last_issue_ = topic_ + ": " + field + ": " + what;
  Kind& kind = kinds_[issueKind(field, what)];
  ++kind.count;
  kind.last_s = now_s;
  if (now_s - kind.last_warned_s < kWarnEveryS) return false;
  kind.last_warned_s = now_s;
  return true;
}

void InputMonitor::restart() {
  std::lock_guard<std::mutex> lock(mutex_);
  last_accepted_s_ = -1.0;
}

double InputMonitor::silentFor(double now_s) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_accepted_s_ < 0.0 ? -1.0 : now_s - last_accepted_s_;
}

bool InputMonitor::stale(double now_s) const {
  const double silent_s = silentFor(now_s);
  return stale_after_s_ > 0.0 && silent_s > stale_after_s_;
}

std::uint64_t InputMonitor::acceptedCount() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return accepted_count_;
}

std::uint64_t InputMonitor::issueCount() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return issue_count_;
}

void InputMonitor::report(double now_s, diagnostic_updater::DiagnosticStatusWrapper& status) const {
  std::lock_guard<std::mutex> lock(mutex_);
  status.add(topic_ + " accepted", accepted_count_);
  status.add(topic_ + " issues", issue_count_);
  for (const auto& [kind, counts] : kinds_) {
    status.add(topic_ + " issues: " + kind, counts.count);
  }
  if (accepted_count_ == 0) {
    status.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN, "no messages on " + topic_ + " yet");
  } else if (last_accepted_s_ >= 0.0) {
    const double age_s = now_s - last_accepted_s_;
    status.add(topic_ + " age [s]", age_s);
    if (stale_after_s_ > 0.0 && age_s > stale_after_s_) {
      char silent[32];
      std::snprintf(silent, sizeof(silent), " silent for %.1f s", age_s);
      status.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN, topic_ + silent);
    }
  }
  if (issue_count_ > 0) {
    status.add(topic_ + " last issue", last_issue_);
    status.add(topic_ + " last issue age [s]", now_s - last_issue_s_);
    if (now_s - last_issue_s_ < warn_clear_after_s_) {
      status.mergeSummary(diagnostic_msgs::DiagnosticStatus::WARN, last_issue_);
    }
  }
}

}  // namespace rfgo::ros_adapter
