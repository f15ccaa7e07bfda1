// The YAML configuration against its schema: config/rfgo.yaml lists every key with its built-in default,
// every key written is read back, every shipped file loads, each section fills its module's part of
// RfgoConfiguration, and bad input names the file, line and key.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "rfgo/common/input_error.h"
#include "rfgo/app/configuration_loader.h"
#include "rfgo/app/rfgo_configuration_schema.h"
#include "rfgo/common/yaml_options.h"

namespace rfgo::app {
namespace {

using estimator::EstimatorOptions;

namespace fs = std::filesystem;

const std::string kReferenceFile = std::string(RFGO_SOURCE_DIR) + "/config/rfgo.yaml";

/// Every scalar of a YAML tree by its path ("gnss.variance.cn0_std_m", "imu.antenna_lever_arm_body_m[1]").
void flatten(const YAML::Node& node, const std::string& path, std::map<std::string, std::string>* out) {
  if (node.IsMap()) {
    for (const auto& entry : node) flatten(entry.second, (path.empty() ? "" : path + ".") + entry.first.as<std::string>(), out);
  } else if (node.IsSequence()) {
    (*out)[path + "#size"] = std::to_string(node.size());
    for (std::size_t i = 0; i < node.size(); ++i) flatten(node[i], path + "[" + std::to_string(i) + "]", out);
  } else {
    (*out)[path] = node.IsNull() ? "" : node.as<std::string>();
  }
}

std::map<std::string, std::string> flattenText(const std::string& yaml_text) {
  std::map<std::string, std::string> out;
  flatten(YAML::Load(yaml_text), "", &out);
  return out;
}

bool sameValue(const std::string& a, const std::string& b) {
  if (a == b) return true;
  char* end_a = nullptr;
  char* end_b = nullptr;
  const double x = std::strtod(a.c_str(), &end_a), y = std::strtod(b.c_str(), &end_b);
  if (a.empty() || b.empty() || *end_a != '\0' || *end_b != '\0') return false;
  return std::fabs(x - y) <= 1e-12 * std::max(std::fabs(x), std::fabs(y));
}

std::string readFile(const std::string& path) {
  std::ifstream stream(path);
  return std::string((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
}

TEST(ConfigLoader, ReferenceFileListsEveryKeyWithItsBuiltInDefault) {
  const std::map<std::string, std::string> reference = flattenText(readFile(kReferenceFile));
  const std::map<std::string, std::string> defaults = flattenText(rfgoConfigurationToYaml(RfgoConfiguration()));
  ASSERT_GT(defaults.size(), 150u) << "the dump lost sections";
  for (const auto& [key, value] : defaults) {
    const auto found = reference.find(key);
    if (found == reference.end()) {
      ADD_FAILURE() << "config/rfgo.yaml lacks " << key << " (default " << value << "); `rfgo_config` prints it";
    } else {
      EXPECT_TRUE(sameValue(found->second, value)) << key << ": config/rfgo.yaml says " << found->second
                                                   << ", the built-in default is " << value;
    }
  }
  for (const auto& [key, value] : reference) {
    EXPECT_TRUE(defaults.count(key)) << "config/rfgo.yaml has " << key << ", which the schema does not write";
  }
  // Loading the reference file gives exactly the built-in options.
  EXPECT_EQ(rfgoConfigurationToYaml(loadRfgoConfiguration(kReferenceFile)), rfgoConfigurationToYaml(RfgoConfiguration()));
}

TEST(ConfigLoader, EveryShippedConfigurationLoadsAndItsDumpReadsBack) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(std::string(RFGO_SOURCE_DIR) + "/config")) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    RfgoConfiguration configuration;
    ASSERT_NO_THROW(configuration = loadRfgoConfiguration(entry.path().string())) << entry.path();
    for (bool with_comments : {false, true}) {
      const std::string dump = rfgoConfigurationToYaml(configuration, with_comments);
      EXPECT_EQ(rfgoConfigurationToYaml(parseRfgoConfiguration(dump, "dump")), rfgoConfigurationToYaml(configuration))
          << entry.path() << (with_comments ? " (annotated dump)" : "");
    }
  }
  EXPECT_GE(files, 4);
  const EstimatorOptions sim =
      loadRfgoConfiguration(std::string(RFGO_SOURCE_DIR) + "/config/sim_drive.yaml").estimator;
  EXPECT_NEAR(sim.imu_noise.gyro_noise_density_rad_per_s_sqrt_hz, 1.5e-3, 1e-12);  // from noise_file
  EXPECT_TRUE(sim.imu_to_body_rotation.isIdentity(1e-12));  // rfgo_sim writes its IMU in the FLU body
  EXPECT_FALSE(sim.spp.measurement.enabled_constellations[static_cast<int>(gnss::Constellation::kGlonass)]);
  EXPECT_FALSE(sim.spp.measurement.variance.include_ephemeris_variance);
  const EstimatorOptions walk =
      loadRfgoConfiguration(std::string(RFGO_SOURCE_DIR) + "/config/walk_boulder.yaml").estimator;
  EXPECT_NEAR(walk.imu_to_body_rotation(1, 0), 1.0, 1e-12);  // yaw +90 deg: x_imu -> y_body
  EXPECT_EQ(walk.initialization.minimum_satellites, 4);
  EXPECT_DOUBLE_EQ(walk.imu_noise.rate_hz, 150.0);
}

/// A different value for a scalar of the dump, or "" when none is known.
std::string otherValue(const std::string& value) {
  if (value == "true") return "false";
  if (value == "false") return "true";
  char* end = nullptr;
  const double number = std::strtod(value.c_str(), &end);
  if (!value.empty() && *end == '\0') {
    if (number == 0.0) return "1";
    if (std::floor(number) == number && std::fabs(number) < 1e9) return std::to_string(static_cast<long long>(number) + 1);
    char text[32];
    std::snprintf(text, sizeof(text), "%.17g", 0.5 * number);
    return text;
  }
  return "";
}

/// A whole number one lower (for a key whose default is its maximum, e.g. a Barron alpha of 2); "" otherwise.
std::string lowerValue(const std::string& value) {
  char* end = nullptr;
  const double number = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || std::floor(number) != number || std::fabs(number) >= 1e9) return "";
  return std::to_string(static_cast<long long>(number) - 1);
}

