// TimeDifferencedCarrierPhaseFactor: the residual against an independent range computation (the exact Earth
// rotation during the flight), the Jacobians against central differences, the body-origin variant against
// the full factor.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "numeric_jacobian.h"
#include "rfgo/estimator/time_differenced_carrier_phase_factor.h"

namespace rfgo::estimator {
namespace {

constexpr double kSpeedOfLight = 299792458.0;
constexpr double kEarthRotation = 7.2921151467e-5;

const geodesy::LocalEnuFrame& frame() {
  static const geodesy::LocalEnuFrame enu(geodesy::Geodetic{geodesy::degToRad(22.3011), geodesy::degToRad(114.1790), 6.0});
  return enu;
}

// Distance from the satellite, rotated by the Earth's rotation during the flight, to the antenna.
double exactRange(const Eigen::Vector3d& satellite_ecef, const Eigen::Vector3d& antenna_ecef) {
  double range = (satellite_ecef - antenna_ecef).norm();
  for (int i = 0; i < 5; ++i) {
    const double angle = kEarthRotation * range / kSpeedOfLight;
    range = (Eigen::AngleAxisd(-angle, Eigen::Vector3d::UnitZ()) * satellite_ecef - antenna_ecef).norm();
  }
  return range;
}

struct KeyframeState {
  Eigen::Vector3d position_enu;
  Eigen::Quaterniond orientation;
  double clock_bias_m;
  std::array<double, 4> q() const { return {orientation.x(), orientation.y(), orientation.z(), orientation.w()}; }
};

// A measurement whose corrected phase is the exact range + clock + a constant ambiguity term [m].
GnssMeasurement phaseMeasurement(const Eigen::Vector3d& satellite_ecef, const KeyframeState& state,
                                 const Eigen::Vector3d& lever_arm, double ambiguity_m) {
  GnssMeasurement measurement;
  measurement.satellite = {gnss::Constellation::kGps, 5};
  measurement.satellite_position_ecef_m = satellite_ecef;
  const Eigen::Vector3d antenna = frame().enuToEcef(state.position_enu + state.orientation * lever_arm);
  measurement.corrected_carrier_phase_m = exactRange(satellite_ecef, antenna) + state.clock_bias_m + ambiguity_m;
  return measurement;
}

const Eigen::Vector3d kSatelliteBefore(-12611434.0, 13413103.0, 19924586.0);
const Eigen::Vector3d kSatelliteAfter = kSatelliteBefore + Eigen::Vector3d(-1712.0, -2054.0, 290.0);  // 1 s later
const Eigen::Vector3d kLeverArm(0.4, -0.2, 1.1);
const KeyframeState kBefore{{12.0, -30.0, 1.5}, Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ())), 1234.5};
const KeyframeState kAfter{{22.5, -27.0, 1.4}, Eigen::Quaterniond(Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitZ())), 1259.8};

TEST(TimeDifferencedCarrierPhaseFactor, ResidualIsThePhaseChangeTheStatesDoNotExplain) {
  const double ambiguity_m = 0.19029367 * 123456.0;  // cancels
  const GnssMeasurement before = phaseMeasurement(kSatelliteBefore, kBefore, kLeverArm, ambiguity_m);
  GnssMeasurement after = phaseMeasurement(kSatelliteAfter, kAfter, kLeverArm, ambiguity_m);
  after.corrected_carrier_phase_m += 0.012;  // a 12 mm error of the later phase
  const TimeDifferencedCarrierPhaseFactor factor(before, after, frame(), kLeverArm, 0.01);
  const auto q_before = kBefore.q(), q_after = kAfter.q();
  // First-order Sagnac against the exact rotation: the difference of two epochs cancels most of the 1e-4 m.
  EXPECT_NEAR(factor.residualMetres(kBefore.position_enu.data(), q_before.data(), &kBefore.clock_bias_m,
                                    kAfter.position_enu.data(), q_after.data(), &kAfter.clock_bias_m),
              0.012, 2e-4);
  // Moving the later antenna 5 cm towards the satellite shortens the range by 5 cm: the residual grows by it.
  const Eigen::Vector3d towards = frame().rotateEcefToEnu(
      (kSatelliteAfter - frame().enuToEcef(kAfter.position_enu)).normalized());
  const Eigen::Vector3d moved = kAfter.position_enu + 0.05 * towards;
  EXPECT_NEAR(factor.residualMetres(kBefore.position_enu.data(), q_before.data(), &kBefore.clock_bias_m, moved.data(),
                                    q_after.data(), &kAfter.clock_bias_m),
              0.062, 3e-4);
  EXPECT_DOUBLE_EQ(factor.sigmaM(), 0.01);
}

