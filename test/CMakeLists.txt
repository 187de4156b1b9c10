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
