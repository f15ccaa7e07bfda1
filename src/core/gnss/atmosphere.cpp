#include "rfgo/gnss/atmosphere.h"

#include <algorithm>
#include <cmath>

#include "rfgo/gnss/gnss_constants.h"

namespace rfgo::gnss {
namespace {
constexpr double kPi = geodesy::kPi;
constexpr double kSecondsPerDay = 86400.0;

double wrapDay(double seconds) {
  double wrapped = std::fmod(seconds, kSecondsPerDay);
  if (wrapped < 0.0) wrapped += kSecondsPerDay;
  return wrapped;
}

double cubic(const std::array<double, 4>& c, double x) { return c[0] + x * (c[1] + x * (c[2] + x * c[3])); }
}  // namespace

double klobucharGpsDelayM(const KlobucharCoefficients& k, const geodesy::Geodetic& receiver, double azimuth_rad,
                          double elevation_rad, double gps_time_of_week_s) {
  if (receiver.height_m < -1000.0 || elevation_rad <= 0.0) return 0.0;
  const double elevation_sc = elevation_rad / kPi;  // semicircles
  const double earth_angle = 0.0137 / (elevation_sc + 0.11) - 0.022;
  double ipp_latitude = receiver.latitude_rad / kPi + earth_angle * std::cos(azimuth_rad);
  ipp_latitude = std::clamp(ipp_latitude, -0.416, 0.416);
  const double ipp_longitude =
      receiver.longitude_rad / kPi + earth_angle * std::sin(azimuth_rad) / std::cos(ipp_latitude * kPi);
  const double geomagnetic_latitude = ipp_latitude + 0.064 * std::cos((ipp_longitude - 1.617) * kPi);
  const double local_time = wrapDay(43200.0 * ipp_longitude + gps_time_of_week_s);
  const double obliquity = 1.0 + 16.0 * std::pow(0.53 - elevation_sc, 3);
  const double amplitude = std::max(0.0, cubic(k.alpha, geomagnetic_latitude));
  const double period = std::max(72000.0, cubic(k.beta, geomagnetic_latitude));
  const double phase = 2.0 * kPi * (local_time - 50400.0) / period;
  double delay_s = 5e-9;
  if (std::abs(phase) < 1.57) delay_s += amplitude * (1.0 - phase * phase / 2.0 + phase * phase * phase * phase / 24.0);
  return kSpeedOfLightMPerS * obliquity * delay_s;
}

double klobucharBeidouDelayM(const KlobucharCoefficients& k, const geodesy::Geodetic& receiver, double azimuth_rad,
                             double elevation_rad, double bdt_time_of_week_s) {
  if (receiver.height_m < -1000.0 || elevation_rad <= 0.0) return 0.0;
  constexpr double kEarthRadiusM = 6378000.0;
  constexpr double kShellHeightM = 375000.0;
  const double ratio_cos = kEarthRadiusM / (kEarthRadiusM + kShellHeightM) * std::cos(elevation_rad);
  const double earth_angle = kPi / 2.0 - elevation_rad - std::asin(ratio_cos);
  const double ipp_latitude =
      std::asin(std::sin(receiver.latitude_rad) * std::cos(earth_angle) +
                std::cos(receiver.latitude_rad) * std::sin(earth_angle) * std::cos(azimuth_rad));
  const double ipp_longitude =
      receiver.longitude_rad + std::asin(std::sin(earth_angle) * std::sin(azimuth_rad) / std::cos(ipp_latitude));
  const double local_time = wrapDay(bdt_time_of_week_s + ipp_longitude * 43200.0 / kPi);
  const double latitude_sc = std::abs(ipp_latitude / kPi);
  const double amplitude = std::max(0.0, cubic(k.alpha, latitude_sc));
  const double period = std::clamp(cubic(k.beta, latitude_sc), 72000.0, 172800.0);
  double vertical_s = 5e-9;
  if (std::abs(local_time - 50400.0) < period / 4.0) {
    vertical_s += amplitude * std::cos(2.0 * kPi * (local_time - 50400.0) / period);
  }
  return kSpeedOfLightMPerS * vertical_s / std::sqrt(1.0 - ratio_cos * ratio_cos);
}

double saastamoinenZenithHydrostaticDelayM(double pressure_hpa, double latitude_rad, double height_m) {
  return 0.0022768 * pressure_hpa / (1.0 - 0.00266 * std::cos(2.0 * latitude_rad) - 0.00028 * height_m / 1000.0);
}

double saastamoinenSlantDelayM(const geodesy::Geodetic& receiver, double elevation_rad,
                               const TroposphereOptions& options) {
  if (elevation_rad <= 0.0) return 0.0;
  if (options.zero_outside_heights && (receiver.height_m < -100.0 || receiver.height_m > 1e4)) return 0.0;
  const double height_m = std::clamp(receiver.height_m, 0.0, 30000.0);
  const double pressure_hpa = 1013.25 * std::pow(1.0 - 2.2557e-5 * height_m, 5.2568);
  const double temperature_k = 15.0 - 6.5e-3 * height_m + 273.16;
  const double vapour_hpa = 6.108 * options.relative_humidity *
                            std::exp((17.15 * temperature_k - 4684.0) / (temperature_k - 38.45));
  const double cos_zenith = std::cos(kPi / 2.0 - elevation_rad);
  const double hydrostatic =
      saastamoinenZenithHydrostaticDelayM(pressure_hpa, receiver.latitude_rad, height_m) / cos_zenith;
  const double wet = 0.002277 * (1255.0 / temperature_k + 0.05) * vapour_hpa / cos_zenith;
  return hydrostatic + wet;
}

}  // namespace rfgo::gnss
