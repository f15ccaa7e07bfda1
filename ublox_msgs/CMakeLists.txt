# ublox_msgs: RXM-RAWX, RXM-RAWX measurement blocks and RXM-SFRBX, wire-identical to the ublox driver's
# ublox_msgs 1.5.0 (ROS Noetic). A catkin package of its own (the type names must read ublox_msgs/...), built from
# rfgo's CMakeLists.txt with add_subdirectory, into the same devel space.
project(ublox_msgs)
find_package(catkin REQUIRED COMPONENTS message_generation)
add_message_files(FILES RxmRAWX.msg RxmRAWX_Meas.msg RxmSFRBX.msg)
generate_messages()
catkin_package(CATKIN_DEPENDS message_runtime)
