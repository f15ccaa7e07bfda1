// The one observation model (observation_model.h): the range rate against a central finite difference of the
// range model over time, on a moving receiver and on satellite orbits from broadcast ephemerides (synthetic and
// the real UrbanNav navigation file), and the gradients against finite differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "rfgo/common/geodesy.h"
#include "rfgo/gnss/ephemeris_store.h"
#include "rfgo/gnss/gnss_constants.h"
#include "rfgo/gnss/observation_model.h"
#include "rfgo/gnss/rinex_nav_reader.h"
#include "synthetic_constellation.h"
#include "test_support.h"

namespace rfgo::gnss {
namespace {

constexpr double kDeg = geodesy::kPi / 180.0;
constexpr double kStepS = 0.5;  // central difference step in time [s]

/// A receiver moving on a straight line p(t) = p0 + v t (ECEF).
struct MovingReceiver {
  Eigen::Vector3d start_m;
  Eigen::Vector3d velocity_m_per_s;
  Eigen::Vector3d at(double t_s) const { return start_m + velocity_m_per_s * t_s; }
};

/// The largest |analytic rate - central difference of the range over time| over the satellites of a store at
/// `time`, for the given receiver (the satellite evaluated by the store at t +- h).
double worstRateError(const EphemerisStore& store, const std::vector<SatelliteId>& satellites, const GnssTime& time,
                      const MovingReceiver& receiver, SagnacRateForm form, int* compared) {
  double worst = 0.0;
  *compared = 0;
  for (const SatelliteId& id : satellites) {
    const SatelliteEvaluation now = store.evaluate(id, time, "1C");
    const SatelliteEvaluation before = store.evaluate(id, time + (-kStepS), "1C");
    const SatelliteEvaluation after = store.evaluate(id, time + kStepS, "1C");
    if (!now.valid || !before.valid || !after.valid) continue;
    const double numeric = (modelledRangeM(after.state.position_m, receiver.at(kStepS)) -
                            modelledRangeM(before.state.position_m, receiver.at(-kStepS))) /
                           (2.0 * kStepS);
    const double analytic = modelledRangeRateMPerS(now.state.position_m, now.state.velocity_m_per_s, receiver.at(0.0),
                                                   receiver.velocity_m_per_s, nullptr, nullptr, form);
    worst = std::max(worst, std::abs(analytic - numeric));
    ++*compared;
  }
  return worst;
}

MovingReceiver fastReceiver() {
  // 30 m/s east-north-up mix at Hong Kong (large enough that the receiver-velocity Sagnac term shows).
  MovingReceiver receiver;
  receiver.start_m = geodesy::geodeticToEcef({22.3 * kDeg, 114.18 * kDeg, 10.0});
  receiver.velocity_m_per_s = Eigen::Vector3d(-21.0, 17.0, 12.0);
  return receiver;
}

TEST(ObservationModel, RangeRateIsTheTimeDerivativeOfTheRangeOnSyntheticOrbits) {
  const GnssTime toe = GnssTime::fromGpsWeekSeconds(2051, 172800.0);
  EphemerisStore store;
  std::vector<SatelliteId> satellites;
  for (const KeplerEphemeris& eph : test::makeConstellation(toe)) {
    store.add(eph);
    satellites.push_back(eph.satellite);
  }
  int compared = 0;
  const double error = worstRateError(store, satellites, toe + 600.0, fastReceiver(), SagnacRateForm::kTimeDerivative,
                                      &compared);
  const double rtklib = worstRateError(store, satellites, toe + 600.0, fastReceiver(), SagnacRateForm::kRtklib243,
                                       &compared);
  std::cout << "synthetic orbits, " << compared << " satellites: max |rate - d range/dt| " << error
            << " m/s (RTKLIB Sagnac-rate sign: " << rtklib << " m/s)\n";
  ASSERT_EQ(compared, static_cast<int>(satellites.size()));
  EXPECT_LT(error, 2e-5);
  // RTKLIB's sign is off by twice the Sagnac rate, millimetres per second: well above the difference error.
  EXPECT_GT(rtklib, 1e-3);
}

TEST(ObservationModel, RangeRateIsTheTimeDerivativeOfTheRangeOnRealOrbits) {
  RFGO_REQUIRE_SHARED_DATA(gps_path, "urbannav_hk_20190428_tst/hksc1180.19n");
  RFGO_REQUIRE_SHARED_DATA(beidou_path, "urbannav_hk_20190428_tst/hksc1180.19b");
  NavigationData navigation = readRinexNavigation(gps_path.string()).data;
  navigation.merge(readRinexNavigation(beidou_path.string()).data);
  ASSERT_FALSE(navigation.kepler.empty());
  EphemerisStore store;
  store.add(navigation);
  std::vector<SatelliteId> satellites;
  for (const KeplerEphemeris& eph : navigation.kepler) {
    if (std::find(satellites.begin(), satellites.end(), eph.satellite) == satellites.end()) {
      satellites.push_back(eph.satellite);
    }
  }
  // The middle of the TST log: 2019-04-28 12:50 GPST.
  const GnssTime time = GnssTime::fromCalendar({2019, 4, 28, 12, 50, 0.0}, TimeSystem::kGps, kCurrentGpsMinusUtcSeconds);
  int compared = 0;
  const double error = worstRateError(store, satellites, time, fastReceiver(), SagnacRateForm::kTimeDerivative, &compared);
  std::cout << "hksc1180.19n/.19b orbits, " << compared << " GPS and BeiDou satellites: max |rate - d range/dt| "
            << error << " m/s\n";
  EXPECT_GE(compared, 25);
  EXPECT_LT(error, 2e-5);
}

TEST(ObservationModel, GradientsMatchFiniteDifferences) {
  const Eigen::Vector3d satellite(-12611434.0, 13413103.0, 19924586.0);
  const Eigen::Vector3d satellite_velocity(-1712.0, -2054.0, 290.0);
  const Eigen::Vector3d receiver = geodesy::geodeticToEcef({22.3 * kDeg, 114.18 * kDeg, 10.0});
  const Eigen::Vector3d receiver_velocity(-21.0, 17.0, 12.0);
  Eigen::Vector3d range_gradient, rate_gradient_position, rate_gradient_velocity;
  modelledRangeM(satellite, receiver, &range_gradient);
  modelledRangeRateMPerS(satellite, satellite_velocity, receiver, receiver_velocity, &rate_gradient_position,
                         &rate_gradient_velocity);
  double worst_range = 0.0, worst_rate_position = 0.0, worst_rate_velocity = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d position_step = 1.0 * Eigen::Vector3d::Unit(axis);   // [m]
    const Eigen::Vector3d velocity_step = 0.1 * Eigen::Vector3d::Unit(axis);   // [m/s]
    const double range_numeric =
        (modelledRangeM(satellite, receiver + position_step) - modelledRangeM(satellite, receiver - position_step)) / 2.0;
    const double rate_position_numeric =
        (modelledRangeRateMPerS(satellite, satellite_velocity, receiver + position_step, receiver_velocity) -
         modelledRangeRateMPerS(satellite, satellite_velocity, receiver - position_step, receiver_velocity)) /
        2.0;
    const double rate_velocity_numeric =
        (modelledRangeRateMPerS(satellite, satellite_velocity, receiver, receiver_velocity + velocity_step) -
         modelledRangeRateMPerS(satellite, satellite_velocity, receiver, receiver_velocity - velocity_step)) /
        0.2;
    worst_range = std::max(worst_range, std::abs(range_gradient(axis) - range_numeric));
    worst_rate_position = std::max(worst_rate_position, std::abs(rate_gradient_position(axis) - rate_position_numeric));
    worst_rate_velocity = std::max(worst_rate_velocity, std::abs(rate_gradient_velocity(axis) - rate_velocity_numeric));
  }
  std::cout << "gradient - central difference: range/position " << worst_range << ", rate/position "
            << worst_rate_position << " 1/s, rate/velocity " << worst_rate_velocity << "\n";
  EXPECT_LT(worst_range, 1e-8);
  EXPECT_LT(worst_rate_position, 1e-12);
  EXPECT_LT(worst_rate_velocity, 1e-9);
  // The Sagnac part of the range gradient is there (Omega_e / c |s| ~ 1e-5).
  EXPECT_GT((range_gradient + (satellite - receiver).normalized()).norm(), 1e-6);
}

// Hand computation: receiver (6378137, 0, 0), satellite (20000 km, 15000 km, 8000 km):
//   Omega_e (x_s y_r - y_s x_r) / c = 7.2921151467e-5 * (0 - 1.5e7 * 6378137) / 299792458
//                                   = -6.9765164e9 / 2.99792458e8 = -23.27115 m;
// the exact rotation of the satellite by Omega_e tau about z gives the same range to sub-mm.
TEST(ObservationModel, SagnacTermByHandAndByTheExactRotation) {
  const Eigen::Vector3d receiver(6378137.0, 0.0, 0.0);
  const Eigen::Vector3d satellite(20000e3, 15000e3, 8000e3);
  EXPECT_NEAR(sagnacCorrectionM(satellite, receiver), -23.27115, 1e-5);
  EXPECT_NEAR(modelledRangeM(satellite, receiver), (satellite - receiver).norm() - 23.27115, 1e-5);
  const double tau = modelledRangeM(satellite, receiver) / 299792458.0;
  const double angle = 7.2921151467e-5 * tau;
  const Eigen::Vector3d rotated(std::cos(angle) * satellite.x() + std::sin(angle) * satellite.y(),
                                -std::sin(angle) * satellite.x() + std::cos(angle) * satellite.y(), satellite.z());
  EXPECT_NEAR((rotated - receiver).norm(), modelledRangeM(satellite, receiver), 1e-3);
}

TEST(ObservationModel, CorrectedMeasurements) {
  // P + c dt_sat - I - T, and -c D / f + c d(dt_sat)/dt.
  EXPECT_NEAR(correctedPseudorangeM(2.2e7, 1e-4, 3.0, 2.5), 2.2e7 + 29979.2458 - 5.5, 1e-6);
  EXPECT_NEAR(rangeRateFromDopplerMPerS(-1000.0, kGpsL1FrequencyHz), 1000.0 * 299792458.0 / 1575.42e6, 1e-9);
  EXPECT_NEAR(dopplerFromRangeRateHz(rangeRateFromDopplerMPerS(-1234.5, kGpsL1FrequencyHz), kGpsL1FrequencyHz),
              -1234.5, 1e-9);
  EXPECT_NEAR(correctedRangeRateMPerS(-1000.0, kGpsL1FrequencyHz, 1e-11),
              1000.0 * 299792458.0 / 1575.42e6 + 299792458.0 * 1e-11, 1e-9);
}

}  // namespace
}  // namespace rfgo::gnss
