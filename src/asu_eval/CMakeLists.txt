cmake_minimum_required(VERSION 3.10)
project(asu_eval)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS asu_core asu_sim asu_fusion asu_occupancy asu_semantic)
find_package(Eigen3 REQUIRED)
find_package(octomap REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core dnn imgproc)
find_package(nlohmann_json REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES asu_eval
  CATKIN_DEPENDS asu_core asu_sim asu_fusion asu_occupancy asu_semantic
  DEPENDS EIGEN3 OCTOMAP OpenCV
)

# asu_occupancy exports its ROS adapter too: evaluation links the ROS-free libraries only.
list(FILTER catkin_LIBRARIES EXCLUDE REGEX "asu_occupancy_ros")
include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS}
                    ${OpenCV_INCLUDE_DIRS})
# The shipped network and the training splits stay in asu_semantic (its source folder here).
get_filename_component(PACKAGE_REAL_DIR ${CMAKE_CURRENT_SOURCE_DIR} REALPATH)
get_filename_component(ASU_SEMANTIC_DIR ${PACKAGE_REAL_DIR}/../asu_semantic ABSOLUTE)
add_definitions(-DASU_SEMANTIC_MODEL_DIR="${ASU_SEMANTIC_DIR}/model"
                -DASU_SEMANTIC_TEST_DIR="${ASU_SEMANTIC_DIR}/test")

# ROS-free evaluation against the simulator's ground truth, dataset export, benchmark parts.
file(GLOB SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(asu_eval ${SOURCES})
target_link_libraries(asu_eval ${catkin_LIBRARIES} ${OCTOMAP_LIBRARIES} ${OpenCV_LIBS})

# Command-line tools (ROS-free): one executable per tools/*.cpp, named asu_semantic_<file> as
# before the move (rosrun asu_eval asu_semantic_bench).
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS tools/*.cpp)
foreach(src ${TOOL_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(asu_semantic_${name} ${src})
  target_link_libraries(asu_semantic_${name} asu_eval ${catkin_LIBRARIES}
                        nlohmann_json::nlohmann_json)
  install(TARGETS asu_semantic_${name} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

install(TARGETS asu_eval
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
catkin_install_python(PROGRAMS scripts/onnxruntime_peer.py
                      DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  file(GLOB TESTS CONFIGURE_DEPENDS test/*_test.cpp)
  catkin_add_gtest(asu_eval_test ${TESTS})
  target_link_libraries(asu_eval_test asu_eval ${catkin_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
  # Test helpers of the packages under evaluation: the shipped model, the synthetic room.
  target_include_directories(asu_eval_test PRIVATE ${ASU_SEMANTIC_DIR}/test
                             ${PACKAGE_REAL_DIR}/../asu_occupancy/test)
  # asu_semantic_bench end to end with the fixture image model: weight 0 = the 3-D figures.
  add_test(NAME asu_semantic_bench_image_fusion
           COMMAND ${PACKAGE_REAL_DIR}/test/bench_image_fusion_e2e.sh
                   $<TARGET_FILE:asu_semantic_bench>
                   ${ASU_SEMANTIC_DIR}/test/fixtures/image_17_classes.onnx)
  # The whole training pipeline (dataset tool, PyTorch training, ONNX export checked against
  # OpenCV DNN) on a tiny dataset: seconds. Needs the dataset tool built first.
  add_test(NAME asu_semantic_training_smoke
           COMMAND env ASU_SKIP_BUILD=1 ASU_DATASET_JOBS=1
                   ${PACKAGE_REAL_DIR}/../../scripts/train_semantic.sh --smoke
                   --out ${CMAKE_CURRENT_BINARY_DIR}/training_smoke)
  # The same for the 2-D appearance module (scripts/train_image.sh --smoke): seconds.
  add_test(NAME asu_semantic_image_training_smoke
           COMMAND env ASU_SKIP_BUILD=1 ASU_DATASET_JOBS=1
                   ${PACKAGE_REAL_DIR}/../../scripts/train_image.sh --smoke
                   --out ${CMAKE_CURRENT_BINARY_DIR}/image_training_smoke)
endif()
