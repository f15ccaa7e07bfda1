// rfgo_gnss_comm_adapter: GVINS-format topics (HKUST gnss_comm, e.g. from ublox_driver or a GVINS bag) to the
// topics rfgo_node reads. Needs no gnss_comm package: rfgo/GnssComm*.msg are wire-identical (same MD5).
//
// Subscribes (relative; remap or set the namespace, e.g. ns:=/ublox_driver):
//   range_meas (gnss_comm/GnssMeasMsg), ephem (gnss_comm/GnssEphemMsg), glo_ephem (gnss_comm/GnssGloEphemMsg),
//   iono_params (gnss_comm/StampedFloat64Array).
// Publishes: gnss/epoch, and latched gnss/kepler_ephemeris, gnss/glonass_ephemeris, gnss/ionosphere
// (ublox_gnss_output.h), in the node's own namespace.
// Parameters: ~input_namespace (default "/ublox_driver"), ~ephemeris_repeat_s (30), ~antenna_frame.
#include <ros/ros.h>

#include "rfgo/ros/gnss_comm_conversion.h"
#include "rfgo/ros/ublox/ublox_gnss_output.h"

namespace {

class GnssCommAdapter {
 public:
  GnssCommAdapter(ros::NodeHandle& node, ros::NodeHandle& private_node)
      : output_(node, private_node.param("ephemeris_repeat_s", 30.0), private_node.param<std::string>("antenna_frame", "")) {
    ros::NodeHandle input(private_node.param<std::string>("input_namespace", "/ublox_driver"));
    measurement_subscriber_ = input.subscribe("range_meas", 50, &GnssCommAdapter::onMeasurement, this);
    ephemeris_subscriber_ = input.subscribe("ephem", 200, &GnssCommAdapter::onEphemeris, this);
    glonass_subscriber_ = input.subscribe("glo_ephem", 100, &GnssCommAdapter::onGlonass, this);
    ionosphere_subscriber_ = input.subscribe("iono_params", 10, &GnssCommAdapter::onIonosphere, this);
    ROS_INFO_STREAM("rfgo_gnss_comm_adapter: reading " << input.getNamespace() << "/{range_meas,ephem,glo_ephem,iono_params}");
  }

 private:
  /// Converts one message; publishes it when valid, else warns (throttled) naming topic and field.
  template <typename Message, typename Value, typename Convert, typename Publish>
  void convertAndPublish(const Message& message, const std::string& topic, Convert convert, Publish publish) {
    Value value;
    rfgo::InputReport report;
    if (convert(message, topic, &value, &report)) publish(value);
    for (const rfgo::InputIssue& issue : report.issues) {
      ++rejected_;
      ROS_WARN_STREAM_THROTTLE(5.0, "rfgo_gnss_comm_adapter: " << issue.toString() << " (" << rejected_ << " so far)");
    }
  }

  void onMeasurement(const rfgo::GnssCommMeasurement::ConstPtr& message) {
    convertAndPublish<rfgo::GnssCommMeasurement, rfgo::gnss::ObservationEpoch>(
        *message, measurement_subscriber_.getTopic(), rfgo::ros_adapter::fromGnssCommMeasurement,
        [this](const rfgo::gnss::ObservationEpoch& epoch) { output_.publishEpoch(epoch); });
  }
  void onEphemeris(const rfgo::GnssCommEphemeris::ConstPtr& message) {
    convertAndPublish<rfgo::GnssCommEphemeris, rfgo::gnss::KeplerEphemeris>(
        *message, ephemeris_subscriber_.getTopic(), rfgo::ros_adapter::fromGnssCommEphemeris,
        [this](const rfgo::gnss::KeplerEphemeris& ephemeris) { output_.publishEphemeris(ephemeris); });
  }
  void onGlonass(const rfgo::GnssCommGlonassEphemeris::ConstPtr& message) {
    convertAndPublish<rfgo::GnssCommGlonassEphemeris, rfgo::gnss::GlonassEphemeris>(
        *message, glonass_subscriber_.getTopic(), rfgo::ros_adapter::fromGnssCommGlonassEphemeris,
        [this](const rfgo::gnss::GlonassEphemeris& ephemeris) { output_.publishEphemeris(ephemeris); });
  }
  void onIonosphere(const rfgo::GnssCommStampedFloat64Array::ConstPtr& message) {
    convertAndPublish<rfgo::GnssCommStampedFloat64Array, rfgo::gnss::IonosphereCoefficients>(
        *message, ionosphere_subscriber_.getTopic(), rfgo::ros_adapter::fromGnssCommIonosphere,
        [this](const rfgo::gnss::IonosphereCoefficients& coefficients) { output_.publishIonosphere(coefficients); });
  }

  std::size_t rejected_ = 0;
  rfgo::ros_adapter::GnssOutputPublisher output_;
  ros::Subscriber measurement_subscriber_, ephemeris_subscriber_, glonass_subscriber_, ionosphere_subscriber_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "rfgo_gnss_comm_adapter");
  ros::NodeHandle node, private_node("~");
  GnssCommAdapter adapter(node, private_node);
  ros::spin();
  return 0;
}
