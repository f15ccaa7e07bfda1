// The Allan deviation against closed forms: a constant rate has zero deviation, a square wave of
// period 2 tau has a known value, a linear ramp gives D tau / sqrt(2), and white noise of density N gives
// N / sqrt(tau) (the header's law, within the estimator's statistical spread).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rfgo/eval/allan_deviation.h"

namespace rfgo::eval {
namespace {

TEST(AllanDeviation, ConstantSignalHasZeroDeviation) {
  EXPECT_NEAR(overlappingAllanDeviation(std::vector<double>(1000, 3.5), 10.0, 2.0), 0.0, 1e-12);
}

TEST(AllanDeviation, LinearDriftGivesRateOverSqrtTwo) {
  // y = D t: consecutive cluster means differ by D tau, so sigma = D tau / sqrt(2).
  std::vector<double> ramp;
  const double rate_hz = 100.0, drift = 0.01;
  for (int k = 0; k < 20000; ++k) ramp.push_back(drift * k / rate_hz);
  EXPECT_NEAR(overlappingAllanDeviation(ramp, rate_hz, 5.0), drift * 5.0 / std::sqrt(2.0), 1e-9);
}

TEST(AllanDeviation, SquareWaveOfPeriodTwoTauHasItsClosedForm) {
  // y = +A for m samples, -A for the next m, with tau = m samples. A window of m samples starting p
  // samples into a +A half has the mean A (1 - 2p/m), and the next window the opposite, so each term is
  // (2 A (1 - 2p/m))^2. Averaged over whole periods (p = 0 .. m-1, twice):
  //   sigma^2 = 2 A^2 (1/m) sum_p (1 - 2p/m)^2 = 2 A^2 (m^2 + 2) / (3 m^2),
  // which tends to A sqrt(2/3) for a continuous square wave.
  const double rate_hz = 100.0, amplitude = 2.0;
  const std::size_t m = 50, periods = 40;
  std::vector<double> square;
  // terms = N + 1 - 2m is then exactly `periods` whole periods of 2m samples.
  for (std::size_t k = 0; k < 2 * m * periods + 2 * m - 1; ++k) square.push_back((k / m) % 2 == 0 ? amplitude : -amplitude);
  const double md = static_cast<double>(m);
  const double expected = amplitude * std::sqrt(2.0 * (md * md + 2.0) / (3.0 * md * md));
  EXPECT_NEAR(overlappingAllanDeviation(square, rate_hz, md / rate_hz), expected, 1e-9 * expected);
  EXPECT_NEAR(expected, amplitude * std::sqrt(2.0 / 3.0), 1e-3);  // the continuous limit
  // Over whole periods (tau = 2m samples) every cluster mean is 0: the square wave averages out.
  EXPECT_NEAR(overlappingAllanDeviation(square, rate_hz, 2.0 * md / rate_hz), 0.0, 1e-9);
}

TEST(AllanDeviation, WhiteNoiseFollowsDensityOverSqrtTau) {
  // White rate noise of density N [unit/sqrt(Hz)] sampled at f_s has the per-sample sigma N sqrt(f_s).
  const double rate_hz = 100.0, density = 0.01;
  std::mt19937 generator(7);
  std::normal_distribution<double> normal(0.0, density * std::sqrt(rate_hz));
  std::vector<double> noise(400000);
  for (double& value : noise) value = normal(generator);
  for (const double tau_s : {0.1, 1.0, 4.0}) {
    // Relative spread of the overlapping estimate ~ 1/sqrt(1.5 N / m): about 2 % at 4 s (m = 400 samples).
    EXPECT_NEAR(overlappingAllanDeviation(noise, rate_hz, tau_s), density / std::sqrt(tau_s), 0.05 * density / std::sqrt(tau_s))
        << "tau " << tau_s;
  }
}

TEST(AllanDeviation, TooShortSeriesIsNan) {
  EXPECT_TRUE(std::isnan(overlappingAllanDeviation(std::vector<double>(10, 1.0), 1.0, 5.0)));
}

}  // namespace
}  // namespace rfgo::eval
