#pragma once
/// @file trajectory_writers.h
/// Row-by-row writers of the rfgo trajectory CSV and TUM formats (docs/formats.md), for outputs that are
/// streamed (rfgo_replay) rather than held in memory. writeRfgoTrajectoryCsv / writeTumTrajectory
/// (trajectory_io.h) write a whole Trajectory with the same code.

#include <Eigen/Core>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "rfgo/common/geodesy.h"
#include "rfgo/eval/trajectory.h"

namespace rfgo::eval {

/// The optional column groups of an rfgo trajectory CSV (position and time are always written).
struct RfgoCsvColumns {
  bool velocity = false, attitude = false, position_std = false, velocity_std = false, attitude_std = false;
  bool integrity = false;  ///< cov_east_north_m2, hpl_m, vpl_m
  std::vector<std::string> extra;
  /// The groups that at least one point of `trajectory` has, and its extra columns.
  static RfgoCsvColumns of(const Trajectory& trajectory);
};

/// Writes an rfgo trajectory CSV one point at a time. The header goes out with the first point (or at
/// finish()): its "# enu_origin" is `enu_origin`, else the first point's position. A point's absent
/// values are written empty.
class RfgoCsvStreamWriter {
 public:
  RfgoCsvStreamWriter(std::ostream& stream, RfgoCsvColumns columns, std::optional<geodesy::Geodetic> enu_origin,
                      int position_decimals = 4);
  void write(const TrajectoryPoint& point);
  /// Writes the header if no point was written.
  void finish();

 private:
  void writeHeader(const geodesy::Geodetic& origin);
  std::ostream& stream_;
  RfgoCsvColumns columns_;
  std::optional<geodesy::Geodetic> origin_;
  int position_decimals_;
  std::optional<geodesy::LocalEnuFrame> frame_;
};

/// Writes a TUM file one point at a time (GPST seconds, ENU of the origin, attitude or identity).
class TumStreamWriter {
 public:
  TumStreamWriter(std::ostream& stream, const geodesy::Geodetic& enu_origin);
  void write(const TrajectoryPoint& point);

 private:
  std::ostream& stream_;
  geodesy::LocalEnuFrame frame_;
};

}  // namespace rfgo::eval
