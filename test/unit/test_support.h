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

}  // namespace rfgo::test

/// Skips the current test with a visible message when a shared data file is missing.
#define RFGO_REQUIRE_SHARED_DATA(variable, relative_path)                                           \
  const std::filesystem::path variable = ::rfgo::test::sharedDataFile(relative_path);                 \
  if (variable.empty()) {                                                                             \
    GTEST_SKIP() << "shared data file " << (relative_path)                                           \
                 << " not found (set RFGO_DATA or place the data at ../shared/data)";                \
  }
