#include "rfgo/eval/report.h"

#include <algorithm>
#include <iomanip>
#include <ostream>

namespace rfgo::eval {

void printMetricsTable(std::ostream& stream, const std::vector<MethodMetrics>& metrics) {
  std::size_t name_width = 6;
  for (const MethodMetrics& row : metrics) name_width = std::max(name_width, row.method.size());
  const auto flags = stream.flags();
  stream << std::left << std::setw(static_cast<int>(name_width)) << "method" << std::right << std::setw(8) << "avail%"
         << " |" << std::setw(8) << "2D RMSE" << std::setw(7) << "mean" << std::setw(8) << "max" << std::setw(7) << "SD"
         << std::setw(7) << "median" << std::setw(7) << "p95" << " |" << std::setw(8) << "3D RMSE" << std::setw(7) << "mean"
         << std::setw(8) << "max" << std::setw(7) << "SD" << std::setw(7) << "median" << std::setw(7) << "p95" << " |"
         << std::setw(7) << "E RMSE" << std::setw(7) << "N RMSE" << std::setw(7) << "U RMSE" << "   [m]\n";
  stream << std::string(name_width + 8 + 2 + 44 + 2 + 44 + 2 + 21 + 6, '-') << "\n" << std::fixed;
  for (const MethodMetrics& row : metrics) {
    stream << std::left << std::setw(static_cast<int>(name_width)) << row.method << std::right << std::setprecision(1)
           << std::setw(8) << row.availability_percent << " |" << std::setprecision(2) << std::setw(8)
           << row.horizontal.rmse_m << std::setw(7) << row.horizontal.mean_m << std::setw(8) << row.horizontal.max_m
           << std::setw(7) << row.horizontal.standard_deviation_m << std::setw(7) << row.horizontal.median_m << std::setw(7)
           << row.horizontal.percentile95_m << " |" << std::setw(8) << row.spatial.rmse_m << std::setw(7) << row.spatial.mean_m
           << std::setw(8) << row.spatial.max_m << std::setw(7) << row.spatial.standard_deviation_m << std::setw(7)
           << row.spatial.median_m << std::setw(7) << row.spatial.percentile95_m << " |" << std::setw(7) << row.rmse_enu_m.x()
           << std::setw(7) << row.rmse_enu_m.y() << std::setw(7) << row.rmse_enu_m.z() << "\n";
  }
  for (const MethodMetrics& row : metrics) {
    if (row.velocity.count == 0) continue;
    stream << std::left << std::setw(static_cast<int>(name_width)) << row.method << std::right << std::setprecision(3)
           << "  3D velocity error [m/s]: RMSE " << row.velocity.rmse_m << ", median " << row.velocity.median_m
           << ", p95 " << row.velocity.percentile95_m << ", max " << row.velocity.max_m << " (" << row.velocity.count
           << " epochs)\n";
  }
  for (const MethodMetrics& row : metrics) {
    const ConsistencyStatistics& c = row.consistency;
    if (c.count == 0) continue;
    stream << std::left << std::setw(static_cast<int>(name_width)) << row.method << std::right << std::setprecision(2)
           << "  NEES 2D mean " << c.nees_2d_mean << " (consistent: 2), median " << c.nees_2d_median << " (1.39), 3D mean "
           << c.nees_3d_mean << " (3); " << std::setprecision(1) << c.inside_95_percent_2d
           << " % inside the 95 % ellipse (" << c.count << " epochs)\n";
    if (c.protection_level_count == 0) continue;
    stream << std::left << std::setw(static_cast<int>(name_width)) << row.method << std::right << std::setprecision(2)
           << "  protection levels: HPL median " << c.hpl_median_m << " m, VPL median " << c.vpl_median_m
           << " m; misleading information (error > PL): horizontal " << c.misleading_horizontal << ", vertical "
           << c.misleading_vertical << " of " << c.protection_level_count << " epochs\n";
  }
  stream.flags(flags);
}

void writeMetricsCsv(std::ostream& stream, const std::vector<MethodMetrics>& metrics) {
  stream << "method,reference_epochs,matched_epochs,availability_percent,rmse_2d_m,mean_2d_m,max_2d_m,sd_2d_m,"
            "median_2d_m,p95_2d_m,rmse_3d_m,mean_3d_m,max_3d_m,sd_3d_m,median_3d_m,p95_3d_m,rmse_east_m,"
            "rmse_north_m,rmse_up_m,mean_east_m,mean_north_m,mean_up_m,removed_offset_east_m,"
            "removed_offset_north_m,removed_offset_up_m,velocity_epochs,rmse_velocity_3d_m_per_s,median_velocity_3d_m_per_s,"
            "p95_velocity_3d_m_per_s,max_velocity_3d_m_per_s,nees_epochs,nees_2d_mean,nees_2d_median,nees_3d_mean,"
            "inside_95_percent_2d,protection_level_epochs,hpl_median_m,vpl_median_m,misleading_horizontal,"
            "misleading_vertical\n";
  const auto flags = stream.flags();
  stream << std::fixed << std::setprecision(4);
  for (const MethodMetrics& row : metrics) {
    stream << row.method << "," << row.reference_epochs << "," << row.matched_epochs << "," << row.availability_percent;
    for (const ErrorStatistics* statistics : {&row.horizontal, &row.spatial}) {
      stream << "," << statistics->rmse_m << "," << statistics->mean_m << "," << statistics->max_m << ","
             << statistics->standard_deviation_m << "," << statistics->median_m << "," << statistics->percentile95_m;
    }
    for (const Eigen::Vector3d* vector : {&row.rmse_enu_m, &row.mean_enu_m, &row.removed_offset_enu_m}) {
      stream << "," << vector->x() << "," << vector->y() << "," << vector->z();
    }
    stream << "," << row.velocity.count << "," << row.velocity.rmse_m << "," << row.velocity.median_m << ","
           << row.velocity.percentile95_m << "," << row.velocity.max_m;
    const ConsistencyStatistics& c = row.consistency;
    stream << "," << c.count << "," << c.nees_2d_mean << "," << c.nees_2d_median << "," << c.nees_3d_mean << ","
           << c.inside_95_percent_2d << "," << c.protection_level_count << "," << c.hpl_median_m << ","
           << c.vpl_median_m << "," << c.misleading_horizontal << "," << c.misleading_vertical << "\n";
  }
  stream.flags(flags);
}

void writeErrorsCsv(std::ostream& stream, const std::vector<std::string>& methods, const std::vector<MatchResult>& matches) {
  stream << "method,gps_week,gps_tow_s,err_east_m,err_north_m,err_up_m,err_2d_m,err_3d_m,nees_2d,hpl_m,vpl_m\n";
  const auto flags = stream.flags();
  stream << std::fixed;
  for (std::size_t m = 0; m < methods.size() && m < matches.size(); ++m) {
    for (const MatchedEpoch& epoch : matches[m].epochs) {
      stream << methods[m] << "," << epoch.time.gpsWeek() << "," << std::setprecision(3) << epoch.time.gpsTimeOfWeek()
             << "," << std::setprecision(4) << epoch.error_enu_m.x() << "," << epoch.error_enu_m.y() << ","
             << epoch.error_enu_m.z() << "," << epoch.horizontal_error_m << "," << epoch.spatial_error_m;
      for (const std::optional<double>* value :
           {&epoch.nees_2d, &epoch.horizontal_protection_level_m, &epoch.vertical_protection_level_m}) {
        stream << ",";
        if (*value) stream << **value;
      }
      stream << "\n";
    }
  }
  stream.flags(flags);
}

void writeTrajectoriesEnuCsv(std::ostream& stream, const geodesy::Geodetic& origin,
                             const std::vector<const Trajectory*>& trajectories, const std::vector<std::string>& names) {
  const geodesy::LocalEnuFrame frame(origin);
  stream << "method,gps_tow_s,east_m,north_m,up_m\n";
  const auto flags = stream.flags();
  stream << std::fixed;
  for (std::size_t i = 0; i < trajectories.size() && i < names.size(); ++i) {
    for (const TrajectoryPoint& point : trajectories[i]->points) {
      const Eigen::Vector3d enu = frame.ecefToEnu(point.position_ecef_m);
      stream << names[i] << "," << std::setprecision(3) << point.time.gpsTimeOfWeek() << "," << std::setprecision(3)
             << enu.x() << "," << enu.y() << "," << enu.z() << "\n";
    }
  }
  stream.flags(flags);
}

}  // namespace rfgo::eval
