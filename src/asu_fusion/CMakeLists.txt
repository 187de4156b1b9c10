cmake_minimum_required(VERSION 3.10)
project(asu_fusion)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS asu_core asu_msgs asu_ros_common roscpp std_msgs sensor_msgs
             geometry_msgs visualization_msgs message_filters tf2_ros pcl_conversions
             diagnostic_msgs diagnostic_updater)
find_package(Eigen3 REQUIRED)
find_package(PCL REQUIRED COMPONENTS common io)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asu_fusion
  CATKIN_DEPENDS asu_core
  DEPENDS EIGEN3 PCL
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})

# ROS-free core (src/*.cpp): links asu_core, Eigen and PCL only, never roscpp.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(asu_fusion ${CORE_SOURCES})
# The per-pixel and per-voxel loops use branch-free comparisons; GCC vectorises them only when
# floating-point comparisons may not trap (nothing here relies on FP exceptions).
set_source_files_properties(src/tsdf_integrator.cpp src/band_candidates.cpp PROPERTIES
                            COMPILE_OPTIONS -fno-trapping-math)
target_link_libraries(asu_fusion ${asu_core_LIBRARIES} ${PCL_COMMON_LIBRARIES})

# Command-line tool (ROS-free): volume info and volume -> PLY mesh.
add_executable(asu_volume_tool tools/asu_volume_tool.cpp)
target_link_libraries(asu_volume_tool asu_fusion)

# ROS adapter and node.
file(GLOB ROS_SOURCES CONFIGURE_DEPENDS src/ros/*.cpp)
add_library(asu_fusion_ros ${ROS_SOURCES})
target_link_libraries(asu_fusion_ros asu_fusion ${catkin_LIBRARIES})
add_dependencies(asu_fusion_ros ${catkin_EXPORTED_TARGETS})
add_executable(asu_fusion_node src/nodes/asu_fusion_node.cpp)
target_link_libraries(asu_fusion_node asu_fusion_ros)

install(TARGETS asu_fusion asu_fusion_ros asu_fusion_node asu_volume_tool
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Core tests: one binary, no roscore.
  file(GLOB TESTS CONFIGURE_DEPENDS test/*_test.cpp)
  catkin_add_gtest(asu_fusion_test ${TESTS})
  target_link_libraries(asu_fusion_test asu_fusion ${PCL_IO_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
  # Message conversions of the ROS adapter: no roscore either.
  file(GLOB ROS_TESTS CONFIGURE_DEPENDS test/ros/*_test.cpp)
  catkin_add_gtest(asu_fusion_ros_test ${ROS_TESTS})
  target_link_libraries(asu_fusion_ros_test asu_fusion_ros ${GTEST_MAIN_LIBRARIES})
  # The node's ROS face, fed by the simulator.
  find_package(rostest REQUIRED)
  file(GLOB ROSTESTS CONFIGURE_DEPENDS test/ros/*.test)
  foreach(t ${ROSTESTS})
    add_rostest(${t})
  endforeach()
endif()
