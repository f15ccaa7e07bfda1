<launch>
  <!-- Replays a bag to rfgo_node on simulated time and records the outputs: a dataset bag (rfgo_make_bag, e.g. from
       rfgo_sim) as it is, or any bag with an IMU and raw GNSS topics (rfgo_bag_info BAG prints this line for it).
       With ublox_rawx_topic set, the bag's ublox_msgs RXM-RAWX / RXM-SFRBX (the ublox driver's) go through
       rfgo_ublox_node's topic mode into gnss/epoch and the ephemeris topics. -->
  <arg name="bag"/>
  <arg name="config_file" default="$(find rfgo)/config/sim_drive.yaml"/>
  <arg name="rate" default="5.0"/>
  <arg name="record" default=""/>
  <arg name="rviz" default="false"/>
  <arg name="rviz_config" default="$(find rfgo)/rviz/rfgo.rviz"/>
  <arg name="imu_topic" default="imu"/>
  <arg name="gnss_topic" default="gnss/epoch"/>
  <arg name="ublox_rawx_topic" default=""/>
  <!-- a bag with NavSatFix fixes and no raw GNSS: its fix topic, played into rfgo_node's gnss/navsatfix -->
  <arg name="navsatfix_topic" default=""/>
  <arg name="ublox_sfrbx_topic" default="/ublox/rxmsfrb"/>
  <!-- the bag's wheel odometry topic (rfgo_make_bag's wheel-speed option writes /wheel/odometry); empty: none -->
  <arg name="wheel_odometry_topic" default=""/>
  <arg name="wheel_odometry_type" default="odometry"/>
  <param name="use_sim_time" value="true"/>
  <include file="$(find rfgo)/launch/rfgo_node.launch">
    <arg name="config_file" value="$(arg config_file)"/>
    <arg name="imu_topic" value="$(arg imu_topic)"/>
    <arg name="gnss_topic" value="$(arg gnss_topic)"/>
    <arg name="wheel_odometry_topic" value="$(arg wheel_odometry_topic)"/>
    <arg name="wheel_odometry_type" value="$(arg wheel_odometry_type)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="rviz_config" value="$(arg rviz_config)"/>
  </include>
  <node unless="$(eval ublox_rawx_topic == '')" pkg="rfgo" type="rfgo_ublox_node" name="rfgo_ublox_node"
        output="screen" required="true">
    <param name="source" value="ublox_msgs"/>
    <param name="rawx_topic" value="$(arg ublox_rawx_topic)"/>
    <param name="sfrbx_topic" value="$(arg ublox_sfrbx_topic)"/>
  </node>
  <node pkg="rosbag" type="play" name="player" required="true"
        args="$(eval '--clock --delay 2 --rate ' + str(arg('rate')) + ' ' + arg('bag') + ('' if arg('navsatfix_topic') == '' else ' ' + arg('navsatfix_topic') + ':=/gnss/navsatfix'))"/>
  <node unless="$(eval record == '')" pkg="rosbag" type="record" name="recorder"
        args="-O $(arg record) /fix /odometry /odometry/imu /path /fusion_status /tf /diagnostics"/>
</launch>