TEST(TimeDifferencedCarrierPhaseFactor, JacobiansMatchCentralDifferences) {
  const GnssMeasurement before = phaseMeasurement(kSatelliteBefore, kBefore, kLeverArm, 3.0);
  const GnssMeasurement after = phaseMeasurement(kSatelliteAfter, kAfter, kLeverArm, 3.0);
  const TimeDifferencedCarrierPhaseFactor factor(before, after, frame(), kLeverArm, 0.014);
  const Eigen::Quaterniond tilted_before = Eigen::Quaterniond(0.9, 0.1, -0.2, 0.35).normalized();
  const Eigen::Quaterniond tilted_after = Eigen::Quaterniond(0.8, -0.15, 0.1, 0.5).normalized();
  std::vector<test::RowMajorMatrix> numeric;
  const auto analytic = test::compareJacobians(
      factor,
      {{12.3, -29.0, 1.7}, {tilted_before.x(), tilted_before.y(), tilted_before.z(), tilted_before.w()}, {1234.0},
       {22.1, -27.3, 1.2}, {tilted_after.x(), tilted_after.y(), tilted_after.z(), tilted_after.w()}, {1260.0}},
      &numeric, 1e-3);  // ranges of 2e7 m: a smaller step drowns in rounding
  ASSERT_EQ(analytic.size(), 6u);
  for (std::size_t b = 0; b < analytic.size(); ++b) {
    EXPECT_LT((analytic[b] - numeric[b]).cwiseAbs().maxCoeff(), 1e-4 * std::max(1.0, numeric[b].cwiseAbs().maxCoeff()))
        << "block " << b << "\nanalytic " << analytic[b] << "\nnumeric  " << numeric[b];
  }
  EXPECT_GT(analytic[1].cwiseAbs().maxCoeff(), 1.0);  // the lever arm makes the orientation matter
}

TEST(TimeDifferencedCarrierPhaseFactor, BodyOriginVariantEqualsTheFullFactorAtAnyOrientation) {
  const GnssMeasurement before = phaseMeasurement(kSatelliteBefore, kBefore, Eigen::Vector3d::Zero(), 0.0);
  GnssMeasurement after = phaseMeasurement(kSatelliteAfter, kAfter, Eigen::Vector3d::Zero(), 0.0);
  after.corrected_carrier_phase_m += 0.03;
  const TimeDifferencedCarrierPhaseFactor full(before, after, frame(), Eigen::Vector3d::Zero(), 0.01);
  const BodyOriginTimeDifferencedCarrierPhaseFactor body_origin(&full);
  const auto q_before = Eigen::Quaterniond(0.6, 0.3, -0.2, 0.7).normalized();
  const double q[4] = {q_before.x(), q_before.y(), q_before.z(), q_before.w()};
  const double* full_blocks[] = {kBefore.position_enu.data(), q, &kBefore.clock_bias_m,
                                 kAfter.position_enu.data(), q, &kAfter.clock_bias_m};
  const double* reduced_blocks[] = {kBefore.position_enu.data(), &kBefore.clock_bias_m, kAfter.position_enu.data(),
                                    &kAfter.clock_bias_m};
  double full_residual = 0.0, reduced_residual = 0.0;
  full.Evaluate(full_blocks, &full_residual, nullptr);
  body_origin.Evaluate(reduced_blocks, &reduced_residual, nullptr);
  EXPECT_NEAR(reduced_residual, full_residual, 1e-12);
  EXPECT_NEAR(full_residual * 0.01, 0.03, 2e-4);
  std::vector<test::RowMajorMatrix> numeric;
  const auto analytic = test::compareJacobians(
      body_origin, {{12.0, -30.0, 1.5}, {1234.5}, {22.5, -27.0, 1.4}, {1259.8}}, &numeric, 1e-3);
  for (std::size_t b = 0; b < analytic.size(); ++b) {
    EXPECT_LT((analytic[b] - numeric[b]).cwiseAbs().maxCoeff(), 1e-4 * std::max(1.0, numeric[b].cwiseAbs().maxCoeff()));
  }
  const TimeDifferencedCarrierPhaseFactor with_lever_arm(before, after, frame(), kLeverArm, 0.01);
  EXPECT_THROW(BodyOriginTimeDifferencedCarrierPhaseFactor{&with_lever_arm}, std::invalid_argument);
}

TEST(TimeDifferencedCarrierPhaseFactor, RefusesAMissingPhaseOrANonPositiveSigma) {
  const GnssMeasurement before = phaseMeasurement(kSatelliteBefore, kBefore, kLeverArm, 0.0);
  GnssMeasurement without_phase = before;
  without_phase.corrected_carrier_phase_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(TimeDifferencedCarrierPhaseFactor(before, without_phase, frame(), kLeverArm, 0.01), std::invalid_argument);
  EXPECT_THROW(TimeDifferencedCarrierPhaseFactor(before, before, frame(), kLeverArm, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace rfgo::estimator
