<?xml version="1.0"?>
<package format="3">
  <name>rfgo</name>
  <version>0.1.0</version>
  <description>
    Real-time tightly coupled GNSS/IMU fusion for urban canyons: raw pseudoranges and Dopplers fused with
    preintegrated IMU in a sliding-window factor graph solved by Ceres, with the Barron general adaptive
    robust loss on the GNSS residuals. The numerical core (library rfgo_core) is ROS-free; the ROS node and
    the offline tools drive the same core.
  </description>
  <maintainer email="rfgo@example.org">rfgo developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <!-- ROS layer -->
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>rosbag</depend>
  <depend>std_srvs</depend>
  <depend>topic_tools</depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <!-- ROS-free numerical core -->
  <depend>eigen</depend>
  <depend>libceres-dev</depend>
  <depend>suitesparse</depend>
  <depend>yaml-cpp</depend>

  <!-- tests, benchmarks and plots -->
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>google-benchmark</test_depend>
  <test_depend>rtklib</test_depend>
  <test_depend>geographiclib</test_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>rviz</exec_depend>
</package>
