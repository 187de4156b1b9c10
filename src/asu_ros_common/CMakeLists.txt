cmake_minimum_required(VERSION 3.10)
project(asu_ros_common)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS asu_core roscpp sensor_msgs geometry_msgs diagnostic_msgs
             diagnostic_updater)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asu_ros_common
  CATKIN_DEPENDS asu_core roscpp sensor_msgs geometry_msgs diagnostic_msgs diagnostic_updater
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

add_library(asu_ros_common src/ros/conversions.cpp src/ros/depth_image_conversions.cpp
            src/ros/frame_diagnostics.cpp)
target_link_libraries(asu_ros_common ${catkin_LIBRARIES})
add_dependencies(asu_ros_common ${catkin_EXPORTED_TARGETS})

install(TARGETS asu_ros_common
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(asu_ros_common_test test/conversions_test.cpp
                   test/depth_image_conversions_test.cpp)
  target_link_libraries(asu_ros_common_test asu_ros_common ${GTEST_MAIN_LIBRARIES})
endif()
