cmake_minimum_required(VERSION 3.5)
project(situ_msgs)

# The message files, in dependency order. situ itself needs no build: its Python host reads
# these files at run time (rosbags for bags, genpy for the live ROS 1 node).
set(SITU_MSGS
  Ego.msg Automation.msg Vehicle.msg Gaze.msg LaneEnd.msg Road.msg Scene.msg GazeSample.msg
  Detail.msg Cause.msg Divergence.msg Gap.msg Relation.msg Fluent.msg Location.msg LaneChange.msg Position.msg
  View.msg Score.msg VehicleStatus.msg Awareness.msg SagatQuery.msg Assessment.msg
)

find_package(catkin QUIET COMPONENTS message_generation std_msgs)

if(catkin_FOUND)
  # ROS 1 (catkin_make / catkin build)
  add_message_files(FILES ${SITU_MSGS})
  generate_messages(DEPENDENCIES std_msgs)
  catkin_package(CATKIN_DEPENDS message_runtime std_msgs)
else()
  # ROS 2 (colcon build)
  find_package(ament_cmake REQUIRED)
  find_package(rosidl_default_generators REQUIRED)
  find_package(std_msgs REQUIRED)
  set(SITU_MSG_PATHS)
  foreach(m ${SITU_MSGS})
    list(APPEND SITU_MSG_PATHS "msg/${m}")
  endforeach()
  rosidl_generate_interfaces(${PROJECT_NAME} ${SITU_MSG_PATHS} DEPENDENCIES std_msgs)
  ament_export_dependencies(rosidl_default_runtime)
  ament_package()
endif()
