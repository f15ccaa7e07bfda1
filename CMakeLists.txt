cmake_minimum_required(VERSION 3.16)
project(rfgo VERSION 0.1.0 LANGUAGES CXX)

# -----------------------------------------------------------------------------------------------
# rfgo: tightly coupled GNSS/IMU fusion with the Barron robust loss.
#
# Targets
#   rfgo_core    ROS-free numerical core (gnss, imu, robust, estimator, baselines, sim, eval).
#                Sources are collected from src/core/<module>/*.cpp, so a module adds files
#                without editing this file.
#   rfgo_ros     ROS adapters (message conversion, parameters, publishing); links rfgo_core.
#   rfgo_node    the roscpp node.
#   tools        every folder src/tools/<name>/ becomes an executable <name> linked to rfgo_core; the ROS
#                tools listed in RFGO_ROS_TOOLS link rfgo_ros instead.
#   tests        every test/unit/<module>/test_<x>.cpp becomes the gtest test_<module>_<x>;
#                rostests are declared in test/ros/CMakeLists.txt.
# Without ROS: cmake -DRFGO_WITH_ROS=OFF builds rfgo_core, the unit tests (registered with ctest; the target
# `tests` builds them) and the ROS-free tools, without looking for catkin; executables go to
# <build>/devel/lib/rfgo as with catkin.
#   benchmarks   every bench/bench_<x>.cpp becomes the Google Benchmark binary bench_<x>.
# Module-specific extras (extra link libraries, data files) go in cmake/modules/<module>.cmake.
# -----------------------------------------------------------------------------------------------

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(RFGO_WARNING_FLAGS -Wall -Wextra)

option(RFGO_WITH_ROS "Build the ROS node, adapters, ROS tools and rostests (needs catkin)" ON)
set(RFGO_ROS_TOOLS rfgo_make_bag rfgo_bag_to_trajectory rfgo_gnss_comm_adapter rfgo_ublox_node rfgo_bag_info)   # src/tools/<name>/ that link rfgo_ros

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

