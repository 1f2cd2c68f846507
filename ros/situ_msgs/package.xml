<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>situ_msgs</name>
  <version>0.1.0</version>
  <description>
    Messages of situ, the situation-awareness assessment of a driver in take-over situations:
    the scene data (Table 1 of "Assessing Drivers' Situation Awareness in Semi-Autonomous
    Vehicles", ICLP 2023) and the per-frame assessment (L1 perception, L2 interpretation,
    L3 projection, priority-sorted divergences). Field names follow situ's docs/FORMATS.md.
    Builds with catkin (ROS 1) and with ament/rosidl (ROS 2).
  </description>
  <maintainer email="situ@example.invalid">situ developers</maintainer>
  <license>MIT</license>

  <!-- ROS 1 -->
  <buildtool_depend condition="$ROS_VERSION == 1">catkin</buildtool_depend>
  <build_depend condition="$ROS_VERSION == 1">message_generation</build_depend>
  <exec_depend condition="$ROS_VERSION == 1">message_runtime</exec_depend>

  <!-- ROS 2 -->
  <buildtool_depend condition="$ROS_VERSION == 2">ament_cmake</buildtool_depend>
  <buildtool_depend condition="$ROS_VERSION == 2">rosidl_default_generators</buildtool_depend>
  <exec_depend condition="$ROS_VERSION == 2">rosidl_default_runtime</exec_depend>
  <member_of_group condition="$ROS_VERSION == 2">rosidl_interface_packages</member_of_group>

  <depend>std_msgs</depend>

  <export>
    <build_type condition="$ROS_VERSION == 1">catkin</build_type>
    <build_type condition="$ROS_VERSION == 2">ament_cmake</build_type>
  </export>
</package>
