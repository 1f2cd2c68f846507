#!/usr/bin/env bash
# Install ROS 1 (Noetic, as packaged by Debian bookworm) for `situ ros` and tests/test_ros_node.py:
# the master (roscore), rospy, rosbag, genpy and the standard messages. Idempotent: does nothing
# when everything is installed already. Needs root (CI and the dev machines run as root).
set -euo pipefail

PACKAGES=(
  python3-rospy        # the client library
  python3-genpy        # message classes generated at run time from ros/situ_msgs
  python3-std-msgs     # std_msgs/String, std_msgs/Header (Python)
  ros-std-msgs         # their .msg definitions
  python3-roslaunch    # /usr/bin/roscore
  python3-rosmaster    # the master roscore starts
  rosout               # the logging node roscore starts
  python3-rosbag       # `rosbag play/record/info` with situ's bags
  python3-rostopic     # `rostopic echo /situ/attention_target`
  python3-rosnode
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "ros.sh: ROS 1 packages present"
  exit 0
fi

echo "ros.sh: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
command -v roscore >/dev/null && echo "ros.sh: roscore at $(command -v roscore)"