YAML::Node nodeAt(YAML::Node root, const std::vector<std::string>& keys) {
  YAML::Node node = root;
  for (const std::string& key : keys) node.reset(node[key]);
  return node;
}

/// Changes each written key in turn: the dump of what was read must change in that key, and only there.
/// This fails for a key the writer writes but the reader does not read (or reads into another field).
TEST(ConfigLoader, EveryWrittenKeyIsRead) {
  const std::string baseline_text = rfgoConfigurationToYaml(RfgoConfiguration());
  const std::map<std::string, std::string> baseline = flattenText(baseline_text);
  const std::vector<std::string> choice_values = {"cauchy", "huber", "paper", "unit_curvature", "gps_for_all", "native",
                                                  "euler",  "midpoint", "dense_schur", "sparse_normal_cholesky",
                                                  "independent_per_constellation", "shared_with_inter_system_bias",
                                                  "eigen_sparse", "suite_sparse", "cx_sparse", "sparse_qr", "normal_equations", "model",
                                                  "clustered_sandwich", "scale_mixture", "fixed"};
  int changed_keys = 0, leaves = 0;
  std::function<void(const YAML::Node&, std::vector<std::string>)> walk = [&](const YAML::Node& node,
                                                                             std::vector<std::string> keys) {
    if (node.IsMap()) {
      for (const auto& entry : node) {
        std::vector<std::string> child = keys;
        child.push_back(entry.first.as<std::string>());
        walk(entry.second, child);
      }
      return;
    }
    ++leaves;
    std::string path;
    for (const std::string& key : keys) path += (path.empty() ? "" : ".") + key;
    std::vector<YAML::Node> candidates;
    if (node.IsSequence()) {
      if (node.size() > 1) {  // one element less
        YAML::Node shorter(YAML::NodeType::Sequence);
        for (std::size_t i = 1; i < node.size(); ++i) shorter.push_back(node[i].as<std::string>());
        candidates.push_back(shorter);
      }
      YAML::Node first = YAML::Clone(node);  // another first element
      const std::string other = node.size() > 0 ? otherValue(node[0].as<std::string>()) : "";
      if (!other.empty()) {
        first[0] = other;
        candidates.push_back(first);
      } else {
        YAML::Node replaced(YAML::NodeType::Sequence);
        replaced.push_back("1X");
        candidates.push_back(replaced);
      }
    } else {
      const std::string other = otherValue(node.as<std::string>());
      if (!other.empty()) candidates.push_back(YAML::Node(other));
      if (const std::string lower = lowerValue(node.as<std::string>()); !lower.empty()) candidates.push_back(YAML::Node(lower));
      for (const std::string& choice : choice_values) {
        if (choice != node.as<std::string>()) candidates.push_back(YAML::Node(choice));
      }
    }
    for (const YAML::Node& candidate : candidates) {
      YAML::Node modified = YAML::Load(baseline_text);
      nodeAt(modified, keys) = candidate;
      YAML::Emitter emitter;
      emitter << modified;
      std::string reread;
      try {
        reread = rfgoConfigurationToYaml(parseRfgoConfiguration(emitter.c_str(), "modified"));
      } catch (const InputError&) {
        continue;  // e.g. a kernel name given to linear_solver
      }
      const std::map<std::string, std::string> after = flattenText(reread);
      std::vector<std::string> differences;
      for (const auto& [key, value] : baseline) {
        if (!after.count(key) || !sameValue(after.at(key), value)) differences.push_back(key);
      }
      for (const auto& [key, value] : after) {
        if (!baseline.count(key)) differences.push_back(key);
      }
      if (differences.empty()) continue;  // e.g. an alias of the same value
      for (const std::string& key : differences) {
        EXPECT_EQ(key.rfind(path, 0), 0u) << "setting " << path << " changed " << key;
      }
      ++changed_keys;
      return;
    }
    ADD_FAILURE() << "no change of " << path << " was read back";
  };
  walk(YAML::Load(baseline_text), {});
  EXPECT_EQ(changed_keys, leaves);
  EXPECT_GT(leaves, 110);
}

