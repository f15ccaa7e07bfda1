// The receiver clock model: one receiver clock (bias + drift) plus inter-system biases with a slow random
// walk (default), against independent per-constellation clocks. The factor is checked against finite
// differences and its noise against the random-walk variance; on a noisy synthetic GPS + Galileo drive
// (one true receiver clock, zero inter-system bias) the shared model keeps the inter-system bias steady
// where independent clocks let it follow the pseudorange noise, at no loss of position accuracy.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "numeric_jacobian.h"
#include "rfgo/estimator/clock_factors.h"
#include "rfgo/app/offline_replay.h"
#include "synthetic_drive.h"

namespace rfgo::estimator {
namespace {
using app::ReplayResult;
using app::runReplay;

TEST(ClockModel, InterSystemBiasFactorMatchesFiniteDifferencesAndItsVariance) {
  ClockModelOptions options;
  options.inter_system_bias_noise_density_m2_per_s = 4e-3;
  const double dt_s = 0.25;
  const InterSystemBiasRandomWalkFactor factor(dt_s, options);
  // Biases (s,i), (ref,i), (s,j), (ref,j): the inter-system bias goes from 12 - 10 = 2 m to 15.3 - 13 = 2.3 m.
  const std::vector<std::vector<double>> blocks{{12.0}, {10.0}, {15.3}, {13.0}};
  std::vector<test::RowMajorMatrix> numeric;
  const auto analytic = test::compareJacobians(factor, blocks, &numeric);
  for (std::size_t b = 0; b < analytic.size(); ++b) {
    EXPECT_NEAR(analytic[b](0, 0), numeric[b](0, 0), 1e-6) << "block " << b;
  }
  double residual = 0.0;
  const double* pointers[] = {blocks[0].data(), blocks[1].data(), blocks[2].data(), blocks[3].data()};
  factor.Evaluate(pointers, &residual, nullptr);
  // A change of 0.3 m over a random walk of sigma sqrt(q dt) = sqrt(4e-3 * 0.25) = 0.0316 m.
  EXPECT_NEAR(residual, 0.3 / std::sqrt(4e-3 * 0.25), 1e-9);
}

EstimatorOptions noisyDriveOptions(const test::SyntheticDrive& drive, ClockModel model) {
  EstimatorOptions options;
  options.spp.measurement.apply_ionosphere = false;
  options.spp.measurement.apply_troposphere = false;
  options.gravity_m_per_s2 = drive.gravity_m_per_s2;
  options.window_size = 10;
  options.clock.model = model;
  return options;
}

struct ClockRun {
  double inter_system_bias_step_rms_m = 0.0;  ///< RMS epoch-to-epoch change of c_Galileo - c_GPS
  double position_rms_m = 0.0;
  std::size_t running = 0;
};

ClockRun run(const test::SyntheticDrive& drive, ClockModel model) {
  gnss::NavigationData navigation;
  navigation.kepler = drive.ephemerides;
  const ReplayResult result = runReplay(drive.epochs, navigation, drive.imu, noisyDriveOptions(drive, model));
  const geodesy::LocalEnuFrame truth(drive.origin);
  ClockRun out;
  double previous_bias = NAN, step_sum = 0.0, position_sum = 0.0;
  std::size_t steps = 0;
  for (std::size_t e = 0; e < result.solutions.size(); ++e) {
    const EpochSolution& solution = result.solutions[e];
    if (solution.state != EstimatorState::kRunning) continue;
    ++out.running;
    const double bias = solution.receiver_clock_bias_m[static_cast<int>(gnss::Constellation::kGalileo)] -
                        solution.receiver_clock_bias_m[static_cast<int>(gnss::Constellation::kGps)];
    if (std::isfinite(previous_bias) && std::isfinite(bias)) {
      step_sum += (bias - previous_bias) * (bias - previous_bias);
      ++steps;
    }
    previous_bias = bias;
    const double error = (truth.ecefToEnu(solution.position_ecef_m) - drive.positionEnu(static_cast<double>(e))).norm();
    position_sum += error * error;
  }
  out.inter_system_bias_step_rms_m = std::sqrt(step_sum / std::max<std::size_t>(steps, 1));
  out.position_rms_m = std::sqrt(position_sum / std::max<std::size_t>(out.running, 1));
  return out;
}

TEST(ClockModel, SharedClockKeepsTheInterSystemBiasSteady) {
  test::SyntheticDrive drive;
  drive.pseudorange_noise_m = 1.0;
  drive.doppler_noise_hz = 0.2;
  drive.generate();
  const ClockRun shared = run(drive, ClockModel::kSharedClockWithInterSystemBias);
  const ClockRun independent = run(drive, ClockModel::kIndependentPerConstellation);
  std::printf("GPS+Galileo, 1 m pseudorange noise: inter-system bias step RMS shared %.3f m, independent %.3f m; "
              "3D position RMS shared %.3f m, independent %.3f m\n",
              shared.inter_system_bias_step_rms_m, independent.inter_system_bias_step_rms_m, shared.position_rms_m,
              independent.position_rms_m);
  EXPECT_GT(shared.running, drive.epochs.size() * 9 / 10);
  EXPECT_EQ(shared.running, independent.running);
  EXPECT_LT(shared.inter_system_bias_step_rms_m, 0.5 * independent.inter_system_bias_step_rms_m);
  EXPECT_LE(shared.position_rms_m, 1.05 * independent.position_rms_m);
}

}  // namespace
}  // namespace rfgo::estimator
