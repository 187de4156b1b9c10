cmake_minimum_required(VERSION 3.10)
project(asu_semantic)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS asu_core asu_fusion)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core dnn imgproc)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asu_semantic
  CATKIN_DEPENDS asu_core asu_fusion
  DEPENDS EIGEN3 OpenCV
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
add_definitions(-DASU_SEMANTIC_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/model"
                -DASU_SEMANTIC_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test")

# ROS-free core (src/*.cpp): input encoding, the ONNX model, the incremental block store, objects.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(asu_semantic ${CORE_SOURCES})
target_link_libraries(asu_semantic ${asu_fusion_LIBRARIES} ${asu_core_LIBRARIES} ${OpenCV_LIBS})

# Evaluation, the dataset tool and the benchmark (they need the simulator's ground truth):
# package asu_eval.

install(TARGETS asu_semantic
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
install(DIRECTORY model/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/model)

if(CATKIN_ENABLE_TESTING)
  file(GLOB TESTS CONFIGURE_DEPENDS test/*_test.cpp)
  if(TESTS)
    catkin_add_gtest(asu_semantic_test ${TESTS})
    target_link_libraries(asu_semantic_test asu_semantic ${GTEST_MAIN_LIBRARIES})
  endif()
endif()

# ROS adapter (src/ros/), node and their tests. The ROS packages are found by a second
# find_package(catkin) here, after everything above: catkin_LIBRARIES holds the components of the
# latest call only, so the core and its tests above stay free of roscpp.
find_package(catkin REQUIRED COMPONENTS roscpp roslib std_msgs sensor_msgs geometry_msgs
             visualization_msgs diagnostic_msgs diagnostic_updater asu_msgs asu_ros_common)
include_directories(${catkin_INCLUDE_DIRS})
file(GLOB ROS_SOURCES CONFIGURE_DEPENDS src/ros/*.cpp)
add_library(asu_semantic_ros ${ROS_SOURCES})
target_link_libraries(asu_semantic_ros asu_semantic ${catkin_LIBRARIES})
add_dependencies(asu_semantic_ros ${catkin_EXPORTED_TARGETS})
add_executable(asu_semantic_node src/nodes/asu_semantic_node.cpp)
target_link_libraries(asu_semantic_node asu_semantic_ros)
install(TARGETS asu_semantic_ros asu_semantic_node
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Message conversions and the TSDF input of the ROS adapter: no roscore.
  file(GLOB ROS_TESTS CONFIGURE_DEPENDS test/ros/*_test.cpp)
  catkin_add_gtest(asu_semantic_ros_test ${ROS_TESTS})
  target_link_libraries(asu_semantic_ros_test asu_semantic_ros ${GTEST_MAIN_LIBRARIES})
  # The node's ROS face: fed by the simulator and the fusion node; start-up failures.
  find_package(rostest REQUIRED)
  file(GLOB ROSTESTS CONFIGURE_DEPENDS test/ros/*.test)
  foreach(t ${ROSTESTS})
    add_rostest(${t})
  endforeach()
endif()
