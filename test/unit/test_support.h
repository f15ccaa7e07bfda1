#pragma once
/// Helpers shared by the unit tests: where the real datasets and the built tools are.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace rfgo::test {

/// The shared real-data folder: $RFGO_DATA, or else ../shared/data next to the source tree.
/// Empty when neither exists.
inline std::filesystem::path sharedDataDirectory() {
  if (const char* from_environment = std::getenv("RFGO_DATA"); from_environment && *from_environment) {
    return std::filesystem::path(from_environment);
  }
  const std::filesystem::path beside_repo = std::filesystem::path(RFGO_SOURCE_DIR) / ".." / "shared" / "data";
  if (std::filesystem::is_directory(beside_repo)) return std::filesystem::canonical(beside_repo);
  return {};
}

/// Path of a file in the shared data folder, or empty if it is not there.
inline std::filesystem::path sharedDataFile(const std::string& relative_path) {
  const std::filesystem::path directory = sharedDataDirectory();
  if (directory.empty()) return {};
  const std::filesystem::path file = directory / relative_path;
  return std::filesystem::exists(file) ? file : std::filesystem::path();
}

/// A built rfgo tool (rfgo_spp, rfgo_sim, ...).
inline std::filesystem::path toolPath(const std::string& tool_name) {
  return std::filesystem::path(RFGO_TOOL_DIR) / tool_name;
}

/// How much slower than their nominal pace the real-time rostests publish: $RFGO_TEST_PACE_SCALE (>= 1),
/// else 1. scripts/sanitize.sh sets it, since under ASan the node cannot keep up with 3-30x real time.
/// Only the publishing pace and the wall-time windows of the tests scale; no assertion changes.
inline double paceScale() {
  const char* text = std::getenv("RFGO_TEST_PACE_SCALE");
  if (!text || !*text) return 1.0;
  char* end = nullptr;
  const double scale = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(scale >= 1.0) || scale > 100.0) {
    ADD_FAILURE() << "RFGO_TEST_PACE_SCALE must be a number in [1, 100], got '" << text << "'";
    return 1.0;
  }
  return scale;
}

}  // namespace rfgo::test

/// Skips the current test with a visible message when a shared data file is missing.
#define RFGO_REQUIRE_SHARED_DATA(variable, relative_path)                                           \
  const std::filesystem::path variable = ::rfgo::test::sharedDataFile(relative_path);                 \
  if (variable.empty()) {                                                                             \
    GTEST_SKIP() << "shared data file " << (relative_path)                                           \
                 << " not found (set RFGO_DATA or place the data at ../shared/data)";                \
  }
