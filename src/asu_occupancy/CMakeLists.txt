cmake_minimum_required(VERSION 3.10)
project(asu_occupancy)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS asu_core)
find_package(Eigen3 REQUIRED)
find_package(octomap REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asu_occupancy
  CATKIN_DEPENDS asu_core
  DEPENDS EIGEN3 OCTOMAP
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})

# ROS-free core.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
if(NOT CORE_SOURCES)
  return()  # the package is being written
endif()
add_library(asu_occupancy ${CORE_SOURCES})
target_link_libraries(asu_occupancy ${catkin_LIBRARIES} ${OCTOMAP_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  file(GLOB TESTS CONFIGURE_DEPENDS test/*_test.cpp)
  if(NOT TESTS)
    return()
  endif()
  catkin_add_gtest(asu_occupancy_test ${TESTS})
  target_link_libraries(asu_occupancy_test asu_occupancy ${GTEST_MAIN_LIBRARIES})
endif()
