cmake_minimum_required(VERSION 3.10)
project(asu_bench)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS asu_core asu_sim asu_fusion asu_occupancy asu_semantic
             asu_eval asu_planner)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core dnn)
find_package(nlohmann_json REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asu_bench
  CATKIN_DEPENDS asu_core asu_sim asu_fusion asu_occupancy asu_semantic asu_eval asu_planner
)

# asu_occupancy exports its ROS adapter too: the benchmarks link the ROS-free libraries only.
list(FILTER catkin_LIBRARIES EXCLUDE REGEX "asu_occupancy_ros")
include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
get_filename_component(ASU_BENCH_REAL_DIR ${CMAKE_CURRENT_SOURCE_DIR} REALPATH)
add_definitions(-DASU_BENCH_DEFAULT_MODEL="${ASU_BENCH_REAL_DIR}/../asu_semantic/model/semnet_v1.onnx")
# The bookstore of the shared worlds, run by asu_bench when the file is there.
get_filename_component(ASU_BENCH_SHARED_DIR ${ASU_BENCH_REAL_DIR}/../../../shared ABSOLUTE)
add_definitions(-DASU_BENCH_DEFAULT_WORLD="${ASU_BENCH_SHARED_DIR}/worlds/aws_bookstore/worlds/bookstore.world")
# The repository root: paths under it are written relative to it in committed reports.
get_filename_component(ASU_BENCH_REPO_ROOT ${ASU_BENCH_REAL_DIR}/../.. ABSOLUTE)
add_definitions(-DASU_BENCH_REPO_ROOT="${ASU_BENCH_REPO_ROOT}")
add_definitions(-DASU_BENCH_REPORT_SCRIPT="${ASU_BENCH_REAL_DIR}/scripts/bench_report.py")

# ROS-free core: the whole loop in one process, workloads and metrics of the benchmark programs.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(asu_bench ${CORE_SOURCES})
target_link_libraries(asu_bench ${catkin_LIBRARIES} nlohmann_json::nlohmann_json)

add_executable(asu_mapping_bench tools/mapping_bench.cpp)
target_link_libraries(asu_mapping_bench asu_bench ${catkin_LIBRARIES} nlohmann_json::nlohmann_json)
add_executable(asu_planner_bench tools/planner_bench.cpp)
target_link_libraries(asu_planner_bench asu_bench ${catkin_LIBRARIES} nlohmann_json::nlohmann_json)
add_executable(asu_exploration_run tools/exploration_run.cpp)
target_link_libraries(asu_exploration_run asu_bench ${catkin_LIBRARIES} nlohmann_json::nlohmann_json)
# rosrun asu_bench asu_bench: the sweep (the library already holds the target name asu_bench).
add_executable(asu_bench_sweep tools/bench.cpp)
set_target_properties(asu_bench_sweep PROPERTIES OUTPUT_NAME asu_bench)
target_link_libraries(asu_bench_sweep asu_bench ${catkin_LIBRARIES} nlohmann_json::nlohmann_json)
install(TARGETS asu_bench asu_bench_sweep asu_mapping_bench asu_planner_bench asu_exploration_run
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

catkin_install_python(PROGRAMS scripts/bench_report.py scripts/bench_snapshot.py
                      DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES scripts/bench_runs.py scripts/bench_plots.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  file(GLOB TESTS CONFIGURE_DEPENDS test/*_test.cpp)
  if(TESTS)
    catkin_add_gtest(asu_bench_test ${TESTS})
    target_link_libraries(asu_bench_test asu_bench ${catkin_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
    target_compile_definitions(asu_bench_test PRIVATE
                               ASU_BENCH_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test")
  endif()
  # The report from hand-made runs with known answers (fast), then the sweep end to end on the
  # tiny room: --jobs, --shard, merge, resume.
  add_test(NAME asu_bench_report_test
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/bench_report_test.py)
  add_test(NAME asu_bench_shard_merge_test
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/shard_merge_test.py
                   $<TARGET_FILE:asu_bench_sweep> ${CMAKE_CURRENT_SOURCE_DIR}/test/scenes/tiny_room.yaml)
endif()
