<?xml version="1.0"?>
<package format="3">
  <name>ublox_msgs</name>
  <version>1.5.0</version>
  <description>
    The u-blox raw-data messages RXM-RAWX (with its measurement blocks) and RXM-SFRBX, wire-identical to the
    ublox_msgs package of the KumarRobotics ublox driver, release 1.5.0 (ROS Noetic): same type names, fields,
    types, order and constants, hence the same MD5 sums. Built with rfgo so that rfgo reads bags recorded with
    that driver without it being installed. Only these three messages are defined here.
  </description>
  <maintainer email="rfgo@example.org">rfgo developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
</package>
