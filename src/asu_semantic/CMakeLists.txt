cmake_minimum_required(VERSION 3.10)
project(asu_semantic)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS asu_core asu_fusion asu_sim)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core dnn)
find_package(nlohmann_json REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asu_semantic asu_semantic_eval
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

# ROS-free evaluation against the simulator's ground truth (src/eval/*.cpp).
file(GLOB EVAL_SOURCES CONFIGURE_DEPENDS src/eval/*.cpp)
add_library(asu_semantic_eval ${EVAL_SOURCES})
target_link_libraries(asu_semantic_eval asu_semantic ${catkin_LIBRARIES})

# Command-line tools (ROS-free): one executable per tools/*.cpp, named asu_semantic_<file>.
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS tools/*.cpp)
foreach(src ${TOOL_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(asu_semantic_${name} ${src})
  target_link_libraries(asu_semantic_${name} asu_semantic_eval ${catkin_LIBRARIES}
                        nlohmann_json::nlohmann_json)
  install(TARGETS asu_semantic_${name} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

install(TARGETS asu_semantic asu_semantic_eval
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
install(DIRECTORY model/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/model)

if(CATKIN_ENABLE_TESTING)
  file(GLOB TESTS CONFIGURE_DEPENDS test/*_test.cpp)
  if(TESTS)
    catkin_add_gtest(asu_semantic_test ${TESTS})
    target_link_libraries(asu_semantic_test asu_semantic_eval ${catkin_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
  endif()
  # The whole training pipeline (dataset tool, PyTorch training, ONNX export checked against
  # OpenCV DNN) on a tiny dataset: seconds. Needs the dataset tool built first.
  add_test(NAME asu_semantic_training_smoke
           COMMAND env ASU_SKIP_BUILD=1 ASU_DATASET_JOBS=1
                   ${CMAKE_CURRENT_SOURCE_DIR}/../../scripts/train_semantic.sh --smoke
                   --out ${CMAKE_CURRENT_BINARY_DIR}/training_smoke)
endif()

# ROS adapter (src/ros/), node and their tests. The ROS packages are found by a second
# find_package(catkin) here, after everything above: catkin_LIBRARIES holds the components of the
# latest call only, so the core, eval, tools and core tests above stay free of roscpp.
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
