<launch>
  <!-- UrbanNav playback (docs/ros_inputs.md): a bag made by rfgo_make_bag in its merge mode (the UrbanNav bag's
       /imu/data and /novatel_data/inspvax with the GNSS of the RINEX files; the command is in docs/ros_inputs.md)
       played on simulated time to rfgo_node (IMU from /imu/data), with rviz, and the outputs recorded together
       with the SPAN reference, for rfgo_bag_to_trajectory and rfgo_eval. -->
  <arg name="bag"/>
  <arg name="config_file" default="$(find rfgo)/config/rfgo.yaml"/>
  <arg name="imu_topic" default="/imu/data"/>
  <arg name="rate" default="1.0"/>
  <arg name="start" default="0"/>
  <arg name="record" default=""/>
  <arg name="rviz" default="true"/>
  <param name="use_sim_time" value="true"/>
  <include file="$(find rfgo)/launch/rfgo_node.launch">
    <arg name="config_file" value="$(arg config_file)"/>
    <arg name="imu_topic" value="$(arg imu_topic)"/>
    <arg name="gnss_topic" value="/gnss/epoch"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
  <!-- The navigation data are in the bag every 30 s on latched connections, so no start delay is needed. -->
  <node pkg="rosbag" type="play" name="player" required="true"
        args="--clock --rate $(arg rate) --start $(arg start) $(arg bag)"/>
  <node unless="$(eval record == '')" pkg="rosbag" type="record" name="recorder"
        args="-O $(arg record) /fix /odometry /fusion_status /novatel_data/inspvax"/>
</launch>
