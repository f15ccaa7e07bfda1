<launch>
  <!-- rfgo_node: tightly coupled GNSS/IMU fusion (docs/node.md). Topics are relative, so remap them to your
       drivers. Frames follow REP-105; estimation and node options (rates, queues, datum) are in config_file. -->
  <arg name="config_file" default="$(find rfgo)/config/rfgo.yaml"/>
  <arg name="imu_topic" default="imu"/>
  <arg name="gnss_topic" default="gnss/epoch"/>
  <!-- sensor_msgs/NavSatFix of a receiver without raw output, fused loosely coupled when no raw epochs come -->
  <arg name="navsatfix_topic" default="gnss/navsatfix"/>
  <!-- wheel odometry (its forward speed): nav_msgs/Odometry ("odometry") or geometry_msgs/TwistStamped
       ("twist_stamped"), its twist in base_link_frame; empty: not subscribed -->
  <arg name="wheel_odometry_topic" default=""/>
  <arg name="wheel_odometry_type" default="odometry"/>
  <arg name="map_frame" default="map"/>
  <arg name="odom_frame" default="odom"/>
  <arg name="base_link_frame" default="base_link"/>
  <!-- world_frame: map_frame (rfgo publishes map -> base_link, or map -> odom when another node publishes
       odom -> base_link) or odom_frame (rfgo publishes odom -> base_link) -->
  <arg name="world_frame" default="$(arg map_frame)"/>
  <arg name="publish_tf" default="true"/>
  <!-- optional: sensor frames looked up in TF at start-up (else the config's rotation and lever arm) -->
  <arg name="imu_frame" default=""/>
  <arg name="gnss_frame" default=""/>
  <arg name="rviz" default="false"/>
  <arg name="rviz_config" default="$(find rfgo)/rviz/rfgo.rviz"/>
  <node pkg="rfgo" type="rfgo_node" name="rfgo_node" output="screen">
    <remap from="imu" to="$(arg imu_topic)"/>
    <remap from="gnss/epoch" to="$(arg gnss_topic)"/>
    <param name="config_file" value="$(arg config_file)"/>
    <param name="navsatfix_topic" value="$(arg navsatfix_topic)"/>
    <param name="wheel_odometry_topic" value="$(arg wheel_odometry_topic)"/>
    <param name="wheel_odometry_type" value="$(arg wheel_odometry_type)"/>
    <param name="map_frame" value="$(arg map_frame)"/>
    <param name="odom_frame" value="$(arg odom_frame)"/>
    <param name="base_link_frame" value="$(arg base_link_frame)"/>
    <param name="world_frame" value="$(arg world_frame)"/>
    <param name="publish_tf" value="$(arg publish_tf)"/>
    <param name="imu_frame" value="$(arg imu_frame)"/>
    <param name="gnss_frame" value="$(arg gnss_frame)"/>
    <param name="imu_stale_after_s" value="0.5"/>
    <param name="gnss_stale_after_s" value="3.0"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
