cmake_minimum_required(VERSION 3.10)
project(asu_fusion)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS asu_core)
find_package(Eigen3 REQUIRED)
find_package(PCL REQUIRED COMPONENTS common io)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asu_fusion
  CATKIN_DEPENDS asu_core
  DEPENDS EIGEN3 PCL
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})

# ROS-free core.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
if(NOT CORE_SOURCES)
  return()  # the package is being written
endif()
add_library(asu_fusion ${CORE_SOURCES})
target_link_libraries(asu_fusion ${catkin_LIBRARIES} ${PCL_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  file(GLOB TESTS CONFIGURE_DEPENDS test/*_test.cpp)
  if(NOT TESTS)
    return()
  endif()
  catkin_add_gtest(asu_fusion_test ${TESTS})
  target_link_libraries(asu_fusion_test asu_fusion ${GTEST_MAIN_LIBRARIES})
endif()
