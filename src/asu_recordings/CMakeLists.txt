cmake_minimum_required(VERSION 3.10)
project(asu_recordings)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS asu_core asu_ros_common roscpp rosbag rosgraph_msgs
             std_msgs sensor_msgs geometry_msgs tf2_msgs)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc)
find_package(nlohmann_json REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asu_recordings
  CATKIN_DEPENDS asu_core
  DEPENDS EIGEN3
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# ROS-free core (src/*.cpp): asu_core, Eigen and OpenCV only, never roscpp.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(asu_recordings ${CORE_SOURCES})
target_link_libraries(asu_recordings ${asu_core_LIBRARIES} ${OpenCV_LIBS} nlohmann_json::nlohmann_json)

# ROS adapter and nodes.
file(GLOB ROS_SOURCES CONFIGURE_DEPENDS src/ros/*.cpp)
add_library(asu_recordings_ros ${ROS_SOURCES})
target_link_libraries(asu_recordings_ros asu_recordings ${catkin_LIBRARIES})
add_dependencies(asu_recordings_ros ${catkin_EXPORTED_TARGETS})
add_executable(asu_rgbd_player src/nodes/asu_rgbd_player.cpp)
target_link_libraries(asu_rgbd_player asu_recordings_ros)
add_executable(asu_save_labelled_surface src/nodes/asu_save_labelled_surface.cpp)
target_link_libraries(asu_save_labelled_surface asu_recordings_ros)

install(TARGETS asu_recordings asu_recordings_ros asu_rgbd_player asu_save_labelled_surface
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
catkin_install_python(PROGRAMS scripts/recording_report.py
                      DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# The report's geometry module, imported from the report's own folder.
install(FILES scripts/room_planes.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The shared data folder (../shared from the repository root), found through the real path
  # since the workspace reaches the sources through a symlink.
  get_filename_component(PACKAGE_DIR ${CMAKE_CURRENT_SOURCE_DIR} REALPATH)
  get_filename_component(SHARED_DIR ${PACKAGE_DIR}/../../../shared ABSOLUTE)
  # Core tests: one binary, no roscore.
  file(GLOB TESTS CONFIGURE_DEPENDS test/*_test.cpp)
  list(FILTER TESTS EXCLUDE REGEX "sim_sequence_test\\.cpp$")
  catkin_add_gtest(asu_recordings_test ${TESTS})
  target_link_libraries(asu_recordings_test asu_recordings ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(asu_recordings_test PRIVATE
    ASU_RGBD_SAMPLES_DIR="${SHARED_DIR}/data/rgbd_samples")
  # The report's floor and wall figures on synthetic voxel rooms (python, numpy; ~2 s).
  add_test(NAME asu_recordings_room_planes
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/room_planes_test.py)
  # Message conversions of the ROS adapter: no roscore either.
  file(GLOB ROS_TESTS CONFIGURE_DEPENDS test/ros/*_test.cpp)
  catkin_add_gtest(asu_recordings_ros_test ${ROS_TESTS})
  target_link_libraries(asu_recordings_ros_test asu_recordings_ros ${GTEST_MAIN_LIBRARIES})
  # The player's ROS face, in-process against a rostest master.
  find_package(rostest REQUIRED)
  add_rostest_gtest(asu_recordings_player_node_test test/ros/player_node.test
                    test/ros/player_node_rostest.cpp)
  target_link_libraries(asu_recordings_player_node_test asu_recordings_ros ${GTEST_LIBRARIES})
  # Sequences written from the simulator's renderer (test-only dependency on asu_sim): the
  # tool writes them for scripts/map_recording.sh, the test reads them back.
  find_package(asu_sim QUIET)
  if(asu_sim_FOUND)
    include_directories(${asu_sim_INCLUDE_DIRS})
    add_library(asu_recordings_sim tools/sim_sequence.cpp)
    target_link_libraries(asu_recordings_sim asu_recordings ${asu_sim_LIBRARIES})
    add_executable(asu_sim_recording tools/asu_sim_recording.cpp)
    target_link_libraries(asu_sim_recording asu_recordings_sim)
    catkin_add_gtest(asu_recordings_sim_test test/sim_sequence_test.cpp)
    target_link_libraries(asu_recordings_sim_test asu_recordings_sim ${GTEST_MAIN_LIBRARIES})
  else()
    message(STATUS "asu_recordings: asu_sim not found, the simulator sequence test is not built")
  endif()
endif()
