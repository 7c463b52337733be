#!/usr/bin/env bash
# ROS 1 for `letgo ros1`: Debian's ROS 1 packages (rospy 1.15, Noetic era; ROS 1 is not on
# PyPI), then a venv .venv-ros on Debian's /usr/bin/python3 that sees them
# (--system-site-packages) and holds letgo with its pinned dependencies.
set -euo pipefail
cd "$(dirname "$0")/.."
PKGS=(ros-core python3-rospy python3-genpy python3-std-msgs python3-geometry-msgs
      python3-sensor-msgs python3-std-srvs python3-actionlib ros-actionlib-msgs)
if ! command -v roscore >/dev/null || ! /usr/bin/python3 -c "import rospy, actionlib, std_srvs.srv" 2>/dev/null; then
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${PKGS[@]}" >/dev/null
fi
[ -x .venv-ros/bin/python ] || /usr/bin/python3 -m venv --system-site-packages .venv-ros
.venv-ros/bin/python -m pip install -q --disable-pip-version-check -e .
echo "ROS 1 ready: .venv-ros/bin/letgo ros1 node --model MODEL"