if(RFGO_WITH_ROS)
  set(RFGO_MESSAGE_DEPENDENCIES std_msgs geometry_msgs)
  find_package(catkin REQUIRED COMPONENTS
    roscpp std_msgs sensor_msgs nav_msgs geometry_msgs diagnostic_msgs diagnostic_updater
    tf2 tf2_ros rosbag std_srvs topic_tools message_generation)

  # ublox_msgs RXM-RAWX / RXM-SFRBX, wire-identical to the ublox driver's (ublox_msgs/), built in the same devel
  # space. Turn off when the driver's own ublox_msgs is in the workspace.
  option(RFGO_BUILD_UBLOX_MSGS "Build rfgo's copy of the ublox_msgs raw-data messages" ON)
  if(RFGO_BUILD_UBLOX_MSGS)
    add_subdirectory(ublox_msgs)
  else()
    find_package(ublox_msgs REQUIRED)
  endif()

  # ---------------------------------------------------------------- messages (the public interface)
  file(GLOB RFGO_MESSAGE_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/msg CONFIGURE_DEPENDS msg/*.msg)
  add_message_files(FILES ${RFGO_MESSAGE_FILES})
  generate_messages(DEPENDENCIES ${RFGO_MESSAGE_DEPENDENCIES})

  catkin_package(
    INCLUDE_DIRS include
    LIBRARIES rfgo_core rfgo_ros
    CATKIN_DEPENDS roscpp std_msgs sensor_msgs nav_msgs geometry_msgs diagnostic_msgs
                   diagnostic_updater tf2 tf2_ros rosbag std_srvs topic_tools message_runtime
    DEPENDS EIGEN3 CERES)
  set(RFGO_RUNTIME_DIR ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME})
  set(RFGO_BIN_DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  set(RFGO_LIB_DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
  set(RFGO_INCLUDE_DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
  set(RFGO_SHARE_DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
  set(RFGO_BUILD_TESTS ${CATKIN_ENABLE_TESTING})
else()
  message(STATUS "rfgo: RFGO_WITH_ROS=OFF: core, unit tests and ROS-free tools only")
  include(GNUInstallDirs)
  set(RFGO_RUNTIME_DIR ${CMAKE_BINARY_DIR}/devel/lib/${PROJECT_NAME})
  set(RFGO_BIN_DESTINATION ${CMAKE_INSTALL_LIBDIR}/${PROJECT_NAME})
  set(RFGO_LIB_DESTINATION ${CMAKE_INSTALL_LIBDIR})
  set(RFGO_INCLUDE_DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${PROJECT_NAME})
  set(RFGO_SHARE_DESTINATION ${CMAKE_INSTALL_DATADIR}/${PROJECT_NAME})
  option(RFGO_BUILD_TESTS "Build the unit tests" ON)
  if(RFGO_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_custom_target(tests)   # as catkin's: `cmake --build . --target tests` builds every test
  endif()
endif()

# ------------------------------------------------------------------ ROS-free core library
file(GLOB_RECURSE RFGO_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/core/*.cpp)
add_library(rfgo_core ${RFGO_CORE_SOURCES})
target_include_directories(rfgo_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rfgo_core PUBLIC Eigen3::Eigen Ceres::ceres yaml-cpp Threads::Threads)
target_compile_options(rfgo_core PRIVATE ${RFGO_WARNING_FLAGS})

# ------------------------------------------------------------------ ROS adapters and the node
if(RFGO_WITH_ROS)
  file(GLOB_RECURSE RFGO_ROS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/ros/*.cpp)
  list(FILTER RFGO_ROS_SOURCES EXCLUDE REGEX ".*_main\\.cpp$")
  add_library(rfgo_ros ${RFGO_ROS_SOURCES})
  target_include_directories(rfgo_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${catkin_INCLUDE_DIRS})
  target_link_libraries(rfgo_ros PUBLIC rfgo_core ${catkin_LIBRARIES})
  target_compile_options(rfgo_ros PRIVATE ${RFGO_WARNING_FLAGS})
  add_dependencies(rfgo_ros ${PROJECT_NAME}_generate_messages_cpp ublox_msgs_generate_messages_cpp ${catkin_EXPORTED_TARGETS})

  add_executable(rfgo_node ${CMAKE_CURRENT_SOURCE_DIR}/src/ros/fusion/rfgo_node_main.cpp)
  target_link_libraries(rfgo_node rfgo_ros)
  target_compile_options(rfgo_node PRIVATE ${RFGO_WARNING_FLAGS})
  install(TARGETS rfgo_node RUNTIME DESTINATION ${RFGO_BIN_DESTINATION})
endif()

# ------------------------------------------------------------------ command-line tools
include(cmake/rfgo_helpers.cmake)
file(GLOB RFGO_TOOL_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/tools/*)
foreach(tool_dir ${RFGO_TOOL_DIRS})
  if(IS_DIRECTORY ${tool_dir})
    get_filename_component(tool_name ${tool_dir} NAME)
    if(tool_name IN_LIST RFGO_ROS_TOOLS)
      if(RFGO_WITH_ROS)
        rfgo_add_tool(${tool_name} ${tool_dir} rfgo_ros)
      endif()
    else()
      rfgo_add_tool(${tool_name} ${tool_dir} rfgo_core)
    endif()
  endif()
endforeach()

# ------------------------------------------------------------------ per-module extras
file(GLOB RFGO_MODULE_CMAKE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/modules/*.cmake)
foreach(module_file ${RFGO_MODULE_CMAKE})
  include(${module_file})
endforeach()

# ------------------------------------------------------------------ tests and benchmarks
if(RFGO_BUILD_TESTS)
  file(GLOB_RECURSE RFGO_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/unit/*/test_*.cpp)
  foreach(test_file ${RFGO_UNIT_TESTS})
    rfgo_add_unit_test(${test_file})
  endforeach()
  if(RFGO_WITH_ROS)
    add_subdirectory(test/ros)
  endif()
endif()

option(RFGO_BUILD_BENCHMARKS "Build the Google Benchmark binaries in bench/" ON)
if(RFGO_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB RFGO_BENCHMARKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cpp)
    foreach(bench_file ${RFGO_BENCHMARKS})
      rfgo_add_benchmark(${bench_file})
    endforeach()
  else()
    message(STATUS "rfgo: Google Benchmark not found, benchmarks are not built")
  endif()
endif()

# ------------------------------------------------------------------ install
install(TARGETS rfgo_core ARCHIVE DESTINATION ${RFGO_LIB_DESTINATION} LIBRARY DESTINATION ${RFGO_LIB_DESTINATION})
if(RFGO_WITH_ROS)
  install(TARGETS rfgo_ros ARCHIVE DESTINATION ${RFGO_LIB_DESTINATION} LIBRARY DESTINATION ${RFGO_LIB_DESTINATION})
endif()
install(DIRECTORY include/rfgo/ DESTINATION ${RFGO_INCLUDE_DESTINATION})
install(DIRECTORY launch config rviz DESTINATION ${RFGO_SHARE_DESTINATION})
