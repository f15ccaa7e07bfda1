#include "rfgo/gnss/line_of_sight.h"

#include <algorithm>
#include <cmath>

#include "rfgo/gnss/observation_model.h"

namespace rfgo::gnss {

LineOfSight computeLineOfSight(const Eigen::Vector3d& satellite, const Eigen::Vector3d& receiver) {
  LineOfSight los;
  los.unit_vector = (satellite - receiver).normalized();
  los.range_m = modelledRangeM(satellite, receiver);
  if (!isKnownReceiverPosition(receiver)) {
    los.azimuth_rad = 0.0;
    los.elevation_rad = geodesy::kPi / 2.0;
    return los;
  }
  const geodesy::Geodetic geodetic = geodesy::ecefToGeodetic(receiver);
  const Eigen::Vector3d enu = geodesy::ecefToEnuRotation(geodetic.latitude_rad, geodetic.longitude_rad) *
                              los.unit_vector;
  double azimuth = std::atan2(enu.x(), enu.y());
  if (azimuth < 0.0) azimuth += 2.0 * geodesy::kPi;
  los.azimuth_rad = azimuth;
  los.elevation_rad = std::asin(std::clamp(enu.z(), -1.0, 1.0));
  return los;
}

}  // namespace rfgo::gnss
