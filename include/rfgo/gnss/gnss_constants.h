#pragma once
/// @file gnss_constants.h
/// Physical constants of the GNSS interface documents and the carrier frequency of each RINEX signal code.
///
/// Each constellation defines its own gravitational constant and Earth rotation rate for its broadcast orbit:
///   GPS / QZSS   IS-GPS-200 20.3.3.4.3:  mu = 3.986005e14 m^3/s^2,   Omega_e = 7.2921151467e-5 rad/s
///   Galileo      OS SIS ICD 5.1.1:        mu = 3.986004418e14 m^3/s^2, Omega_e = 7.2921151467e-5 rad/s
///   BeiDou       BDS-SIS-ICD B1I 5.2.4:   mu = 3.986004418e14 m^3/s^2, Omega_e = 7.2921150e-5 rad/s
///   GLONASS      ICD 2008 A.3.1.2 (PZ-90): mu = 3.9860044e14 m^3/s^2,  Omega_e = 7.292115e-5 rad/s

#include <string>

#include "rfgo/gnss/satellite_id.h"

namespace rfgo::gnss {

/// Speed of light in vacuum [m/s] (the one definition in rfgo). The WGS-84 Earth rotation rate is
/// geodesy::Wgs84::kEarthRotationRateRadPerS, GPST - UTC is kCurrentGpsMinusUtcSeconds / LeapSecondTable.
constexpr double kSpeedOfLightMPerS = 299792458.0;

/// Orbit constants of one constellation.
struct OrbitConstants {
  double gravitational_constant_m3_per_s2;
  double earth_rotation_rate_rad_per_s;
};

/// The broadcast-orbit constants of a constellation (GPS values for SBAS/NavIC).
OrbitConstants orbitConstants(Constellation constellation);

/// Carrier frequencies [Hz].
constexpr double kGpsL1FrequencyHz = 1575.42e6;   ///< GPS L1, Galileo E1, BeiDou B1C, QZSS L1
constexpr double kGpsL2FrequencyHz = 1227.60e6;
constexpr double kGpsL5FrequencyHz = 1176.45e6;   ///< also Galileo E5a, BeiDou B2a
constexpr double kGalileoE5bFrequencyHz = 1207.14e6;  ///< also BeiDou B2I / B2b
constexpr double kGalileoE6FrequencyHz = 1278.75e6;
constexpr double kBeidouB1iFrequencyHz = 1561.098e6;
constexpr double kBeidouB3FrequencyHz = 1268.52e6;
constexpr double kGlonassG1BaseFrequencyHz = 1602.0e6;
constexpr double kGlonassG1ChannelStepHz = 0.5625e6;
constexpr double kGlonassG2BaseFrequencyHz = 1246.0e6;
constexpr double kGlonassG2ChannelStepHz = 0.4375e6;

/// Carrier frequency [Hz] of a RINEX 3 signal code ("1C", "2I", "5Q", ...) of a constellation; GLONASS
/// FDMA bands use the frequency channel k. Returns 0 for an unknown band.
/// BeiDou band "1" with attribute I/Q is B1I (RINEX 3.02 naming), "2" is B1I (RINEX >= 3.03).
double signalFrequencyHz(Constellation constellation, const std::string& signal_code, int glonass_frequency_channel);

}  // namespace rfgo::gnss
