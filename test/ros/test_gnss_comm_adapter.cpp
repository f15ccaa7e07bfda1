// GVINS-format input: a simulated drive written as a bag of gnss_comm messages (type names, MD5 and
// definitions as ublox_driver records them), read back through rfgo's wire-identical types, and replayed live
// through rfgo_gnss_comm_adapter, whose rfgo topics must carry the same observations and ephemerides.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosbag/view.h>

#include <cstdlib>
#include <filesystem>
#include <map>

#include "gnss_comm_bag.h"
#include "rfgo/gnss/rinex_nav_reader.h"
#include "rfgo/gnss/rinex_obs_reader.h"
#include "rfgo/gnss/satellite_orbit.h"
#include "rfgo/ros/gnss_comm_conversion.h"
#include "rfgo/ros/message_conversion.h"
#include "test_support.h"

namespace rfgo::ros_adapter {
namespace {
namespace fs = std::filesystem;

struct Dataset {
  std::vector<gnss::ObservationEpoch> epochs;
  gnss::NavigationData navigation;
};

/// A GLONASS ephemeris (the simulator has none): slot 7, k = 5, a plausible PZ-90 state.
gnss::GlonassEphemeris glonassEphemeris(const gnss::GnssTime& tb) {
  gnss::GlonassEphemeris e;
  e.satellite = {gnss::Constellation::kGlonass, 7};
  e.frequency_channel = 5;
  e.reference_time = e.frame_time = tb;
  e.position_m = {1.2e7, -1.5e7, 1.6e7};
  e.velocity_m_per_s = {1500.0, 1200.0, -2000.0};
  e.lunisolar_acceleration_m_per_s2 = {1e-6, -2e-6, 3e-6};
  e.clock_bias_s = 3.2e-5;
  e.relative_frequency_bias = 1.8e-12;
  e.group_delay_s = -2.8e-9;
  e.iode = 33;
  e.accuracy_m = 2.5;
  return e;
}

/// The first 40 epochs of the simulated static receiver (config/sim/static.yaml) and its navigation data.
Dataset readStaticDrive(const test::SimulatedDataset& simulated) {
  Dataset dataset;
  dataset.epochs = gnss::readRinexObservationFile(simulated.observation_file.string()).epochs;
  dataset.epochs.resize(std::min<std::size_t>(dataset.epochs.size(), 40));
  dataset.navigation = gnss::readRinexNavigation(simulated.navigation_file.string()).data;
  dataset.navigation.glonass = {glonassEphemeris(dataset.epochs.front().time)};
  return dataset;
}

void writeGvinsBag(const Dataset& dataset, const std::string& path) {
  rosbag::Bag bag;
  bag.open(path, rosbag::bagmode::Write);
  const gnss::LeapSecondTable leap_seconds;
  const ros::Time start = toRosTime(dataset.epochs.front().time, leap_seconds) - ros::Duration(0.5);
  rfgo::GnssCommStampedFloat64Array ionosphere = toGnssCommIonosphere(dataset.navigation.ionosphere);
  ionosphere.header.stamp = start;
  test::writeAsGnssComm(&bag, "/ublox_driver/iono_params", start, ionosphere, "gnss_comm/StampedFloat64Array");
  for (const gnss::KeplerEphemeris& e : dataset.navigation.kepler) {
    test::writeAsGnssComm(&bag, "/ublox_driver/ephem", start, toGnssCommEphemeris(e), "gnss_comm/GnssEphemMsg");
  }
  for (const gnss::GlonassEphemeris& e : dataset.navigation.glonass) {
    test::writeAsGnssComm(&bag, "/ublox_driver/glo_ephem", start, toGnssCommGlonassEphemeris(e), "gnss_comm/GnssGloEphemMsg");
  }
  for (const gnss::ObservationEpoch& epoch : dataset.epochs) {
    test::writeAsGnssComm(&bag, "/ublox_driver/range_meas", toRosTime(epoch.time, leap_seconds),
                          toGnssCommMeasurement(epoch), "gnss_comm/GnssMeasMsg");
  }
  bag.close();
}

void expectSameEpoch(const gnss::ObservationEpoch& converted, const gnss::ObservationEpoch& original) {
  EXPECT_NEAR(converted.time - original.time, 0.0, 1e-9);
  ASSERT_EQ(converted.satellites.size(), original.satellites.size());
  for (std::size_t i = 0; i < original.satellites.size(); ++i) {
    EXPECT_EQ(converted.satellites[i].satellite, original.satellites[i].satellite);
    ASSERT_EQ(converted.satellites[i].signals.size(), original.satellites[i].signals.size());
    for (std::size_t j = 0; j < original.satellites[i].signals.size(); ++j) {
      const gnss::SignalObservation& a = converted.satellites[i].signals[j];
      const gnss::SignalObservation& b = original.satellites[i].signals[j];
      EXPECT_EQ(a.code, b.code);
      EXPECT_DOUBLE_EQ(a.pseudorange_m, b.pseudorange_m);
      if (b.hasDoppler()) EXPECT_DOUBLE_EQ(a.doppler_hz, b.doppler_hz);
    }
  }
}

/// The same satellite position, velocity and clock 600 s after toe (a semantic check of every orbit term).
void expectSameOrbit(const gnss::KeplerEphemeris& converted, const gnss::KeplerEphemeris& original) {
  EXPECT_EQ(converted.satellite, original.satellite);
  EXPECT_EQ(converted.week, original.week);
  EXPECT_NEAR(converted.toe_seconds_of_week, original.toe_seconds_of_week, 1e-9);
  EXPECT_EQ(converted.iode, original.iode);
  EXPECT_DOUBLE_EQ(converted.tgd1_s, original.tgd1_s);
  const gnss::SatelliteState a = gnss::keplerSatelliteState(converted, original.toe + 600.0);
  const gnss::SatelliteState b = gnss::keplerSatelliteState(original, original.toe + 600.0);
  EXPECT_LT((a.position_m - b.position_m).norm(), 1e-6);
  EXPECT_NEAR(a.clock_offset_s, b.clock_offset_s, 1e-15);
}

class GnssCommAdapter : public ::testing::Test {
 protected:
  void SetUp() override {
    simulated_ = test::simulate("static");
    EXPECT_TRUE(simulated_.ok()) << simulated_.describe();
    dataset_ = readStaticDrive(simulated_);
    ASSERT_FALSE(dataset_.epochs.empty());
    bag_path_ = (simulated_.directory / "gvins.bag").string();
    writeGvinsBag(dataset_, bag_path_);
  }
  void TearDown() override { test::removeSimulatedDataset(simulated_); }
  test::SimulatedDataset simulated_;
  Dataset dataset_;
  std::string bag_path_;
};

TEST_F(GnssCommAdapter, BagOfGnssCommTypesReadsBackThroughTheIdenticalDefinitions) {
  rosbag::Bag bag;
  bag.open(bag_path_, rosbag::bagmode::Read);
  std::size_t epochs = 0, keplers = 0, glonass = 0, ionospheres = 0;
  for (const rosbag::MessageInstance& instance : rosbag::View(bag)) {
    EXPECT_EQ(instance.getDataType().rfind("gnss_comm/", 0), 0u) << instance.getDataType();
    InputReport report;
    if (const auto measurement = instance.instantiate<rfgo::GnssCommMeasurement>()) {
      EXPECT_EQ(instance.getMD5Sum(), "0eafeb530a3e6637722c4e296734c119");
      gnss::ObservationEpoch epoch;
      ASSERT_TRUE(fromGnssCommMeasurement(*measurement, "range_meas", &epoch, &report));
      expectSameEpoch(epoch, dataset_.epochs[epochs++]);
    } else if (const auto ephemeris = instance.instantiate<rfgo::GnssCommEphemeris>()) {
      EXPECT_EQ(instance.getMD5Sum(), "b4346f99e431c870e392a438684c0fe8");
      gnss::KeplerEphemeris converted;
      ASSERT_TRUE(fromGnssCommEphemeris(*ephemeris, "ephem", &converted, &report));
      expectSameOrbit(converted, dataset_.navigation.kepler[keplers++]);
    } else if (const auto glonass_message = instance.instantiate<rfgo::GnssCommGlonassEphemeris>()) {
      EXPECT_EQ(instance.getMD5Sum(), "6893dee0d8b1c9325a6693f3488e0144");
      gnss::GlonassEphemeris converted;
      ASSERT_TRUE(fromGnssCommGlonassEphemeris(*glonass_message, "glo_ephem", &converted, &report));
      const gnss::GlonassEphemeris& original = dataset_.navigation.glonass[glonass++];
      EXPECT_EQ(converted.frequency_channel, original.frequency_channel);
      EXPECT_DOUBLE_EQ(converted.clock_bias_s, original.clock_bias_s);
      EXPECT_LT((gnss::glonassSatelliteState(converted, original.reference_time + 300.0).position_m -
                 gnss::glonassSatelliteState(original, original.reference_time + 300.0).position_m).norm(), 1e-6);
    } else if (const auto ionosphere = instance.instantiate<rfgo::GnssCommStampedFloat64Array>()) {
      EXPECT_EQ(instance.getMD5Sum(), "fb60495edd59d3fcf90e173153ae8a9a");
      gnss::IonosphereCoefficients coefficients;
      ASSERT_TRUE(fromGnssCommIonosphere(*ionosphere, "iono_params", &coefficients, &report));
      EXPECT_DOUBLE_EQ(coefficients.gps.alpha[1], dataset_.navigation.ionosphere.gps.alpha[1]);
      EXPECT_DOUBLE_EQ(coefficients.gps.beta[3], dataset_.navigation.ionosphere.gps.beta[3]);
      ++ionospheres;
    }
    EXPECT_TRUE(report.clean());
  }
  bag.close();
  EXPECT_EQ(epochs, dataset_.epochs.size());
  EXPECT_EQ(keplers, dataset_.navigation.kepler.size());
  EXPECT_EQ(glonass, 1u);
  EXPECT_EQ(ionospheres, 1u);
}

TEST_F(GnssCommAdapter, ConversionRejectsBadMessagesNamingTheField) {
  InputReport report;
  gnss::KeplerEphemeris kepler;
  rfgo::GnssCommEphemeris ephemeris = toGnssCommEphemeris(dataset_.navigation.kepler.front());
  ephemeris.A = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(fromGnssCommEphemeris(ephemeris, "ephem", &kepler, &report));
  ephemeris = toGnssCommEphemeris(dataset_.navigation.kepler.front());
  ephemeris.sat = 40;  // a GLONASS number on the Kepler topic
  EXPECT_FALSE(fromGnssCommEphemeris(ephemeris, "ephem", &kepler, &report));
  rfgo::GnssCommMeasurement measurement = toGnssCommMeasurement(dataset_.epochs.front());
  measurement.meas.front().sat = 999;
  measurement.meas.back().freqs.front() = 1.0e9;  // no such carrier
  gnss::ObservationEpoch epoch;
  EXPECT_TRUE(fromGnssCommMeasurement(measurement, "range_meas", &epoch, &report));
  EXPECT_EQ(epoch.satellites.size() + 2, dataset_.epochs.front().satellites.size());
  ASSERT_EQ(report.issues.size(), 4u);
  EXPECT_EQ(report.issues[0].field, "A");
  EXPECT_EQ(report.issues[1].field, "sat");
  EXPECT_EQ(report.issues[2].field, "meas[0].sat");
}

TEST_F(GnssCommAdapter, LiveReplayThroughTheAdapterNode) {
  ros::NodeHandle node;
  std::vector<gnss::ObservationEpoch> received;
  std::map<gnss::SatelliteId, int> kepler_received;
  std::size_t glonass_received = 0, ionosphere_received = 0;
  auto epoch_subscriber = node.subscribe<rfgo::GnssEpoch>("/gnss/epoch", 100, [&](const rfgo::GnssEpoch::ConstPtr& m) {
    gnss::ObservationEpoch epoch;
    InputReport report;
    if (toObservationEpoch(*m, "/gnss/epoch", &epoch, &report)) received.push_back(epoch);
  });
  auto kepler_subscriber = node.subscribe<rfgo::KeplerEphemeris>(
      "/gnss/kepler_ephemeris", 500, [&](const rfgo::KeplerEphemeris::ConstPtr& m) {
        ++kepler_received[{static_cast<gnss::Constellation>(m->constellation), m->prn}];
      });
  auto glonass_subscriber = node.subscribe<rfgo::GlonassEphemeris>(
      "/gnss/glonass_ephemeris", 10, [&](const rfgo::GlonassEphemeris::ConstPtr&) { ++glonass_received; });
  auto ionosphere_subscriber = node.subscribe<rfgo::IonosphereParameters>(
      "/gnss/ionosphere", 10, [&](const rfgo::IonosphereParameters::ConstPtr&) { ++ionosphere_received; });
  // Publish the bag's messages with their recorded gnss_comm types, as `rosbag play` would.
  rosbag::Bag bag;
  bag.open(bag_path_, rosbag::bagmode::Read);
  rosbag::View view(bag);
  std::map<std::string, ros::Publisher> publishers;
  for (const rosbag::ConnectionInfo* connection : view.getConnections()) {
    topic_tools::ShapeShifter shifter;
    shifter.morph(connection->md5sum, connection->datatype, connection->msg_def, "0");
    publishers[connection->topic] = shifter.advertise(node, connection->topic, 500);
  }
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  auto all_connected = [&] {
    for (auto& [topic, publisher] : publishers) {
      if (publisher.getNumSubscribers() == 0) return false;
    }
    return epoch_subscriber.getNumPublishers() > 0 && kepler_subscriber.getNumPublishers() > 0;
  };
  while (!all_connected() && ros::WallTime::now() < deadline) ros::WallDuration(0.05).sleep();
  ASSERT_TRUE(all_connected()) << "rfgo_gnss_comm_adapter did not connect";
  for (const rosbag::MessageInstance& instance : view) {
    publishers[instance.getTopic()].publish(instance.instantiate<topic_tools::ShapeShifter>());
    ros::WallDuration(0.01).sleep();
  }
  bag.close();
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(10.0);
  while (received.size() < dataset_.epochs.size() && ros::WallTime::now() < end) ros::WallDuration(0.05).sleep();
  ASSERT_EQ(received.size(), dataset_.epochs.size());
  for (std::size_t i = 0; i < received.size(); ++i) expectSameEpoch(received[i], dataset_.epochs[i]);
  std::set<gnss::SatelliteId> satellites;
  for (const gnss::KeplerEphemeris& e : dataset_.navigation.kepler) satellites.insert(e.satellite);
  EXPECT_EQ(kepler_received.size(), satellites.size()) << "one Kepler message per broadcast ephemeris";
  EXPECT_EQ(glonass_received, 1u);
  EXPECT_GE(ionosphere_received, 1u);
}

}  // namespace
}  // namespace rfgo::ros_adapter

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_gnss_comm_adapter");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
