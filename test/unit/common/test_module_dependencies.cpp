// The modules' include directions: the estimator and the modules below it (common, gnss, imu, robust) include
// none of the modules built on them (baselines, app, sim, eval). The whole-file configuration lives in app, so
// that the estimator's options do not carry the other programs' sections.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace {

TEST(ModuleDependencies, EstimatorAndBelowIncludeNoModuleBuiltOnThem) {
  const std::filesystem::path root(RFGO_SOURCE_DIR);
  const std::regex upper_include(R"(^\s*#\s*include\s*"rfgo/(baselines|app|sim|eval)/)");
  std::size_t files_checked = 0;
  for (const char* module : {"common", "gnss", "imu", "robust", "estimator"}) {
    for (const std::filesystem::path& directory : {root / "include" / "rfgo" / module, root / "src" / "core" / module}) {
      if (!std::filesystem::exists(directory)) continue;
      for (const auto& entry : std::filesystem::recursive_directory_iterator(directory)) {
        const std::string extension = entry.path().extension().string();
        if (!entry.is_regular_file() || (extension != ".h" && extension != ".cpp")) continue;
        ++files_checked;
        std::ifstream stream(entry.path());
        std::string line;
        for (int line_number = 1; std::getline(stream, line); ++line_number) {
          EXPECT_FALSE(std::regex_search(line, upper_include))
              << entry.path().string() << ":" << line_number << " (module " << module << ") includes " << line;
        }
      }
    }
  }
  EXPECT_GT(files_checked, 50u) << "the module sources were not found under " << root;
}

}  // namespace
