# Integration tests that start the node under rostest.
find_package(rostest REQUIRED)

add_rostest_gtest(test_ros_node_diagnostics node_diagnostics.test test_node_diagnostics.cpp)
target_link_libraries(test_ros_node_diagnostics ${catkin_LIBRARIES})
target_include_directories(test_ros_node_diagnostics PRIVATE ${catkin_INCLUDE_DIRS})
add_dependencies(test_ros_node_diagnostics rfgo_node)

# Plain gtests of the ROS adapters (no master needed), with the unit tests' main() and helpers.
function(rfgo_add_ros_gtest test_name source)
  catkin_add_gtest(${test_name} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/../unit/test_main.cpp)
  target_link_libraries(${test_name} rfgo_ros)
  target_include_directories(${test_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../unit)
  target_compile_options(${test_name} PRIVATE ${RFGO_WARNING_FLAGS})
  target_compile_definitions(${test_name} PRIVATE RFGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RFGO_TOOL_DIR="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}")
endfunction()
rfgo_add_ros_gtest(test_ros_message_conversion test_message_conversion.cpp)  # message <-> core conversions
rfgo_add_ros_gtest(test_ros_dataset_bag test_dataset_bag.cpp)                # dataset -> rosbag, read back

# rfgo_node on a simulated drive: the test node publishes the dataset, checks odometry and fix.
add_rostest_gtest(test_ros_node_simulated_drive node_simulated_drive.test test_node_simulated_drive.cpp)
target_link_libraries(test_ros_node_simulated_drive rfgo_ros ${catkin_LIBRARIES})
target_include_directories(test_ros_node_simulated_drive PRIVATE ${catkin_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR}/../unit)
target_compile_definitions(test_ros_node_simulated_drive PRIVATE RFGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RFGO_TOOL_DIR="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}")
add_dependencies(test_ros_node_simulated_drive rfgo_node rfgo_sim)

# rfgo_node fed the simulated drive with each fault of fault_schedule.h injected: warns, diagnoses, recovers.
add_rostest_gtest(test_ros_node_faults node_faults.test test_node_faults.cpp)
target_link_libraries(test_ros_node_faults rfgo_ros ${catkin_LIBRARIES})
target_include_directories(test_ros_node_faults PRIVATE ${catkin_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR}/../unit)
target_compile_definitions(test_ros_node_faults PRIVATE RFGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RFGO_TOOL_DIR="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}")
add_dependencies(test_ros_node_faults rfgo_node rfgo_sim)

# GVINS-format (gnss_comm) input: a bag of gnss_comm types read back and replayed through rfgo_gnss_comm_adapter.
find_package(topic_tools REQUIRED)
add_rostest_gtest(test_ros_gnss_comm_adapter gnss_comm_adapter.test test_gnss_comm_adapter.cpp)
target_link_libraries(test_ros_gnss_comm_adapter rfgo_ros ${catkin_LIBRARIES} ${topic_tools_LIBRARIES})
target_include_directories(test_ros_gnss_comm_adapter PRIVATE ${catkin_INCLUDE_DIRS} ${topic_tools_INCLUDE_DIRS}
  ${CMAKE_CURRENT_SOURCE_DIR}/../unit)
target_compile_definitions(test_ros_gnss_comm_adapter PRIVATE RFGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RFGO_TOOL_DIR="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}")
add_dependencies(test_ros_gnss_comm_adapter rfgo_gnss_comm_adapter rfgo_sim)

# UrbanNav playback: a bag with UrbanNav's topics merged with RINEX by rfgo_make_bag, INSPVAX read back as truth.
rfgo_add_ros_gtest(test_ros_urbannav_bag test_urbannav_bag.cpp)
target_link_libraries(test_ros_urbannav_bag ${topic_tools_LIBRARIES})
add_dependencies(test_ros_urbannav_bag rfgo_make_bag rfgo_bag_to_trajectory rfgo_sim)

# Live path: rover.ubx through a pseudo-terminal into rfgo_ublox_node -> rfgo_node, against the offline replay.
add_rostest_gtest(test_ros_ublox_live_walk ublox_live_walk.test test_ublox_live_walk.cpp)
target_link_libraries(test_ros_ublox_live_walk rfgo_ros ${catkin_LIBRARIES} util)
target_include_directories(test_ros_ublox_live_walk PRIVATE ${catkin_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR}/../unit)
target_compile_definitions(test_ros_ublox_live_walk PRIVATE RFGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RFGO_TOOL_DIR="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}")
add_dependencies(test_ros_ublox_live_walk rfgo_node rfgo_ublox_node)
rfgo_add_ros_gtest(test_ros_ublox_driver_parts test_ublox_driver_parts.cpp)  # u-blox sources, configuration, ACK/NAK
target_link_libraries(test_ros_ublox_driver_parts util)

# configure_receiver: CFG-VALSET / CFG-MSG sent to a simulated receiver, its ACK/NAK reported in diagnostics.
add_rostest_gtest(test_ros_ublox_configuration ublox_configuration.test test_ublox_configuration.cpp)
target_link_libraries(test_ros_ublox_configuration rfgo_ros ${catkin_LIBRARIES} util)
target_include_directories(test_ros_ublox_configuration PRIVATE ${catkin_INCLUDE_DIRS})
target_compile_definitions(test_ros_ublox_configuration PRIVATE RFGO_TOOL_DIR="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}")
add_dependencies(test_ros_ublox_configuration rfgo_ublox_node)
rfgo_add_ros_gtest(test_ros_precomputed_conversion test_precomputed_conversion.cpp)  # PrecomputedEpoch <-> core

# ublox_msgs input: the walk's rover.ubx as a bag of the ublox driver's RXM-RAWX / RXM-SFRBX into rfgo_ublox_node.
add_rostest_gtest(test_ros_ublox_msgs_walk ublox_msgs_walk.test test_ublox_msgs_walk.cpp)
target_link_libraries(test_ros_ublox_msgs_walk rfgo_ros ${catkin_LIBRARIES})
target_include_directories(test_ros_ublox_msgs_walk PRIVATE ${catkin_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR}/../unit)
target_compile_definitions(test_ros_ublox_msgs_walk PRIVATE RFGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RFGO_TOOL_DIR="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}")
add_dependencies(test_ros_ublox_msgs_walk rfgo_ublox_node)

# rfgo_bag_info: the usable topics of a bag and the launch line.
rfgo_add_ros_gtest(test_ros_bag_info test_bag_info.cpp)
add_dependencies(test_ros_bag_info rfgo_bag_info)

# NavSatFix input: the urban_canyon drive as SPP NavSatFix fixes into one rfgo_node, raw into another; bad fixes.
add_rostest_gtest(test_ros_navsatfix_drive navsatfix_drive.test test_navsatfix_drive.cpp)
target_link_libraries(test_ros_navsatfix_drive rfgo_ros ${catkin_LIBRARIES})
target_include_directories(test_ros_navsatfix_drive PRIVATE ${catkin_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR}/../unit)
target_compile_definitions(test_ros_navsatfix_drive PRIVATE RFGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RFGO_TOOL_DIR="${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}")
add_dependencies(test_ros_navsatfix_drive rfgo_node rfgo_sim)
