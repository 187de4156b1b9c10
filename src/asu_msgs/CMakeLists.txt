cmake_minimum_required(VERSION 3.10)
project(asu_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs)

add_message_files(FILES CollisionEvent.msg FusionStatus.msg Octomap.msg OccupancyInfo.msg
                  OccupancyStatus.msg
                  PlannerStatus.msg
                  SemanticBlock.msg SemanticBlocks.msg SemanticObject.msg
                  SemanticObjects.msg SemanticStatus.msg TsdfBlock.msg TsdfBlocks.msg
                  ViewScoringField.msg ExplorationScore.msg)
add_service_files(FILES FilePath.srv LoadScene.srv SaveGroundTruth.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs)
