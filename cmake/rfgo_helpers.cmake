# Helpers used by the top-level CMakeLists.txt. Each test, tool and benchmark links rfgo_core only:
# nothing outside src/ros and the ROS tools (RFGO_ROS_TOOLS) may depend on ROS.
# They work with and without catkin (RFGO_WITH_ROS): executables go to RFGO_RUNTIME_DIR.

# rfgo_add_tool(<name> <dir> <library>): an executable from every .cpp under <dir>, linked to <library>
# (rfgo_core, or rfgo_ros for a ROS tool).
function(rfgo_add_tool tool_name tool_dir link_library)
  file(GLOB_RECURSE tool_sources CONFIGURE_DEPENDS ${tool_dir}/*.cpp)
  if(NOT tool_sources)
    return()
  endif()
  add_executable(${tool_name} ${tool_sources})
  target_link_libraries(${tool_name} ${link_library})
  target_compile_options(${tool_name} PRIVATE ${RFGO_WARNING_FLAGS})
  set_target_properties(${tool_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${RFGO_RUNTIME_DIR})
  install(TARGETS ${tool_name} RUNTIME DESTINATION ${RFGO_BIN_DESTINATION})
endfunction()

# rfgo_add_unit_test(<file>): test/unit/<module>/test_<x>.cpp -> gtest test_<module>_<x>, registered with
# ctest (through catkin_add_gtest with ROS, add_test without) and built by the target `tests`.
# The tests find the source tree through RFGO_SOURCE_DIR (for ../shared/data) and the tools
# through RFGO_TOOL_DIR.
function(rfgo_add_unit_test test_file)
  get_filename_component(test_stem ${test_file} NAME_WE)
  get_filename_component(module_dir ${test_file} DIRECTORY)
  get_filename_component(module_name ${module_dir} NAME)
  string(REGEX REPLACE "^test_" "" test_stem ${test_stem})
  set(test_name test_${module_name}_${test_stem})
  if(NOT TARGET rfgo_test_main)
    add_library(rfgo_test_main STATIC ${CMAKE_CURRENT_SOURCE_DIR}/test/unit/test_main.cpp)
    if(RFGO_WITH_ROS)
      target_link_libraries(rfgo_test_main PUBLIC ${GTEST_LIBRARIES})
      target_include_directories(rfgo_test_main PUBLIC ${GTEST_INCLUDE_DIRS})
    else()
      target_link_libraries(rfgo_test_main PUBLIC GTest::gtest)
    endif()
  endif()
  if(RFGO_WITH_ROS)
    catkin_add_gtest(${test_name} ${test_file})
  else()
    add_executable(${test_name} ${test_file})
    set_target_properties(${test_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${RFGO_RUNTIME_DIR})
    add_test(NAME ${test_name} COMMAND ${test_name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    add_dependencies(tests ${test_name})
  endif()
  # src/core: the tests of internal numerics include their private headers ("estimator/window_information.h").
  target_include_directories(${test_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test/unit ${CMAKE_CURRENT_SOURCE_DIR}/src/core)
  target_link_libraries(${test_name} rfgo_core rfgo_test_main)
  target_compile_options(${test_name} PRIVATE ${RFGO_WARNING_FLAGS})
  target_compile_definitions(${test_name} PRIVATE
    RFGO_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    RFGO_TOOL_DIR="${RFGO_RUNTIME_DIR}")
  if(DEFINED RFGO_EXTRA_TEST_LIBRARIES_${module_name})
    target_link_libraries(${test_name} ${RFGO_EXTRA_TEST_LIBRARIES_${module_name}})
  endif()
  set_property(GLOBAL APPEND PROPERTY RFGO_UNIT_TEST_TARGETS ${test_name})
endfunction()

# rfgo_add_benchmark(<file>): bench/bench_<x>.cpp -> Google Benchmark binary bench_<x>.
function(rfgo_add_benchmark bench_file)
  get_filename_component(bench_name ${bench_file} NAME_WE)
  add_executable(${bench_name} ${bench_file})
  target_include_directories(${bench_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bench)
  target_link_libraries(${bench_name} rfgo_core benchmark::benchmark)
  target_compile_options(${bench_name} PRIVATE ${RFGO_WARNING_FLAGS})
  target_compile_definitions(${bench_name} PRIVATE RFGO_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  set_target_properties(${bench_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endfunction()
