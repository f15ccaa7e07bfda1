#pragma once
/// @file line_of_sight.h
/// Receiver-to-satellite geometry: the unit vector, the modelled range (observation_model.h) and the
/// azimuth/elevation in the receiver's local East-North-Up frame.

#include <Eigen/Core>

#include "rfgo/common/geodesy.h"

namespace rfgo::gnss {

/// Geometry of one satellite seen from the receiver.
struct LineOfSight {
  double range_m = 0.0;              ///< modelledRangeM: Euclidean distance + Sagnac [m]
  Eigen::Vector3d unit_vector = Eigen::Vector3d::Zero();  ///< receiver -> satellite, ECEF
  double azimuth_rad = 0.0;          ///< clockwise from north, [0, 2pi)
  double elevation_rad = 0.0;        ///< above the ellipsoid tangent plane; pi/2 if the receiver is unknown
};

/// Range, unit vector and az/el. A receiver closer than 1000 km to the Earth's centre is "unknown":
/// the elevation is then reported as pi/2 so that a first iteration from the origin keeps every satellite.
LineOfSight computeLineOfSight(const Eigen::Vector3d& satellite_ecef_m, const Eigen::Vector3d& receiver_ecef_m);

/// True when a receiver position is a usable linearization point (|r| > 1000 km).
inline bool isKnownReceiverPosition(const Eigen::Vector3d& receiver_ecef_m) { return receiver_ecef_m.norm() > 1e6; }

}  // namespace rfgo::gnss
