cmake_minimum_required(VERSION 3.10)
project(asu_occupancy)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS asu_core asu_msgs asu_ros_common roscpp std_msgs sensor_msgs nav_msgs
             message_filters tf2_ros diagnostic_msgs diagnostic_updater)
find_package(Eigen3 REQUIRED)
find_package(octomap REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asu_occupancy asu_occupancy_ros
  CATKIN_DEPENDS asu_core
  DEPENDS EIGEN3 OCTOMAP
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})

# ROS-free core (src/*.cpp): links asu_core and OctoMap only.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(asu_occupancy ${CORE_SOURCES})
target_link_libraries(asu_occupancy ${asu_core_LIBRARIES} ${OCTOMAP_LIBRARIES})
# Lets the compiler inline the ray caster's per-pixel helpers within the shared library.
target_compile_options(asu_occupancy PRIVATE -fno-semantic-interposition)

# ROS adapter (src/ros/) and node.
file(GLOB ROS_SOURCES CONFIGURE_DEPENDS src/ros/*.cpp)
add_library(asu_occupancy_ros ${ROS_SOURCES})
target_link_libraries(asu_occupancy_ros asu_occupancy ${catkin_LIBRARIES})
add_dependencies(asu_occupancy_ros ${catkin_EXPORTED_TARGETS})
add_executable(asu_occupancy_node src/nodes/asu_occupancy_node.cpp)
target_link_libraries(asu_occupancy_node asu_occupancy_ros)

install(TARGETS asu_occupancy asu_occupancy_ros asu_occupancy_node
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Core tests: one binary, no roscore.
  file(GLOB TESTS CONFIGURE_DEPENDS test/*_test.cpp)
  catkin_add_gtest(asu_occupancy_test ${TESTS})
  target_link_libraries(asu_occupancy_test asu_occupancy ${GTEST_MAIN_LIBRARIES})
  # Message conversions of the ROS adapter (no roscore either).
  file(GLOB ROS_TESTS CONFIGURE_DEPENDS test/ros/*_test.cpp)
  catkin_add_gtest(asu_occupancy_ros_test ${ROS_TESTS})
  target_link_libraries(asu_occupancy_ros_test asu_occupancy_ros ${GTEST_MAIN_LIBRARIES})
  # The node's ROS face, fed by the simulator.
  find_package(rostest REQUIRED)
  file(GLOB ROSTESTS CONFIGURE_DEPENDS test/ros/*.test)
  foreach(t ${ROSTESTS})
    add_rostest(${t})
  endforeach()
endif()
