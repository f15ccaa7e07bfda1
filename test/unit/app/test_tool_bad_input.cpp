// The bad-input table of the command-line tools, run as a new user would: every case
// gives its exit status and a message naming the file:line or the flag and the field. Errors exit non-zero;
// where going on is right (one bad IMU row, one truncated observation epoch, one NaN row of an estimate),
// the tool warns with a count and uses everything else.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.h"

namespace rfgo {
namespace {

namespace fs = std::filesystem;

struct ToolRun {
  int exit_status = -1;
  std::string error_output;
};

ToolRun runTool(const std::string& command_line, const fs::path& directory) {
  const fs::path log = directory / "stderr.txt";
  const int status = std::system((command_line + " > /dev/null 2> " + log.string()).c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

/// The first `count` lines of a file.
std::vector<std::string> headLines(const fs::path& path, std::size_t count) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; lines.size() < count && std::getline(in, line);) lines.push_back(line);
  return lines;
}

struct Case {
  std::string name;
  std::string command;                 ///< after the tool directory
  int exit_status;
  std::vector<std::string> expected;   ///< substrings of the error output
};

class ToolBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() / ("rfgo_bad_input_" + std::to_string(::getpid()));
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  void runTable(const std::vector<Case>& cases) {
    for (const Case& c : cases) {
      const ToolRun run = runTool(test::toolPath("").string() + c.command, directory_);
      EXPECT_EQ(run.exit_status, c.exit_status) << c.name << "\n" << run.error_output;
      for (const std::string& text : c.expected) {
        EXPECT_NE(run.error_output.find(text), std::string::npos) << c.name << ": expected '" << text << "' in\n"
                                                                  << run.error_output;
      }
    }
  }
  fs::path directory_;
};

TEST_F(ToolBadInput, ReplayImuFilesOptionsAndFlags) {
  RFGO_REQUIRE_SHARED_DATA(obs, "walk_20250828_boulder/rover.obs");
  RFGO_REQUIRE_SHARED_DATA(nav, "walk_20250828_boulder/rover.nav");
  RFGO_REQUIRE_SHARED_DATA(imu, "walk_20250828_boulder/imu.csv");
  const fs::path& d = directory_;
  // 3000 rows of the walk's IMU (about 20 s) and variants of it.
  const std::vector<std::string> rows = headLines(imu, 3001);
  const auto writeRows = [&](const fs::path& path, const std::vector<std::size_t>& order,
                             const std::string& replace_row_100) {
    std::ofstream out(path);
    for (std::size_t index : order) out << (index == 100 && !replace_row_100.empty() ? replace_row_100 : rows[index]) << "\n";
  };
  std::vector<std::size_t> in_order(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) in_order[i] = i;
  writeRows(d / "good.csv", in_order, "");
  writeRows(d / "one_bad_row.csv", in_order, "2381,408641.561,-0.17,-0.06,abc,0.001,-0.002,0.003");
  std::vector<std::size_t> swapped = in_order;  // rows 1500..1999 moved before 1000: 500 + 500 rows out of order
  swapped.erase(swapped.begin() + 1500, swapped.begin() + 2000);
  swapped.insert(swapped.begin() + 1000, in_order.begin() + 1500, in_order.begin() + 2000);
  writeRows(d / "out_of_order.csv", swapped, "");
  writeText(d / "empty.csv", "");
  {
    std::ofstream binary(d / "binary.csv", std::ios::binary);
    for (int i = 0; i < 4096; ++i) binary.put(static_cast<char>((i * 7919 + 13) % 256));
  }
  writeText(d / "alpha.yaml", "robust:\n  pseudorange:\n    alpha: 100\n");
  writeText(d / "mask.yaml", "gnss:\n  elevation_mask_deg: 95\n");
  writeText(d / "complex_key.yaml", "robust:\n  ? - pseudorange\n  : {alpha: 1}\n");
  const std::string replay = "rfgo_replay --quiet --obs " + obs.string() + " --nav " + nav.string() + " --end 408665 -o " +
                             (d / "out").string();
  const std::string good = replay + " --imu " + (d / "good.csv").string();
  runTable({
      {"empty IMU file", replay + " --imu " + (d / "empty.csv").string(), 1, {"empty.csv: no IMU sample (no data row)"}},
      {"binary IMU file", replay + " --imu " + (d / "binary.csv").string(), 1, {"binary.csv: no IMU sample", "none usable"}},
      {"IMU rows out of order", replay + " --imu " + (d / "out_of_order.csv").string(), 1,
       {"out_of_order.csv:1501: gps_tow_s: time", "out of order or duplicate", "500 IMU rows skipped",
        "more than 1 %"}},
      {"one bad IMU row", replay + " --imu " + (d / "one_bad_row.csv").string(), 0,
       {"one_bad_row.csv:101: acc_z: not a finite number: 'abc'", "1 IMU rows skipped", "2999 IMU samples read"}},
      {"alpha 100 in YAML", good + " --config " + (d / "alpha.yaml").string(), 1,
       {"alpha.yaml:3: robust.pseudorange.alpha: must be <= 2 or -.inf, got 100"}},
      {"mask 95 in YAML", good + " --config " + (d / "mask.yaml").string(), 1,
       {"mask.yaml:2: gnss.elevation_mask_deg: must be [0, 90], got 95"}},
      {"complex key in YAML", good + " --config " + (d / "complex_key.yaml").string(), 1,
       {"complex_key.yaml:2:5: robust: a key must be a plain scalar, got a sequence"}},
      {"--window -5", good + " --window -5", 2, {"--window: window_size: must be [2, 500], got -5"}},
      {"--window 5.5", good + " --window 5.5", 2, {"--window: window_size: '5.5' is not an integer"}},
      {"--alpha 100", good + " --alpha 100", 2, {"--alpha: robust.pseudorange.alpha: must be <= 2 or -.inf, got 100"}},
      {"--alpha abc", good + " --alpha abc", 2, {"--alpha: robust.pseudorange.alpha: 'abc' is not a number"}},
      {"--scale 0", good + " --scale 0", 2, {"--scale: robust.pseudorange.scale: must be > 0, got 0"}},
      {"--loss foo", good + " --loss foo", 2, {"--loss: robust.pseudorange.loss: unknown value 'foo'"}},
      {"--linear-solver foo", good + " --linear-solver foo", 2, {"--linear-solver: solver.linear_solver: unknown value 'foo'"}},
      {"--start 12x", good + " --start 12x", 2, {"--start: '12x' is not a number"}},
      {"--imu-offset nan", good + " --imu-offset .nan", 2, {"--imu-offset: imu.time_offset_s: must be any finite number"}},
  });
  // What a good file and a good flag give: a run without warnings; -inf (Welsch) is a valid Barron shape.
  const ToolRun clean = runTool(test::toolPath("").string() + good + " --alpha -inf", directory_);
  EXPECT_EQ(clean.exit_status, 0) << clean.error_output;
  EXPECT_EQ(clean.error_output.find("warning"), std::string::npos) << clean.error_output;
  EXPECT_NE(clean.error_output.find("3000 IMU samples read (0 rows skipped)"), std::string::npos) << clean.error_output;
}

TEST_F(ToolBadInput, ConfigComplexKeysAndNonScalarValues) {
  const fs::path& d = directory_;
  writeText(d / "complex_key.yaml", "robust:\n  ? - pseudorange\n  : {alpha: 1}\n");
  writeText(d / "root_complex_key.yaml", "window_size: 20\n? {window_size: 10}\n: 1\n");
  writeText(d / "list_value.yaml", "solver:\n  linear_solver: [dense_schur]\n");
  writeText(d / "noise.yaml", "gyro_noise_density: 1e-3\ngyro_random_walk: 1e-5\naccel_noise_density: 1e-2\n"
                             "accel_random_walk: 1e-4\n? [rate_hz]\n: 100\n");
  writeText(d / "with_noise.yaml", "imu:\n  noise_file: noise.yaml\n");
  const std::string config = "rfgo_config --config " + d.string() + "/";
  runTable({
      {"complex key in a section", config + "complex_key.yaml", 1,
       {"rfgo_config: " + (d / "complex_key.yaml").string() + ":2:5: robust: a key must be a plain scalar, got a sequence"}},
      {"complex key at the top", config + "root_complex_key.yaml", 1,
       {"root_complex_key.yaml:2:3: a key must be a plain scalar, got a map"}},
      {"list where one value is expected", config + "list_value.yaml", 1,
       {"list_value.yaml:2: solver.linear_solver: not a text value"}},
      {"complex key in the IMU noise file", config + "with_noise.yaml", 1,
       {"noise.yaml:5:3: a key must be a plain scalar, got a sequence"}},
  });
}

TEST_F(ToolBadInput, SppMaskFlagsAndTruncatedEpoch) {
  RFGO_REQUIRE_SHARED_DATA(obs, "urbannav_hk_20190428_tst/rover_ublox_m8t.obs");
  RFGO_REQUIRE_SHARED_DATA(nav, "urbannav_hk_20190428_tst/hksc1180.19n");
  const fs::path& d = directory_;
  // The header and the first epochs, with two observation records of the epoch at line 110 cut out.
  std::vector<std::string> lines = headLines(obs, 289);
  ASSERT_EQ(lines[109].rfind("> 2019  4 28 12 44 42.997", 0), 0u) << lines[109];
  lines.erase(lines.begin() + 114, lines.begin() + 116);
  {
    std::ofstream out(d / "truncated.obs");
    for (const std::string& line : lines) out << line << "\n";
  }
  const std::string spp = "rfgo_spp -q " + obs.string() + " " + nav.string() + " -o " + (d / "out.pos").string();
  runTable({
      {"-m abc", spp + " -m abc", 2, {"-m: elevation_mask_deg: 'abc' is not a number"}},
      {"-m -100", spp + " -m -100", 2, {"-m: elevation_mask_deg: must be [0, 90], got -100"}},
      {"-m 10x", spp + " -m 10x", 2, {"-m: elevation_mask_deg: '10x' is not a number"}},
      {"--irls-threshold -1", spp + " --irls-threshold -1", 2, {"--irls-threshold: irls_threshold: must be > 0, got -1"}},
      {"truncated epoch", "rfgo_spp -q " + (d / "truncated.obs").string() + " " + nav.string() + " -o " +
                              (d / "out.pos").string(), 0,
       {"truncated.obs:110: EPOCH: lists 8 satellites but only 6 records follow",
        "truncated.obs: 1 observation epochs skipped as malformed"}},
  });
}

TEST_F(ToolBadInput, SimScenarioKeysAndValues) {
  const fs::path& d = directory_;
  const fs::path source = fs::path(RFGO_SOURCE_DIR) / "config" / "sim" / "open_sky.yaml";
  const std::string scenario = readText(source);
  ASSERT_NE(scenario.find("speed_kmh: 50}"), std::string::npos);
  fs::copy_file(source.parent_path() / "imu_noise_mems.yaml", d / "imu_noise_mems.yaml");
  writeText(d / "speed.yaml", std::regex_replace(scenario, std::regex("speed_kmh: 50\\}"), "speed_kmh: 5000}",
                                                 std::regex_constants::format_first_only));
  writeText(d / "unknown.yaml", std::regex_replace(scenario, std::regex("seed: 1\n"), "seed: 1\nsped: 3\n"));
  writeText(d / "mask.yaml", std::regex_replace(scenario, std::regex("elevation_mask_deg: 5"), "elevation_mask_deg: 95"));
  writeText(d / "seed.yaml", std::regex_replace(scenario, std::regex("seed: 1\n"), "seed: -3\n"));
  writeText(d / "noise_dir.yaml", std::regex_replace(scenario, std::regex("noise_yaml: imu_noise_mems.yaml"), "noise_yaml: ."));
  // The fuzz finding: a sequence as a key in a mapping (here the first route segment, and the top level).
  ASSERT_NE(scenario.find("    - stop: 30 "), std::string::npos);
  writeText(d / "segment_complex_key.yaml",
            std::regex_replace(scenario, std::regex("    - stop: 30 [^\n]*\n"), "    - stop: 30\n      ? - turn: {angle_deg: 90}\n      : 3\n"));
  writeText(d / "complex_key.yaml", std::regex_replace(scenario, std::regex("seed: 1\n"), "seed: 1\n? - turn: {angle_deg: 90}\n: 3\n"));
  writeText(d / "list_name.yaml", std::regex_replace(scenario, std::regex("name: open_sky\n"), "name: [open_sky]\n"));
  const std::string sim = "rfgo_sim --output-dir " + (d / "out").string() + " --scenario ";
  runTable({
      {"5000 km/h", sim + (d / "speed.yaml").string(), 1,
       {"speed.yaml:17: route.segments[1].straight.speed_kmh: must be (0, 400], got 5000"}},
      {"unknown key", sim + (d / "unknown.yaml").string(), 1, {"unknown.yaml:5: sped: unknown key"}},
      {"mask 95", sim + (d / "mask.yaml").string(), 1, {"mask.yaml:", "gnss.errors.elevation_mask_deg: must be [0, 90], got 95"}},
      {"negative seed", sim + (d / "seed.yaml").string(), 1, {"seed.yaml:4: seed: must be [0, 4294967295], got -3"}},
      {"noise file is a directory", sim + (d / "noise_dir.yaml").string(), 1, {"imu.noise_yaml: not a readable file"}},
      {"complex key in a segment", sim + (d / "segment_complex_key.yaml").string(), 1,
       {"segment_complex_key.yaml:17:9: route.segments[0]: a key must be a plain scalar, got a sequence"}},
      {"complex key at the top", sim + (d / "complex_key.yaml").string(), 1,
       {"complex_key.yaml:5:3: a key must be a plain scalar, got a sequence"}},
      {"list as the name", sim + (d / "list_name.yaml").string(), 1, {"list_name.yaml:3: name: not a text value"}},
      {"--seed 1x", sim + (d / "speed.yaml").string() + " --seed 1x", 2, {"--seed: '1x' is not an integer"}},
  });
}

TEST_F(ToolBadInput, EvalEstimateWithNanAndTextRows) {
  const fs::path& d = directory_;
  std::ostringstream reference, estimate;
  const std::string header = "gps_week,gps_tow_s,lat_deg,lon_deg,height_m\n";
  reference << header;
  estimate << header;
  for (int k = 0; k < 20; ++k) {
    reference << "2051,4670" << k / 10 << "." << k % 10 << ",22.3,114.17,5.0\n";
    const std::string lat = k == 5 ? "nan" : "22.3";
    const std::string lon = k == 8 ? "abc" : "114.17";
    estimate << "2051,4670" << k / 10 << "." << k % 10 << "," << lat << "," << lon << ",5.0\n";
  }
  writeText(d / "reference.csv", reference.str());
  writeText(d / "estimate.csv", estimate.str());
  runTable({
      {"NaN and text rows", "rfgo_eval --reference rfgo:" + (d / "reference.csv").string() +
                                " --estimate est=rfgo:" + (d / "estimate.csv").string(), 0,
       {"warning: ", "skipped 2 record(s)", "estimate.csv:7: lat_deg: not a finite number: 'nan'",
        "estimate.csv:10: lon_deg: not a finite number: 'abc'"}},
      {"--tolerance abc", "rfgo_eval --reference " + (d / "reference.csv").string() + " --estimate e=" +
                              (d / "estimate.csv").string() + " --tolerance abc", 2,
       {"--tolerance: 'abc' is not a number"}},
  });
}

TEST_F(ToolBadInput, BenchmarkFlags) {
  const std::string benchmark = "rfgo_benchmark --scenario unused.yaml --output-dir " + (directory_ / "out").string();
  runTable({
      {"--window -5", benchmark + " --window -5", 2, {"--window: must be [2, 500], got -5"}},
      {"--threads abc", benchmark + " --threads abc", 2, {"--threads: 'abc' is not an integer"}},
      {"--threads 0", benchmark + " --threads 0", 2, {"--threads: must be [1, 256], got 0"}},
      {"--grid-alpha 1:0:0.5", benchmark + " --grid-alpha 1:0:0.5", 2, {"--grid-alpha: MAX is below MIN in 1:0:0.5"}},
      {"--grid-scale 0.1:2:0", benchmark + " --grid-scale 0.1:2:0", 2, {"--grid-scale: must be > 0, got 0"}},
      {"--start-tow 5x", benchmark + " --start-tow 5x", 2, {"--start-tow: '5x' is not a number"}},
      {"--shard 3/2", benchmark + " --grid-search --shard 3/2", 2, {"--shard: K must be at most N, got 3/2"}},
      {"--shard 1", benchmark + " --grid-search --shard 1", 2, {"--shard needs K/N, got 1"}},
      {"--shard without --grid-search", benchmark + " --shard 1/2", 2, {"--shard needs --grid-search"}},
      {"--ubx with --obs", "rfgo_benchmark --ubx a.ubx --obs a.obs --nav a.nav --imu imu.csv --reference span:r.csv", 2,
       {"give --obs or --ubx, not both"}},
  });
}

}  // namespace
}  // namespace rfgo
