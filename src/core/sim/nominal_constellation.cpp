#include "rfgo/sim/nominal_constellation.h"

#include <cmath>
#include <random>
#include <vector>

#include "rfgo/common/geodesy.h"
#include "rfgo/gnss/gnss_constants.h"
#include "rfgo/gnss/measurement_model.h"

namespace rfgo::sim {
namespace {

struct WalkerPattern {
  gnss::Constellation constellation;
  std::vector<int> prns;
  int planes;
  int phasing;
  double inclination_deg;
  double sqrt_semi_major_axis;
  gnss::TimeSystem time_system;
};

std::vector<int> range(int first, int last) {
  std::vector<int> values;
  for (int prn = first; prn <= last; ++prn) values.push_back(prn);
  return values;
}

}  // namespace

gnss::NavigationData nominalConstellation(const gnss::GnssTime& start, const gnss::GnssTime& end,
                                          const NominalConstellationOptions& options) {
  using gnss::Constellation;
  std::vector<WalkerPattern> patterns;
  if (options.gps) patterns.push_back({Constellation::kGps, range(1, 24), 6, 2, 55.0, 5153.7, gnss::TimeSystem::kGps});
  if (options.galileo) {
    patterns.push_back({Constellation::kGalileo, range(1, 24), 3, 1, 56.0, 5440.6, gnss::TimeSystem::kGalileo});
  }
  if (options.beidou) {
    std::vector<int> prns = range(19, 30);
    for (int prn : range(32, 37)) prns.push_back(prn);
    for (int prn : range(41, 46)) prns.push_back(prn);
    patterns.push_back({Constellation::kBeidou, prns, 3, 1, 55.0, 5282.6, gnss::TimeSystem::kBeidou});
  }
  std::mt19937_64 random(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  constexpr double kDegree = geodesy::kPi / 180.0;

  gnss::NavigationData navigation;
  navigation.gps_minus_utc_leap_seconds = gnss::kCurrentGpsMinusUtcSeconds;
  navigation.ionosphere.gps = gnss::broadcastKlobucharFallback();
  navigation.ionosphere.beidou = gnss::broadcastKlobucharFallback();

  for (const WalkerPattern& pattern : patterns) {
    const int total = static_cast<int>(pattern.prns.size());
    const int per_plane = total / pattern.planes;
    // Issue times: multiples of the interval in the constellation's own time scale, covering the span.
    const auto [start_week, start_sow] = start.toSystemWeekSeconds(pattern.time_system, gnss::kCurrentGpsMinusUtcSeconds);
    const gnss::GnssTime week_start = gnss::GnssTime::fromSystemWeekSeconds(pattern.time_system, start_week, 0.0, gnss::kCurrentGpsMinusUtcSeconds);
    const double first_issue_sow = std::floor(start_sow / options.issue_interval_s) * options.issue_interval_s;
    for (int index = 0; index < total; ++index) {
      const int plane = index / per_plane;
      const int slot = index % per_plane;
      const double raan = 2.0 * geodesy::kPi * plane / pattern.planes + 0.3;
      const double mean_anomaly_at_week_start = 2.0 * geodesy::kPi * slot / per_plane +
                                                2.0 * geodesy::kPi * pattern.phasing * plane / total;
      const double eccentricity = 0.002 + 0.008 * uniform(random);
      const double perigee = 2.0 * geodesy::kPi * uniform(random);
      const double af0 = options.satellite_clock_bias_std_s * normal(random);
      const double af1 = options.satellite_clock_drift_std_s_per_s * normal(random);
      const double a = pattern.sqrt_semi_major_axis * pattern.sqrt_semi_major_axis;
      // The constellation's own mu, as the broadcast-orbit algorithm uses it (GPS 3.986005e14).
      const double mu = gnss::orbitConstants(pattern.constellation).gravitational_constant_m3_per_s2;
      const double mean_motion = std::sqrt(mu / (a * a * a));
      int issue = 0;
      for (double sow = first_issue_sow;; sow += options.issue_interval_s, ++issue) {
        const gnss::GnssTime toe = week_start + sow;
        gnss::KeplerEphemeris e;
        e.satellite = {pattern.constellation, pattern.prns[static_cast<std::size_t>(index)]};
        e.toe = toe;
        e.toc = toe;
        e.transmission_time = toe - 600.0;
        e.week = start_week + static_cast<int>(std::floor(sow / gnss::kSecondsPerWeek));
        e.toe_seconds_of_week = std::fmod(sow, gnss::kSecondsPerWeek);
        e.clock_bias_s = af0 + af1 * (toe - week_start);
        e.clock_drift_s_per_s = af1;
        e.sqrt_semi_major_axis_sqrt_m = pattern.sqrt_semi_major_axis;
        e.eccentricity = eccentricity;
        e.inclination_rad = pattern.inclination_deg * kDegree;
        // OMEGA0 carries the node regression since the week start, so consecutive issues agree.
        e.right_ascension_rate_rad_per_s = -8.0e-9;
        e.right_ascension_rad = std::remainder(raan + e.right_ascension_rate_rad_per_s * (toe - week_start), 2.0 * geodesy::kPi);
        e.argument_of_perigee_rad = perigee;
        // Mean anomaly at toe for the pattern's mean argument of latitude (perigee absorbed).
        e.mean_anomaly_rad = std::remainder(mean_anomaly_at_week_start - perigee + mean_motion * (toe - week_start),
                                            2.0 * geodesy::kPi);
        e.iode = (issue * 7 + index) % 256;
        e.iodc = e.iode;
        e.health = 0;
        e.accuracy_m = options.ura_m;
        e.fit_interval_h = 4.0;
        if (pattern.constellation == Constellation::kGalileo) e.data_sources = 517;  // I/NAV E1-B, E5b
        navigation.kepler.push_back(e);
        if (toe > end) break;
      }
    }
  }
  return navigation;
}

}  // namespace rfgo::sim
