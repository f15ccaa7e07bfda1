// FusionNode's subscription callbacks: convert, validate, count, warn (throttled per kind) and queue for the
// solver thread. No estimation here.
#include <ros/ros.h>

#include "rfgo/ros/fusion/fusion_node.h"
#include "rfgo/ros/wheel_odometry_input.h"

#include "rfgo/ros/precomputed_conversion.h"
#include "rfgo/ros/message_conversion.h"
#include "rfgo/ros/navsatfix_input.h"

namespace rfgo::ros_adapter {

namespace {
double wallNow() { return ros::WallTime::now().toSec(); }
}  // namespace

void FusionNode::reportIssue(InputMonitor& monitor, const std::string& field, const std::string& what, double now_s) {
  if (monitor.recordIssue(now_s, field, what)) {
    ROS_WARN_STREAM("rfgo_node: input issue on " << monitor.topic() << ": " << field << ": " << what
                    << " (this kind is warned about at most every 5 s; counts in /diagnostics)");
  }
}

void FusionNode::reportIssues(InputMonitor& monitor, const InputReport& report, double now_s) {
  for (const InputIssue& issue : report.issues) reportIssue(monitor, issue.field, issue.message, now_s);
}

void FusionNode::onImu(const sensor_msgs::Imu::ConstPtr& message) {
  const double now_s = wallNow();
  InputReport report;  // one per message: the counts live in the monitor, without a cap
  imu::ImuSample sample;
  if (!toImuSample(*message, imu_monitor_.topic(), leap_seconds_, &sample, &report)) {
    reportIssues(imu_monitor_, report, now_s);
    return;
  }
  if (!solver_->pushImu(sample, now_s)) {
    reportIssue(imu_monitor_, "(queue)", "solver queue full (node.imu_queue_size): sample dropped", now_s);
    return;
  }
  imu_monitor_.recordAccepted(now_s);
}

void FusionNode::onGnssEpoch(const rfgo::GnssEpoch::ConstPtr& message) {
  const double now_s = wallNow();
  InputReport report;
  gnss::ObservationEpoch epoch;
  const bool usable = toObservationEpoch(*message, gnss_monitor_.topic(), &epoch, &report);
  reportIssues(gnss_monitor_, report, now_s);  // also the observations left out of a usable epoch
  if (!usable) return;
  if (!solver_->pushEpoch(epoch, now_s)) {
    reportIssue(gnss_monitor_, "(queue)", "solver queue full (node.epoch_queue_size): epoch dropped", now_s);
    return;
  }
  gnss_monitor_.recordAccepted(now_s);
}

void FusionNode::onPrecomputedEpoch(const rfgo::PrecomputedEpoch::ConstPtr& message) {
  const double now_s = wallNow();
  InputReport report;
  gnss::ObservationEpoch epoch;
  const bool usable = toPrecomputedObservationEpoch(*message, gnss_monitor_.topic(), &epoch, &report);
  reportIssues(gnss_monitor_, report, now_s);
  if (!usable) return;
  if (!solver_->pushEpoch(epoch, now_s)) {
    reportIssue(gnss_monitor_, "(queue)", "solver queue full (node.epoch_queue_size): precomputed epoch dropped", now_s);
    return;
  }
  gnss_monitor_.recordAccepted(now_s);
}

void FusionNode::onNavSatFix(const sensor_msgs::NavSatFix::ConstPtr& message) {
  const double now_s = wallNow();
  InputReport report;
  estimator::PositionFix fix;
  if (!toPositionFix(*message, navsatfix_monitor_.topic(), leap_seconds_, configuration_.estimator.position_fix, &fix,
                     &report)) {
    reportIssues(navsatfix_monitor_, report, now_s);
    return;
  }
  if (!solver_->pushPositionFix(fix, now_s)) {
    reportIssue(navsatfix_monitor_, "(queue)", "solver queue full (node.epoch_queue_size): fix dropped", now_s);
    return;
  }
  navsatfix_monitor_.recordAccepted(now_s);
}

void FusionNode::onWheelOdometry(const nav_msgs::Odometry::ConstPtr& message) {
  InputReport report;
  vehicle::WheelSpeedSample sample;
  const bool usable = toWheelSpeedSample(*message, wheel_monitor_.topic(), leap_seconds_, parameters_.wheel_odometry_frame,
                                         &sample, &report);
  pushWheelSpeed(usable, sample, report);
}

void FusionNode::onWheelTwist(const geometry_msgs::TwistStamped::ConstPtr& message) {
  InputReport report;
  vehicle::WheelSpeedSample sample;
  const bool usable = toWheelSpeedSample(*message, wheel_monitor_.topic(), leap_seconds_, parameters_.wheel_odometry_frame,
                                         &sample, &report);
  pushWheelSpeed(usable, sample, report);
}

void FusionNode::pushWheelSpeed(bool usable, const vehicle::WheelSpeedSample& sample, const InputReport& report) {
  const double now_s = wallNow();
  if (!usable) {
    reportIssues(wheel_monitor_, report, now_s);
    return;
  }
  if (!solver_->pushWheelSpeed(sample)) {
    reportIssue(wheel_monitor_, "(queue)", "solver queue full (node.imu_queue_size): sample dropped", now_s);
    return;
  }
  wheel_monitor_.recordAccepted(now_s);
}

void FusionNode::onKepler(const rfgo::KeplerEphemeris::ConstPtr& message) {
  const double now_s = wallNow();
  InputReport report;
  gnss::KeplerEphemeris ephemeris;
  if (!toKeplerEphemeris(*message, ephemeris_monitor_.topic(), &ephemeris, &report)) {
    reportIssues(ephemeris_monitor_, report, now_s);
    return;
  }
  if (solver_->pushEphemeris(ephemeris)) ephemeris_monitor_.recordAccepted(now_s);
  else reportIssue(ephemeris_monitor_, "(queue)", "solver queue full (node.navigation_queue_size)", now_s);
}

void FusionNode::onGlonass(const rfgo::GlonassEphemeris::ConstPtr& message) {
  const double now_s = wallNow();
  InputReport report;
  gnss::GlonassEphemeris ephemeris;
  if (!toGlonassEphemeris(*message, ephemeris_monitor_.topic(), &ephemeris, &report)) {
    reportIssues(ephemeris_monitor_, report, now_s);
    return;
  }
  if (solver_->pushEphemeris(ephemeris)) ephemeris_monitor_.recordAccepted(now_s);
  else reportIssue(ephemeris_monitor_, "(queue)", "solver queue full (node.navigation_queue_size)", now_s);
}

void FusionNode::onIonosphere(const rfgo::IonosphereParameters::ConstPtr& message) {
  solver_->pushIonosphere(toIonosphereCoefficients(*message));
}

}  // namespace rfgo::ros_adapter
