#pragma once
/// @file input_monitor.h
/// Counts and age of the messages arriving on one input topic, and its input issues counted by kind
/// (topic field and what was wrong) without a cap, for the node's diagnostics and throttled warnings.
/// The WARN for rejected messages clears once the input has been clean for `warn_clear_after_s`.
/// Thread-safe (the ROS callbacks and the solver thread both report). ROS layer only.

#include <diagnostic_updater/DiagnosticStatusWrapper.h>

#include <cstdint>
#include <map>
#include <mutex>
#include <string>

namespace rfgo::ros_adapter {

class InputMonitor {
 public:
  /// @param topic the resolved topic name, shown in diagnostics and warnings
  /// @param stale_after_s no accepted message for longer than this is a WARN [s] (<= 0: never stale)
  /// @param warn_clear_after_s a rejection WARN clears after this long without rejections [s]
  InputMonitor(std::string topic, double stale_after_s, double warn_clear_after_s);

  /// `now_s`: wall time [s].
  void recordAccepted(double now_s);
  /// A rejected (or partly rejected) message: `field` names the message field, `what` what was wrong.
  /// Returns true when a warning about this kind should be logged now (at most one per kind per 5 s).
  bool recordIssue(double now_s, const std::string& field, const std::string& what);
  /// Forgets the ages (after a reset); counts stay.
  void restart();

  /// Adds key/values and raises the level of `status`.
  void report(double now_s, diagnostic_updater::DiagnosticStatusWrapper& status) const;

  const std::string& topic() const { return topic_; }
  /// Seconds since the last accepted message (wall); < 0 before any.
  double silentFor(double now_s) const;
  /// True when the topic has been silent longer than stale_after_s (after at least one message).
  bool stale(double now_s) const;
  std::uint64_t acceptedCount() const;
  std::uint64_t issueCount() const;

 private:
  struct Kind {
    std::uint64_t count = 0;
    double last_s = -1e300, last_warned_s = -1e300;
  };
  std::string topic_;
  double stale_after_s_, warn_clear_after_s_;
  mutable std::mutex mutex_;
  std::uint64_t accepted_count_ = 0, issue_count_ = 0;
  double last_accepted_s_ = -1.0, last_issue_s_ = -1e300;
  std::string last_issue_;
  std::map<std::string, Kind> kinds_;  ///< by "field: what" (array indices removed)
};

/// "observations[12].pseudorange" -> "observations[].pseudorange": one kind per field, not per element.
std::string issueKind(const std::string& field, const std::string& what);

}  // namespace rfgo::ros_adapter
