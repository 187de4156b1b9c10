cmake_minimum_required(VERSION 3.10)
project(asu_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS asu_core asu_msgs asu_ros_common roscpp rosgraph_msgs std_msgs std_srvs
             geometry_msgs sensor_msgs nav_msgs tf2_ros diagnostic_msgs diagnostic_updater)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(sdformat12 REQUIRED)
find_package(assimp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asu_sim asu_sim_scene asu_sim_world asu_sim_render asu_sim_physics
  CATKIN_DEPENDS asu_core
  DEPENDS EIGEN3
)

# ROS-free core, one library per module (src/<module>/); src/ros and src/nodes hold the ROS face.
include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

file(GLOB SCENE_SOURCES CONFIGURE_DEPENDS src/scene/*.cpp)
add_library(asu_sim_scene ${SCENE_SOURCES})
target_link_libraries(asu_sim_scene ${catkin_LIBRARIES} yaml-cpp)

file(GLOB WORLD_SOURCES CONFIGURE_DEPENDS src/world/*.cpp)
add_library(asu_sim_world ${WORLD_SOURCES})
target_link_libraries(asu_sim_world asu_sim_scene sdformat12::sdformat12 assimp::assimp yaml-cpp)

file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS src/render/*.cpp)
add_library(asu_sim_render ${RENDER_SOURCES})
target_link_libraries(asu_sim_render asu_sim_scene ${OpenCV_LIBS})

file(GLOB PHYSICS_SOURCES CONFIGURE_DEPENDS src/physics/*.cpp)
add_library(asu_sim_physics ${PHYSICS_SOURCES})
target_link_libraries(asu_sim_physics asu_sim_scene PkgConfig::ODE)

file(GLOB SIM_SOURCES CONFIGURE_DEPENDS src/sim/*.cpp)
add_library(asu_sim ${SIM_SOURCES})
target_link_libraries(asu_sim asu_sim_scene asu_sim_world asu_sim_render asu_sim_physics
                      nlohmann_json::nlohmann_json)
get_filename_component(ASU_SIM_REAL_DIR ${CMAKE_CURRENT_SOURCE_DIR} REALPATH)
target_compile_definitions(asu_sim PRIVATE
  ASU_SIM_DEFAULT_CLASS_MAP="${ASU_SIM_REAL_DIR}/config/class_map.yaml")

# Command-line tools (ROS-free).
add_executable(asu_scene_tool tools/asu_scene_tool.cpp)
target_link_libraries(asu_scene_tool asu_sim nlohmann_json::nlohmann_json)
add_executable(asu_sim_bench tools/asu_sim_bench.cpp)
target_link_libraries(asu_sim_bench asu_sim nlohmann_json::nlohmann_json)

# ROS adapter and node.
file(GLOB ROS_SOURCES CONFIGURE_DEPENDS src/ros/*.cpp)
add_library(asu_sim_ros ${ROS_SOURCES})
target_link_libraries(asu_sim_ros asu_sim nlohmann_json::nlohmann_json ${catkin_LIBRARIES})
add_dependencies(asu_sim_ros ${catkin_EXPORTED_TARGETS})
add_executable(asu_sim_node src/nodes/asu_sim_node.cpp)
target_link_libraries(asu_sim_node asu_sim_ros)
add_executable(asu_sim_referee src/nodes/asu_sim_referee.cpp)
target_link_libraries(asu_sim_referee asu_sim_ros)

install(TARGETS asu_sim asu_sim_scene asu_sim_world asu_sim_render asu_sim_physics asu_sim_ros
        asu_sim_node asu_sim_referee asu_scene_tool asu_sim_bench
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The shared data folder (../shared from the repository root) is found through the real path,
  # since the workspace reaches the sources through a symlink.
  get_filename_component(PACKAGE_DIR ${CMAKE_CURRENT_SOURCE_DIR} REALPATH)
  get_filename_component(REPO_PARENT_DIR ${PACKAGE_DIR}/../../.. ABSOLUTE)
  # One gtest binary per core module: test/<module>/*_test.cpp.
  foreach(module scene world render physics sim)
    file(GLOB TESTS CONFIGURE_DEPENDS test/${module}/*_test.cpp)
    if(TESTS)
      catkin_add_gtest(asu_sim_${module}_test ${TESTS})
      if(module STREQUAL "sim")
        target_link_libraries(asu_sim_${module}_test asu_sim ${GTEST_MAIN_LIBRARIES})
      else()
        target_link_libraries(asu_sim_${module}_test asu_sim_${module} ${GTEST_MAIN_LIBRARIES})
      endif()
      target_compile_definitions(asu_sim_${module}_test PRIVATE
        ASU_SHARED_DIR="${REPO_PARENT_DIR}/shared" ASU_SIM_CONFIG_DIR="${PACKAGE_DIR}/config")
    endif()
  endforeach()
  find_package(rostest REQUIRED)
  file(GLOB ROSTESTS CONFIGURE_DEPENDS test/ros/*.test)
  foreach(t ${ROSTESTS})
    add_rostest(${t})
  endforeach()
endif()
