#pragma once
/// @file rtklib_pos.h
/// RTKLIB solution files (.pos, as written by rnx2rtkp / rtkrcv / RTKPOST) with geodetic coordinates.
///
/// Reader: header lines start with '%'. A data line is a time followed by latitude [deg], longitude [deg],
/// ellipsoidal height [m], Q, ns, sdn, sde, sdu, sdne, sdeu, sdun [m], age [s], ratio, and optionally
/// vn, ve, vu [m/s] and their sigmas. The time is either "yyyy/mm/dd hh:mm:ss.sss" or "week tow";
/// it is GPST unless the header's column title says UTC ("%  UTC ...") in which case it is converted with
/// the built-in leap seconds. Numbers may be written as floats (Q and ns included). Malformed lines are
/// reported as InputIssue (file, line, field), skipped and counted. ECEF (x/y/z-ecef) files are not read.
/// Writer: the rnx2rtkp layout with "yyyy/mm/dd hh:mm:ss.sss" GPST times, lat/lon/height, Q, ns, the six sd
/// columns, age and ratio.

#include <Eigen/Core>

#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "rfgo/common/input_error.h"
#include "rfgo/gnss/gnss_time.h"

namespace rfgo::eval {

/// RTKLIB solution quality flags (Q column).
enum RtklibQuality : int {
  kQualityNone = 0,
  kQualityFix = 1,
  kQualityFloat = 2,
  kQualitySbas = 3,
  kQualityDgps = 4,
  kQualitySingle = 5,
  kQualityPpp = 6,
  kQualityDeadReckoning = 7,  ///< RTKLIB's SOLQ_DR: no GNSS in the solution (inertial, odometry)
};

/// One solution row.
struct RtklibPosRecord {
  gnss::GnssTime time;          ///< GPST
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double height_m = 0.0;        ///< ellipsoidal
  int quality = kQualityNone;   ///< Q
  int satellites = 0;           ///< ns
  /// sdn, sde, sdu, sdne, sdeu, sdun [m] (RTKLIB's signed square roots of the covariance terms).
  double sd_north_m = 0.0, sd_east_m = 0.0, sd_up_m = 0.0;
  double sd_north_east_m = 0.0, sd_east_up_m = 0.0, sd_up_north_m = 0.0;
  double age_s = 0.0;
  double ratio = 0.0;
  bool has_velocity = false;
  Eigen::Vector3d velocity_neu_m_per_s = Eigen::Vector3d::Zero();  ///< vn, ve, vu when present
};

/// A whole file.
struct RtklibPosFile {
  std::vector<std::string> header_lines;  ///< the '%' lines, as read
  std::vector<RtklibPosRecord> records;
  InputReport report;
};

/// Reads a .pos file. Throws rfgo::InputError when the file cannot be opened.
RtklibPosFile readRtklibPos(const std::string& path);
/// Reads from a stream; `source_name` names it in the issues.
RtklibPosFile readRtklibPos(std::istream& stream, const std::string& source_name);

/// Writes the column-title header (after any caller-provided '%' lines).
void writeRtklibPosHeader(std::ostream& out, const std::vector<std::string>& comment_lines = {});
/// Writes one record in the rnx2rtkp layout.
void writeRtklibPosRecord(std::ostream& out, const RtklibPosRecord& record);

/// Signed square root as RTKLIB writes covariance terms: sign(c) sqrt(|c|).
double rtklibSignedSqrt(double covariance);

/// Builds a record from an ENU covariance [m^2] (sdn, sde, sdu, sdne, sdeu, sdun as RTKLIB computes them).
RtklibPosRecord makeRtklibPosRecord(const gnss::GnssTime& time, double latitude_deg, double longitude_deg,
                                    double height_m, int quality, int satellites,
                                    const Eigen::Matrix3d& covariance_enu_m2);

}  // namespace rfgo::eval
