// The YAML configuration: defaults, every shipped file, and errors that name file, line and key.
#include <gtest/gtest.h>

#include <filesystem>

#include "rfgo/common/input_error.h"
#include "rfgo/estimator/config_loader.h"

namespace rfgo::estimator {
namespace {

TEST(ConfigLoader, ReferenceFileEqualsTheBuiltInDefaults) {
  const EstimatorOptions defaults;
  const EstimatorOptions loaded = loadEstimatorOptions(std::string(RFGO_SOURCE_DIR) + "/config/rfgo.yaml");
  EXPECT_EQ(loaded.window_size, defaults.window_size);
  EXPECT_EQ(loaded.pseudorange_loss.type, defaults.pseudorange_loss.type);
  EXPECT_DOUBLE_EQ(loaded.pseudorange_loss.alpha, defaults.pseudorange_loss.alpha);
  EXPECT_DOUBLE_EQ(loaded.pseudorange_loss.scale, defaults.pseudorange_loss.scale);
  EXPECT_EQ(loaded.pseudorange_loss.barron_scaling, defaults.pseudorange_loss.barron_scaling);
  EXPECT_EQ(loaded.doppler_loss.type, defaults.doppler_loss.type);
  EXPECT_DOUBLE_EQ(loaded.doppler_loss.scale, defaults.doppler_loss.scale);
  EXPECT_NEAR(loaded.spp.measurement.elevation_mask_rad, defaults.spp.measurement.elevation_mask_rad, 1e-12);
  EXPECT_EQ(loaded.solver.linear_solver, defaults.solver.linear_solver);
  EXPECT_EQ(loaded.initialization.static_alignment, defaults.initialization.static_alignment);
  EXPECT_DOUBLE_EQ(loaded.health.clock_jump_threshold_m, defaults.health.clock_jump_threshold_m);
  EXPECT_DOUBLE_EQ(loaded.clock.bias_noise_density_m2_per_s, defaults.clock.bias_noise_density_m2_per_s);
  EXPECT_DOUBLE_EQ(loaded.imu_noise.gyro_noise_density_rad_per_s_sqrt_hz, defaults.imu_noise.gyro_noise_density_rad_per_s_sqrt_hz);
}

TEST(ConfigLoader, EveryShippedConfigurationLoads) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(RFGO_SOURCE_DIR) + "/config")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(loadEstimatorOptions(entry.path().string())) << entry.path();
    ++files;
  }
  EXPECT_GE(files, 4);
  const EstimatorOptions sim = loadEstimatorOptions(std::string(RFGO_SOURCE_DIR) + "/config/sim_drive.yaml");
  EXPECT_NEAR(sim.imu_noise.gyro_noise_density_rad_per_s_sqrt_hz, 1.5e-3, 1e-12);  // from noise_file
  EXPECT_TRUE(sim.imu_to_body_rotation.isIdentity(1e-12));  // rfgo_sim writes its IMU in the FLU body
  EXPECT_FALSE(sim.spp.measurement.enabled_constellations[static_cast<int>(gnss::Constellation::kGlonass)]);
}

TEST(ConfigLoader, PartialSectionsKeepDefaults) {
  const EstimatorOptions options = parseEstimatorOptions("solver: {linear_solver: dense_schur}\nrobust:\n", "inline");
  EXPECT_EQ(options.solver.linear_solver, ceres::DENSE_SCHUR);
  EXPECT_EQ(options.window_size, EstimatorOptions().window_size);
  EXPECT_EQ(options.pseudorange_loss.type, robust::KernelType::kBarron);
}

void expectError(const std::string& yaml, std::size_t line, const std::string& field) {
  try {
    parseEstimatorOptions(yaml, "test.yaml");
    FAIL() << "no error for:\n" << yaml;
  } catch (const InputError& error) {
    EXPECT_EQ(error.issue().source, "test.yaml");
    EXPECT_EQ(error.issue().line, line) << error.what();
    EXPECT_EQ(error.issue().field, field) << error.what();
  }
}

TEST(ConfigLoader, ErrorsNameTheLineAndTheKey) {
  expectError("window_size: 20\nwindow_sise: 10\n", 2, "window_sise");                     // typo
  expectError("robust:\n  pseudorange: {loss: barron, alpa: 1}\n", 2, "robust.pseudorange.alpa");
  expectError("robust:\n  pseudorange: {loss: bogus}\n", 0, "robust.pseudorange.loss");
  expectError("window_size: 1\n", 1, "window_size");                                        // out of range
  expectError("imu:\n  noise:\n    gyro_noise_density: -1\n", 3, "imu.noise.gyro_noise_density");
  expectError("gnss:\n  constellations: [GPS, Foo]\n", 2, "gnss.constellations");
  expectError("solver: {linear_solver: magic}\n", 1, "solver.linear_solver");
  expectError("imu:\n  antenna_lever_arm_body_m: [1, 2]\n", 2, "imu.antenna_lever_arm_body_m");
  expectError("use_doppler: maybe\n", 1, "use_doppler");
  EXPECT_THROW(loadEstimatorOptions("/nonexistent/rfgo.yaml"), InputError);
}

}  // namespace
}  // namespace rfgo::estimator
