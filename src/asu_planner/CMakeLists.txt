cmake_minimum_required(VERSION 3.10)
project(asu_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

# The core needs asu_core only (its 2-D grid types included): no OctoMap. The ROS adapter below
# takes asu_occupancy's message conversions.
find_package(catkin REQUIRED COMPONENTS asu_core)
find_package(Eigen3 REQUIRED)
find_package(nlohmann_json REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asu_planner
  CATKIN_DEPENDS asu_core
  DEPENDS EIGEN3
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# ROS-free core (src/*.cpp): entropy map, view scoring field, NBV, A*, follower, the loop.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(asu_planner ${CORE_SOURCES})
target_link_libraries(asu_planner ${catkin_LIBRARIES})

# Command-line tools (ROS-free): one executable per tools/*.cpp, named asu_planner_<file>.
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS tools/*.cpp)
foreach(src ${TOOL_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(asu_planner_${name} ${src})
  target_link_libraries(asu_planner_${name} asu_planner nlohmann_json::nlohmann_json)
  install(TARGETS asu_planner_${name} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

install(TARGETS asu_planner
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
install(DIRECTORY config/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/config)

if(CATKIN_ENABLE_TESTING)
  file(GLOB TESTS CONFIGURE_DEPENDS test/*_test.cpp)
  if(TESTS)
    catkin_add_gtest(asu_planner_test ${TESTS})
    target_link_libraries(asu_planner_test asu_planner ${GTEST_MAIN_LIBRARIES})
  endif()
endif()

# ROS adapter (src/ros/), node and their tests; a second find_package(catkin) so that the core
# above stays free of roscpp (catkin_LIBRARIES holds the latest call's components).
find_package(catkin REQUIRED COMPONENTS roscpp std_msgs geometry_msgs nav_msgs visualization_msgs
             tf2_ros diagnostic_msgs diagnostic_updater asu_msgs asu_ros_common asu_occupancy)
include_directories(${catkin_INCLUDE_DIRS})
file(GLOB ROS_SOURCES CONFIGURE_DEPENDS src/ros/*.cpp)
if(ROS_SOURCES)
  add_library(asu_planner_ros ${ROS_SOURCES})
  target_link_libraries(asu_planner_ros asu_planner ${catkin_LIBRARIES})
  add_dependencies(asu_planner_ros ${catkin_EXPORTED_TARGETS})
  add_executable(asu_planner_node src/nodes/asu_planner_node.cpp)
  target_link_libraries(asu_planner_node asu_planner_ros)
  install(TARGETS asu_planner_ros asu_planner_node
          ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
          LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
          RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  if(CATKIN_ENABLE_TESTING)
    file(GLOB ROS_TESTS CONFIGURE_DEPENDS test/ros/*_test.cpp)
    if(ROS_TESTS)
      catkin_add_gtest(asu_planner_ros_test ${ROS_TESTS})
      target_link_libraries(asu_planner_ros_test asu_planner_ros ${GTEST_MAIN_LIBRARIES})
    endif()
    find_package(rostest REQUIRED)
    file(GLOB ROSTESTS CONFIGURE_DEPENDS test/ros/*.test)
    foreach(t ${ROSTESTS})
      add_rostest(${t})
    endforeach()
  endif()
endif()
