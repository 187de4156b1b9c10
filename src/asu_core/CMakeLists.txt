cmake_minimum_required(VERSION 3.10)
project(asu_core)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asu_core
  DEPENDS EIGEN3
)

add_library(asu_core src/class_catalog.cpp src/distance_transform.cpp src/grid_2d.cpp
            src/pinhole_camera.cpp src/transform.cpp)
target_include_directories(asu_core PUBLIC include ${EIGEN3_INCLUDE_DIRS})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(asu_core_test test/class_catalog_test.cpp test/grid_2d_test.cpp
                   test/transform_test.cpp test/voxel_grid_test.cpp)
  target_link_libraries(asu_core_test asu_core ${GTEST_MAIN_LIBRARIES})
endif()