TEST(ConfigLoader, EachSectionFillsItsModulesPart) {
  const RfgoConfiguration configuration = parseRfgoConfiguration(
      "window_size: 12\nubx: {max_phase_std_index: 3}\nnode: {imu_queue_size: 7, use_datum: true, datum: [1, 2, 3]}\n"
      "baselines: {ekf: {iterations: 4}, batch: {passes: 3}}\n",
      "inline");
  EXPECT_EQ(configuration.estimator.window_size, 12);
  EXPECT_EQ(configuration.ubx.rawx.max_phase_std_index, 3);
  EXPECT_EQ(configuration.node.imu_queue_size, 7);
  EXPECT_TRUE(configuration.node.use_datum);
  EXPECT_DOUBLE_EQ(configuration.node.datum(2), 3.0);
  EXPECT_EQ(configuration.baselines.ekf.iterations, 4);
  EXPECT_EQ(configuration.baselines.batch.passes, 3);
}

/// The estimator's own schema (visit of EstimatorOptions) is the file without the ubx, node and baselines
/// sections, key for key and in the same order.
TEST(ConfigLoader, EstimatorSchemaIsTheFileWithoutTheOtherSections) {
  RfgoConfiguration configuration;
  schema::YamlOptionsWriter estimator_writer(false);
  visit(estimator_writer, configuration.estimator);
  YAML::Node file = YAML::Load(rfgoConfigurationToYaml(configuration));
  std::vector<std::string> file_keys, estimator_keys;
  for (const auto& entry : file) {
    const std::string key = entry.first.as<std::string>();
    if (key != "ubx" && key != "node" && key != "baselines") file_keys.push_back(key);
  }
  for (const auto& entry : YAML::Load(estimator_writer.text())) estimator_keys.push_back(entry.first.as<std::string>());
  EXPECT_EQ(estimator_keys, file_keys);
  for (const char* key : {"ubx", "node", "baselines"}) file.remove(key);
  EXPECT_EQ(flattenText(YAML::Dump(file)), flattenText(estimator_writer.text()));
}

