// Pseudorange, Doppler and clock factors: residuals against an independent computation, Jacobians against
// central differences.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "numeric_jacobian.h"
#include "rfgo/estimator/body_origin_antenna_factors.h"
#include "rfgo/estimator/clock_factors.h"
#include "rfgo/estimator/doppler_factor.h"
#include "rfgo/estimator/pseudorange_factor.h"
#include "rfgo/gnss/observation_model.h"

namespace rfgo::estimator {
namespace {

const geodesy::LocalEnuFrame& tstFrame() {
  static const geodesy::LocalEnuFrame frame(
      geodesy::Geodetic{geodesy::degToRad(22.3011), geodesy::degToRad(114.1790), 6.0});
  return frame;
}

GnssMeasurement makeMeasurement() {
  GnssMeasurement measurement;
  measurement.satellite = {gnss::Constellation::kGps, 5};
  measurement.satellite_position_ecef_m = {-12611434.0, 13413103.0, 19924586.0};
  measurement.satellite_velocity_ecef_m_per_s = {-1712.0, -2054.0, 290.0};
  measurement.pseudorange_sigma_m = 2.5;
  measurement.range_rate_sigma_m_per_s = 0.3;
  return measurement;
}

TEST(PseudorangeFactor, ResidualIsMeasuredMinusPredicted) {
  GnssMeasurement measurement = makeMeasurement();
  const Eigen::Vector3d position_enu(12.0, -30.0, 1.5);
  const Eigen::Quaterniond orientation(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d lever_arm(0.3, -0.1, 1.2);
  const double clock_bias_m = 1234.5;
  const Eigen::Vector3d antenna_ecef = tstFrame().enuToEcef(position_enu + orientation * lever_arm);
  // Independent range: the satellite rotated by Omega_e tau about z (the exact Sagnac form), plain distance.
  double true_range = (measurement.satellite_position_ecef_m - antenna_ecef).norm();
  for (int i = 0; i < 5; ++i) {
    const double angle = 7.2921151467e-5 * true_range / 299792458.0;
    const Eigen::Vector3d rotated = Eigen::AngleAxisd(-angle, Eigen::Vector3d::UnitZ()) * measurement.satellite_position_ecef_m;
    true_range = (rotated - antenna_ecef).norm();
  }
  // A corrected pseudorange with a 7 m error relative to the model.
  measurement.corrected_pseudorange_m = true_range + clock_bias_m + 7.0;
  const PseudorangeFactor factor(measurement, tstFrame(), lever_arm);
  const double q[4] = {orientation.x(), orientation.y(), orientation.z(), orientation.w()};
  EXPECT_NEAR(factor.residualMetres(position_enu.data(), q, &clock_bias_m), 7.0, 1e-3);  // first-order Sagnac
}

TEST(PseudorangeFactor, JacobiansMatchNumericalDifferentiation) {
  GnssMeasurement measurement = makeMeasurement();
  measurement.corrected_pseudorange_m = 22345678.9;
  const PseudorangeFactor factor(measurement, tstFrame(), Eigen::Vector3d(0.4, 0.2, 1.1));
  const Eigen::Quaterniond orientation = Eigen::Quaterniond(0.9, 0.1, -0.2, 0.35).normalized();
  std::vector<test::RowMajorMatrix> numeric;
  const auto analytic = test::compareJacobians(
      factor, {{10.0, -20.0, 3.0}, {orientation.x(), orientation.y(), orientation.z(), orientation.w()}, {100.0}},
      &numeric, 1e-2);  // large ranges: a small step drowns in rounding
  for (std::size_t b = 0; b < analytic.size(); ++b) {
    EXPECT_LT((analytic[b] - numeric[b]).cwiseAbs().maxCoeff(), 1e-6) << "block " << b << "\n" << analytic[b]
                                                                        << "\n" << numeric[b];
  }
  EXPECT_GT(analytic[1].cwiseAbs().maxCoeff(), 1e-3) << "the lever arm must make the orientation observable";
}

TEST(DopplerFactor, ResidualAndJacobians) {
  GnssMeasurement measurement = makeMeasurement();
  const Eigen::Vector3d position_enu(5.0, 8.0, -1.0), velocity_enu(9.0, -4.0, 0.2);
  const double drift = -55.0;
  const Eigen::Vector3d receiver_ecef = tstFrame().enuToEcef(position_enu);
  const Eigen::Vector3d velocity_ecef = tstFrame().rotateEnuToEcef(velocity_enu);
  // The factor's prediction is the time derivative of the observation model's range (checked against a
  // finite difference in test_observation_model.cpp); here, a closed form written out independently.
  const Eigen::Vector3d& s = measurement.satellite_position_ecef_m;
  const Eigen::Vector3d& sv = measurement.satellite_velocity_ecef_m_per_s;
  const Eigen::Vector3d& r = receiver_ecef;
  const Eigen::Vector3d& rv = velocity_ecef;
  const double omega_over_c = 7.2921151467e-5 / 299792458.0;
  const double rate = (s - r).normalized().dot(sv - rv) +
                      omega_over_c * (sv.x() * r.y() + s.x() * rv.y() - sv.y() * r.x() - s.y() * rv.x());
  measurement.corrected_range_rate_m_per_s = rate + drift - 0.4;
  const DopplerFactor factor(measurement, tstFrame());  // no lever arm: the antenna is the body origin
  const double identity_xyzw[4] = {0.0, 0.0, 0.0, 1.0}, biases[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  EXPECT_NEAR(factor.residualMetresPerSecond(position_enu.data(), identity_xyzw, velocity_enu.data(), biases, &drift),
              -0.4, 1e-9);

  std::vector<test::RowMajorMatrix> numeric;
  const auto analytic = test::compareJacobians(
      factor, {{5.0, 8.0, -1.0}, {0.0, 0.0, 0.0, 1.0}, {9.0, -4.0, 0.2}, {0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, {drift}},
      &numeric, 1e-3);
  for (std::size_t b = 0; b < analytic.size(); ++b) {
    EXPECT_LT((analytic[b] - numeric[b]).cwiseAbs().maxCoeff(), 1e-6) << "block " << b;
  }
}

TEST(BodyOriginFactors, JacobiansMatchNumericalDifferentiationAndTheFullFactorsAtAnyOrientation) {
  GnssMeasurement measurement = makeMeasurement();
  measurement.corrected_pseudorange_m = 22345678.9;
  measurement.corrected_range_rate_m_per_s = -431.7;
  const PseudorangeFactor pseudorange(measurement, tstFrame(), Eigen::Vector3d::Zero());
  const DopplerFactor doppler(measurement, tstFrame(), Eigen::Vector3d::Zero(), Eigen::Vector3d(0.1, -0.3, 0.6));
  const BodyOriginPseudorangeFactor body_pseudorange(&pseudorange);
  const BodyOriginDopplerFactor body_doppler(&doppler);
  const std::vector<double> position = {10.0, -20.0, 3.0}, velocity = {9.0, -4.0, 0.2}, clock = {100.0}, drift = {-55.0};

  std::vector<test::RowMajorMatrix> numeric;
  auto analytic = test::compareJacobians(body_pseudorange, {position, clock}, &numeric, 1e-2);
  for (std::size_t b = 0; b < analytic.size(); ++b) {
    EXPECT_LT((analytic[b] - numeric[b]).cwiseAbs().maxCoeff(), 1e-6) << "pseudorange block " << b;
  }
  analytic = test::compareJacobians(body_doppler, {position, velocity, drift}, &numeric, 1e-3);
  for (std::size_t b = 0; b < analytic.size(); ++b) {
    EXPECT_LT((analytic[b] - numeric[b]).cwiseAbs().maxCoeff(), 1e-6) << "Doppler block " << b;
  }

  // The full factors at an arbitrary orientation and gyro bias give the same residuals: nothing is lost by
  // leaving those blocks out.
  const Eigen::Quaterniond orientation = Eigen::Quaterniond(0.9, 0.1, -0.2, 0.35).normalized();
  const double q[4] = {orientation.x(), orientation.y(), orientation.z(), orientation.w()};
  const double biases[6] = {0.01, -0.02, 0.03, 0.004, -0.005, 0.006};
  double full = 0.0, reduced = 0.0;
  const double* full_pseudorange[] = {position.data(), q, clock.data()};
  const double* reduced_pseudorange[] = {position.data(), clock.data()};
  ASSERT_TRUE(pseudorange.Evaluate(full_pseudorange, &full, nullptr));
  ASSERT_TRUE(body_pseudorange.Evaluate(reduced_pseudorange, &reduced, nullptr));
  EXPECT_EQ(full, reduced);
  const double* full_doppler[] = {position.data(), q, velocity.data(), biases, drift.data()};
  const double* reduced_doppler[] = {position.data(), velocity.data(), drift.data()};
  ASSERT_TRUE(doppler.Evaluate(full_doppler, &full, nullptr));
  ASSERT_TRUE(body_doppler.Evaluate(reduced_doppler, &reduced, nullptr));
  EXPECT_EQ(full, reduced);
  EXPECT_NE(full, 0.0);
}

TEST(BodyOriginFactors, AFactorWithALeverArmIsRefused) {
  const PseudorangeFactor pseudorange(makeMeasurement(), tstFrame(), Eigen::Vector3d(0.0, 0.0, 1e-3));
  const DopplerFactor doppler(makeMeasurement(), tstFrame(), Eigen::Vector3d(0.2, 0.0, 0.0));
  EXPECT_FALSE(pseudorange.leverArmIsZero());
  EXPECT_THROW(BodyOriginPseudorangeFactor{&pseudorange}, std::invalid_argument);
  EXPECT_THROW(BodyOriginDopplerFactor{&doppler}, std::invalid_argument);
}

TEST(ClockFactors, ResidualsAndJacobians) {
  ClockModelOptions options;
  const ClockBiasRandomWalkFactor bias_factor(1.0, options);
  double residual;
  const double bias_i = 100.0, drift_i = 3.0, bias_j = 103.5;
  const double* parameters[] = {&bias_i, &drift_i, &bias_j};
  bias_factor.Evaluate(parameters, &residual, nullptr);
  const double sigma = std::sqrt(options.bias_noise_density_m2_per_s + options.drift_noise_density_m2_per_s3 / 3.0);
  EXPECT_NEAR(residual, 0.5 / sigma, 1e-12);
  std::vector<test::RowMajorMatrix> numeric;
  auto analytic = test::compareJacobians(bias_factor, {{bias_i}, {drift_i}, {bias_j}}, &numeric);
  for (std::size_t b = 0; b < 3; ++b) EXPECT_NEAR(analytic[b](0, 0), numeric[b](0, 0), 1e-6);
  const ClockDriftRandomWalkFactor drift_factor(2.0, options);
  analytic = test::compareJacobians(drift_factor, {{1.0}, {1.2}}, &numeric);
  for (std::size_t b = 0; b < 2; ++b) EXPECT_NEAR(analytic[b](0, 0), numeric[b](0, 0), 1e-6);
  EXPECT_NEAR(analytic[1](0, 0), 1.0 / std::sqrt(2.0 * options.drift_noise_density_m2_per_s3), 1e-12);
}

}  // namespace
}  // namespace rfgo::estimator
