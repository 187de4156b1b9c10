cmake_minimum_required(VERSION 3.10)
project(asu_system_tests)

find_package(catkin REQUIRED)
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  file(GLOB SYSTEM_TESTS CONFIGURE_DEPENDS system/*.test)
  foreach(t ${SYSTEM_TESTS})
    add_rostest(${t})
  endforeach()
endif()

if(CATKIN_ENABLE_TESTING)
  # Every command-line tool answers --help on stdout with exit 0 (tools/help_test.sh).
  # (catkin_ws/src/asu_test is a link to test/: resolve it before going up)
  get_filename_component(TEST_DIR ${CMAKE_CURRENT_SOURCE_DIR} REALPATH)
  get_filename_component(REPO_DIR ${TEST_DIR}/.. ABSOLUTE)
  add_test(NAME asu_tools_help
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/help_test.sh ${CATKIN_DEVEL_PREFIX} ${REPO_DIR})
  # The runtime packages name neither the simulator, the bench nor asu_eval, and configure alone
  # in a scratch workspace (tools/runtime_alone_test.py; ~15 s).
  add_test(NAME asu_runtime_alone
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/runtime_alone_test.py
                   ${REPO_DIR})
endif()