TEST(ConfigLoader, OptionsThatHadNoKeyAreRead) {
  const EstimatorOptions o = parseRfgoConfiguration(
      "imu:\n  time_offset_s: -0.25\n  preintegration: {scheme: euler, duplicate_tolerance_s: 2.0e-6}\n"
      "initialization: {accelerometer_averaging_s: 2.5, clock_bias_std_m: 50}\n"
      "gnss:\n  ephemeris: {galileo_max_age_s: 7200}\n  variance: {glonass_factor: 2, doppler_std_hz: 0.2, minimum_elevation_deg: 10}\n"
      "  troposphere_model: {relative_humidity: 0.5}\n  ionosphere_source: gps_for_all\n  transmit_time_iterations: 5\n"
      "  spp: {max_iterations: 7}\n  raim_max_exclusions: 1\n"
      "clock: {minimum_sigma_m: 0.01}\n",
      "inline").estimator;
  EXPECT_DOUBLE_EQ(o.imu_time_offset_s, -0.25);
  EXPECT_EQ(o.preintegration.scheme, imu::IntegrationScheme::kEuler);
  EXPECT_DOUBLE_EQ(o.preintegration.duplicate_tolerance_s, 2e-6);
  EXPECT_DOUBLE_EQ(o.initialization.accelerometer_averaging_s, 2.5);
  EXPECT_DOUBLE_EQ(o.initialization.clock_bias_std_m, 50.0);
  EXPECT_DOUBLE_EQ(o.ephemeris.galileo_max_age_s, 7200.0);
  EXPECT_DOUBLE_EQ(o.spp.measurement.variance.glonass_factor, 2.0);
  EXPECT_DOUBLE_EQ(o.spp.measurement.variance.doppler_std_hz, 0.2);
  EXPECT_NEAR(o.spp.measurement.variance.minimum_elevation_rad, 10.0 * M_PI / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(o.spp.measurement.troposphere.relative_humidity, 0.5);
  EXPECT_EQ(o.spp.measurement.ionosphere_source, gnss::IonosphereModelSource::kGpsForAll);
  EXPECT_EQ(o.spp.measurement.transmit_time_iterations, 5);
  EXPECT_EQ(o.spp.max_iterations, 7);
  EXPECT_EQ(o.spp.raim_max_exclusions, 1);
  EXPECT_DOUBLE_EQ(o.clock.minimum_sigma_m, 0.01);
}

TEST(ConfigLoader, PartialSectionsKeepDefaults) {
  const EstimatorOptions options =
      parseRfgoConfiguration("solver: {linear_solver: dense_schur}\nrobust:\n  doppler: {scale: 2.5}\n", "inline")
          .estimator;
  EXPECT_EQ(options.solver.linear_solver, ceres::DENSE_SCHUR);
  EXPECT_EQ(options.window_size, EstimatorOptions().window_size);
  EXPECT_EQ(options.pseudorange_loss.type, robust::KernelType::kBarron);
  EXPECT_EQ(options.doppler_loss.type, robust::KernelType::kHuber);
  EXPECT_DOUBLE_EQ(options.doppler_loss.scale, 2.5);
  EXPECT_EQ(rfgoConfigurationToYaml(parseRfgoConfiguration("", "empty")), rfgoConfigurationToYaml(RfgoConfiguration()));
}

TEST(ConfigLoader, OneBarronScalingDefault) {
  const robust::BarronScaling estimator = EstimatorOptions().pseudorange_loss.barron_scaling;
  EXPECT_EQ(estimator, robust::BarronScaling::kUnitCurvature);
  EXPECT_EQ(robust::makeKernelOptions("barron", -0.75, 1.2).barron_scaling, estimator);
  EXPECT_EQ(robust::RobustKernelOptions().barron_scaling, estimator);
  EXPECT_EQ(robust::makeRobustLoss("barron")->options().barron_scaling, estimator);
  // A Barron loss given without `barron_scaling` gets the same scaling as the default loss.
  EXPECT_EQ(parseRfgoConfiguration("robust: {doppler: {loss: barron}}", "inline").estimator.doppler_loss.barron_scaling,
            estimator);
  EXPECT_EQ(
      parseRfgoConfiguration("robust: {pseudorange: {barron_scaling: paper}}", "inline").estimator.pseudorange_loss.barron_scaling,
      robust::BarronScaling::kPaper);
}

void expectError(const std::string& yaml, std::size_t line, const std::string& field, const std::string& message = "") {
  try {
    parseRfgoConfiguration(yaml, "test.yaml");
    ADD_FAILURE() << "no error for:\n" << yaml;
  } catch (const InputError& error) {
    EXPECT_EQ(error.issue().source, "test.yaml");
    EXPECT_EQ(error.issue().line, line) << error.what();
    EXPECT_EQ(error.issue().field, field) << error.what();
    EXPECT_NE(error.issue().message.find(message), std::string::npos) << error.what();
  }
}

TEST(ConfigLoader, UnknownKeysAreRejectedWithTheirLineAtEveryLevel) {
  expectError("window_size: 20\nwindow_sise: 10\n", 2, "window_sise", "unknown key");
  expectError("robust:\n  pseudorange: {loss: barron, alpa: 1}\n", 2, "robust.pseudorange.alpa", "unknown key");
  expectError("robust:\n  adaptive:\n    enable: true\n", 3, "robust.adaptive.enable", "unknown key");
  expectError("gnss:\n  variance:\n    cn0_std_m: 1\n    glonas_factor: 2\n", 4, "gnss.variance.glonas_factor");
  expectError("gnss:\n  signal_priority: {G: [1C], X: [1C]}\n", 2, "gnss.signal_priority.X");
  expectError("gnss:\n  ephemeris:\n    gps_max_age: 7200\n", 3, "gnss.ephemeris.gps_max_age");
  expectError("gnss:\n  spp: {iterations: 3}\n", 2, "gnss.spp.iterations");
  expectError("imu:\n  noise: {rate: 100}\n", 2, "imu.noise.rate");
  expectError("imu:\n  preintegration:\n\n    schema: euler\n", 4, "imu.preintegration.schema");
  expectError("imu:\n  imu_time_offset_s: 0.1\n", 2, "imu.imu_time_offset_s");
  expectError("clock:\n  bias_noise: 1\n", 2, "clock.bias_noise");
  expectError("solver: {max_iterations: 3, time_s: 1}\n", 1, "solver.time_s");
  expectError("initialization:\n  raim: true\n", 2, "initialization.raim");
  expectError("health:\n  maximum_gap_s: 2\n", 2, "health.maximum_gap_s");
}

TEST(ConfigLoader, BadValuesNameTheLineAndTheKey) {
  expectError("robust:\n  pseudorange: {loss: bogus}\n", 2, "robust.pseudorange.loss", "unknown value 'bogus'");
  expectError("robust:\n  doppler:\n    loss: huber\n    scale: -1\n", 4, "robust.doppler.scale", "must be > 0");
  expectError("robust:\n  pseudorange: {alpha: .nan}\n", 2, "robust.pseudorange.alpha");
  expectError("robust:\n  pseudorange: {barron_scaling: papers}\n", 2, "robust.pseudorange.barron_scaling");
  expectError("robust:\n  adaptive: {alpha_min: 2}\n", 2, "robust.adaptive.alpha_min", "below alpha_max");
  expectError("robust:\n  downweight_threshold: 1.5\n", 2, "robust.downweight_threshold", "[0, 1]");
  expectError("window_size: 1\n", 1, "window_size", "[2, 500]");
  expectError("window_size: 10.5\n", 1, "window_size", "not an integer");
  expectError("use_doppler: maybe\n", 1, "use_doppler", "not a boolean");
  expectError("gnss:\n  elevation_mask_deg: 95\n", 2, "gnss.elevation_mask_deg", "[0, 90]");
  expectError("gnss:\n  elevation_mask_deg: -1\n", 2, "gnss.elevation_mask_deg");
  expectError("gnss:\n  constellations: [GPS, Foo]\n", 2, "gnss.constellations", "unknown value 'Foo'");
  expectError("gnss:\n  constellations: []\n", 2, "gnss.constellations", "at least one");
  expectError("gnss:\n  troposphere_model: {relative_humidity: 1.5}\n", 2, "gnss.troposphere_model.relative_humidity");
  expectError("gnss:\n  variance: {elevation_exponent: 0}\n", 2, "gnss.variance.elevation_exponent");
  expectError("gnss:\n  fallback_gps_klobuchar: {alpha: [1, 2, 3]}\n", 2, "gnss.fallback_gps_klobuchar.alpha", "4 numbers");
  expectError("gnss:\n  raim_false_alarm_probability: 1\n", 2, "gnss.raim_false_alarm_probability");
  expectError("gnss:\n  signal_priority: {G: 1C}\n", 2, "gnss.signal_priority.G", "list");
  expectError("imu:\n  noise:\n    gyro_noise_density: -1\n", 3, "imu.noise.gyro_noise_density", "> 0");
  expectError("imu:\n  noise: {rate_hz: 0}\n", 2, "imu.noise.rate_hz");
  expectError("imu:\n  antenna_lever_arm_body_m: [1, 2]\n", 2, "imu.antenna_lever_arm_body_m", "3 numbers");
  expectError("imu:\n  imu_to_body_rpy_deg: [1, x, 2]\n", 2, "imu.imu_to_body_rpy_deg", "not a number");
  expectError("imu:\n  gravity_m_per_s2: -9.8\n", 2, "imu.gravity_m_per_s2");
  expectError("imu:\n  preintegration: {scheme: rk4}\n", 2, "imu.preintegration.scheme", "midpoint, euler");
  expectError("solver: {linear_solver: magic}\n", 1, "solver.linear_solver", "sparse_normal_cholesky");
  expectError("solver: {threads: 0}\n", 1, "solver.threads");
  expectError("initialization: {minimum_satellites: 3}\n", 1, "initialization.minimum_satellites");
  expectError("health: {maximum_imu_gap_s: 0}\n", 1, "health.maximum_imu_gap_s");
  expectError("gnss: 3\n", 1, "gnss", "map");
  expectError("window_size: 20\nuse_doppler: a: b\n", 2, "");  // YAML syntax error
  EXPECT_THROW(loadRfgoConfiguration("/nonexistent/rfgo.yaml"), InputError);
}

TEST(ConfigLoader, ComplexKeysAreInputErrorsWithLineColumnAndSection) {
  // A sequence or map as a key (found by fuzzing: yaml-cpp's "bad conversion" escaped, without file or key).
  const auto expectComplexKey = [](const std::string& yaml, std::size_t line, std::size_t column, const std::string& field,
                                   const std::string& kind) {
    try {
      parseRfgoConfiguration(yaml, "test.yaml");
      ADD_FAILURE() << "no error for:\n" << yaml;
    } catch (const InputError& error) {
      EXPECT_EQ(error.issue().source, "test.yaml");
      EXPECT_EQ(error.issue().line, line) << error.what();
      EXPECT_EQ(error.issue().column, column) << error.what();
      EXPECT_EQ(error.issue().field, field) << error.what();
      EXPECT_EQ(error.issue().message, "a key must be a plain scalar, got " + kind) << error.what();
    }
  };
  expectComplexKey("robust:\n  ? - pseudorange\n  : {alpha: 1}\n", 2, 5, "robust", "a sequence");
  expectComplexKey("window_size: 20\n? {window_size: 10}\n: 1\n", 2, 3, "", "a map");
  expectComplexKey("gnss:\n  variance: {[cn0_std_m]: 1}\n", 2, 14, "gnss.variance", "a sequence");
  expectComplexKey("gnss:\n  signal_priority: {G: [1C], ? [R]: [1C]}\n", 2, 32, "gnss.signal_priority", "a sequence");
  EXPECT_EQ(std::string(InputError({"test.yaml", 2, "robust", "a key must be a plain scalar, got a sequence", 5}).what()),
            "test.yaml:2:5: robust: a key must be a plain scalar, got a sequence");
}

TEST(ConfigLoader, ARepeatedKeyIsAnErrorNotASilentlyIgnoredOverride) {
  // yaml-cpp keeps the first of two equal keys: an override appended to a file would do nothing.
  expectError("carrier_phase: {enabled: true}\nwindow_size: 10\ncarrier_phase: {enabled: false}\n", 3, "carrier_phase",
              "repeated key (first at line 1)");
  expectError("solver:\n  max_iterations: 5\n  max_iterations: 7\n", 3, "solver.max_iterations", "repeated key");
  EXPECT_EQ(parseRfgoConfiguration("carrier_phase: {enabled: true}\n", "test.yaml").estimator.carrier_phase.enabled, true);
}

TEST(ConfigLoader, NonScalarValuesWhereOneValueIsExpectedAreTypeErrors) {
  expectError("window_size: [20]\n", 1, "window_size", "not an integer");
  expectError("use_doppler: {a: 1}\n", 1, "use_doppler", "not a boolean");
  expectError("solver:\n  linear_solver: [dense_schur]\n", 2, "solver.linear_solver", "not a text value");
  expectError("robust:\n  pseudorange: {alpha: {a: 1}}\n", 2, "robust.pseudorange.alpha", "not a number");
  expectError("gnss:\n  constellations: [[GPS]]\n", 2, "gnss.constellations", "not a text value");
  expectError("gnss:\n  fallback_gps_klobuchar: {alpha: [1, 2, [3], 4]}\n", 2, "gnss.fallback_gps_klobuchar.alpha",
              "not a number");
  expectError("imu:\n  noise_file: {path: noise.yaml}\n", 2, "imu.noise_file", "not a text value");
}

TEST(ConfigLoader, NoiseFileIsStrictAndRelativeToTheConfiguration) {
  const fs::path directory = fs::temp_directory_path() / ("rfgo_config_test_" + std::to_string(::getpid()));
  fs::create_directories(directory / "sub");
  const std::string densities = "gyro_noise_density: 2e-3\ngyro_random_walk: 3e-5\naccel_noise_density: 4e-2\n";
  std::ofstream(directory / "sub" / "noise.yaml") << densities << "accel_random_walk: 5e-4\n";
  std::ofstream(directory / "rfgo.yaml") << "imu:\n  noise_file: sub/noise.yaml\n  noise: {rate_hz: 200}\n";
  const EstimatorOptions options = loadRfgoConfiguration((directory / "rfgo.yaml").string()).estimator;
  EXPECT_DOUBLE_EQ(options.imu_noise.gyro_noise_density_rad_per_s_sqrt_hz, 2e-3);
  EXPECT_DOUBLE_EQ(options.imu_noise.accel_bias_random_walk_m_per_s3_sqrt_hz, 5e-4);
  EXPECT_DOUBLE_EQ(options.imu_noise.rate_hz, 200.0);  // `noise` overrides the file

  const auto expectNoiseError = [&](const std::string& content, std::size_t line, const std::string& field) {
    std::ofstream(directory / "sub" / "noise.yaml") << content;
    try {
      loadRfgoConfiguration((directory / "rfgo.yaml").string());
      ADD_FAILURE() << "no error for:\n" << content;
    } catch (const InputError& error) {
      EXPECT_EQ(error.issue().source, (directory / "sub" / "noise.yaml").string()) << error.what();
      EXPECT_EQ(error.issue().line, line) << error.what();
      EXPECT_EQ(error.issue().field, field) << error.what();
    }
  };
  expectNoiseError(densities + "accel_random_walk: 5e-4\nacc_n: 1\n", 5, "acc_n");  // unknown key
  expectNoiseError(densities, 1, "accel_random_walk");                              // missing key
  expectNoiseError(densities + "accel_random_walk: 0\n", 4, "accel_random_walk");    // out of range
  expectNoiseError(densities + "accel_random_walk: 5e-4\n? [acc_n]\n: 1\n", 5, "");   // complex key
  expectNoiseError(densities + "accel_random_walk: [5e-4]\n", 4, "accel_random_walk"); // not one value
  fs::remove_all(directory);
}

}  // namespace
}  // namespace rfgo::app
