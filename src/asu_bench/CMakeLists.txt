cmake_minimum_required(VERSION 3.10)
project(asu_bench)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS asu_core asu_sim asu_fusion asu_occupancy)
find_package(Eigen3 REQUIRED)
find_package(nlohmann_json REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asu_bench
  CATKIN_DEPENDS asu_core asu_sim asu_fusion asu_occupancy
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# ROS-free core: workloads and metrics shared by the benchmark programs.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(asu_bench ${CORE_SOURCES})
target_link_libraries(asu_bench ${catkin_LIBRARIES})

add_executable(asu_mapping_bench tools/mapping_bench.cpp)
target_link_libraries(asu_mapping_bench asu_bench ${catkin_LIBRARIES} nlohmann_json::nlohmann_json)

if(CATKIN_ENABLE_TESTING)
  file(GLOB TESTS CONFIGURE_DEPENDS test/*_test.cpp)
  catkin_add_gtest(asu_bench_test ${TESTS})
  target_link_libraries(asu_bench_test asu_bench ${GTEST_MAIN_LIBRARIES})
endif()
